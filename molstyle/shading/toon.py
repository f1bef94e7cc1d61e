"""`toon`: hard-banded comic shading with dot-product and hull outlines (DESIGN.md §3).

The banding and the dot-product outline live in shaders/shading/toon.glsl; the
hull outline is an extra pass (molstyle/render/hull.py) that reads `hull_size`
and `outline_color` from here. docs/styles.md compares the outline methods.
"""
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

    @classmethod
    def unseen(cls, values):
        if values["hull_size"] <= 0 and values["outline_bias"] <= 0:
            return {"outline_color": "this instance draws no outline (its hull_size is 0 and its "
                                     "outline_bias is 0: set hull_size to about 0.02 or outline_bias "
                                     "to about 0.5 for one)"}
        return {}
