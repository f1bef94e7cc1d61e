"""`gooch`: cool-to-warm shading for technical illustration (Gooch et al., SIGGRAPH 1998).

The shading lives in shaders/shading/gooch.glsl. The paper's defaults: k_blue =
(0, 0, b) and k_yellow = (y, y, 0) with b = y = 0.4, alpha = 0.2, beta = 0.6; its
figures add black silhouettes (a hull outline here, or outlinePost) and white
highlights. The built-in style `technical` uses it.
"""
from molstyle.shading.outline import HullOutline
from molstyle.shading.properties import Color, Float
from molstyle.shading.registry import ObjectShader, register_object
from molstyle.shading.rim import RimLight


@register_object("gooch")
class Gooch(RimLight, HullOutline, ObjectShader):
    summary = "cool-to-warm technical illustration shading (Gooch et al. 1998): hue, not darkness, shows the shape"
    glsl = "shading/gooch.glsl"

    # the shader mixes display (sRGB) values: it reads them as derived uniforms
    cool = Color((0, 0, 102), uniform=False,
                 help="k_blue: the colour surfaces facing away from the light take (the paper's (0, 0, b), b = 0.4)")
    warm = Color((102, 102, 0), uniform=False,
                 help="k_yellow: the colour surfaces facing the light take (the paper's (y, y, 0), y = 0.4)")
    alpha = Float(0.2, min=0.0, max=1.0, help="how much of the atom colour the cool side keeps: k_cool = k_blue + alpha k_d")
    beta = Float(0.6, min=0.0, max=1.0, help="how much of the atom colour the warm side keeps: k_warm = k_yellow + beta k_d")
    specular = Float(0.5, min=0.0, max=1.0, help="strength of the white Phong highlight")
    shininess = Float(32.0, min=1.0, max=512.0, help="Phong exponent of the highlight: higher is smaller and sharper")

    # k_blue and k_yellow as display values, once per draw: the shader took them back
    # from linear light per fragment (six pow() calls)
    derived_uniforms = frozenset({"u_cool_srgb", "u_warm_srgb"})

    @classmethod
    def derive(cls, values):
        return {"u_cool_srgb": tuple(c / 255.0 for c in values["cool"]),
                "u_warm_srgb": tuple(c / 255.0 for c in values["warm"])}
