"""`toon`: hard-banded comic shading with dot-product and hull outlines (DESIGN.md §3).

The banding and the dot-product outline live in shaders/shading/toon.glsl; the
hull outline is an extra pass (molstyle/render/hull.py) that reads `hull_size`
and `outline_color` from here. docs/styles.md compares the outline methods.
"""
import numpy as np

from molstyle.shading.outline import HullOutline
from molstyle.shading.rim import RimLight
from molstyle.shading.properties import Color, Float, Int
from molstyle.shading.registry import ObjectShader, register_object


@register_object("toon")
class Toon(RimLight, HullOutline, ObjectShader):
    summary = "comic shading: `steps` hard bands of a modified Lambert term, optional outlines"
    glsl = "shading/toon.glsl"

    scale = Float(0.5, min=0.0, max=4.0, help="alpha in max(alpha*(n.l)+beta, 0)^gamma")
    bias = Float(0.5, min=-2.0, max=2.0, help="beta in max(alpha*(n.l)+beta, 0)^gamma: shifts the band borders")
    exponent = Float(1.0, min=0.05, max=16.0, help="gamma in max(alpha*(n.l)+beta, 0)^gamma: bends the band borders")
    steps = Int(4, min=1, max=32, help="number of hard shading bands")
    ambient = Float(0.25, min=0.0, max=1.0, help="ambient light, a fraction of the base colour")
    outline_color = Color((0, 0, 0), help="colour of the dot-product and hull outlines")
    outline_bias = Float(0.0, min=-1.0, max=1.0, help=(
        "dot-product outline where dot(view, normal) <= this (0 disables in practice, 0.5 is a clear rim, as in education-dot); "
        "on bonds the dot is divided by the sine of the view-to-axis angle, so the rim is the same "
        "fraction of the bond's width at every angle and a bond seen end-on does not turn dark"))

    # the banding's per-draw terms (toon.glsl: toon_band), computed once here
    derived_uniforms = frozenset({"u_toon_top", "u_toon_levels"})
    TOON_GAMMA = 2.2       # band k shows (k+1)/s of the light in display brightness
    MAX_STEPS = 32         # toon.glsl: TOON_MAX_STEPS (steps' maximum)

    @classmethod
    def derive(cls, values):
        """u_toon_top = (a+b)^g, the term a fully lit surface reaches; u_toon_levels[k]
        = (a+b)^g ((k+1)/s)^TOON_GAMMA, band k's diffuse factor (0 past s)."""
        top = max(float(values["scale"]) + float(values["bias"]), 1e-6) ** float(values["exponent"])
        steps = int(values["steps"])
        levels = np.zeros(cls.MAX_STEPS, "f4")
        levels[:steps] = top * ((np.arange(steps) + 1.0) / steps) ** cls.TOON_GAMMA
        return {"u_toon_top": float(np.float32(top)), "u_toon_levels": tuple(float(v) for v in levels)}

    @classmethod
    def unseen(cls, values):
        if values["hull_size"] <= 0 and values["outline_bias"] <= 0:
            return {"outline_color": "this instance draws no outline (its hull_size is 0 and its "
                                     "outline_bias is 0: set hull_size to about 0.02 or outline_bias "
                                     "to about 0.5 for one)"}
        return {}
