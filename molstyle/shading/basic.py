"""`basic`: physically based shading (GGX / Schlick, metallic-roughness).

The roughness terms are the same for every fragment of a draw: derive() computes
them here in float32, in the order shaders/shading/basic.glsl did per fragment
(the same bits), and hands them over as one uniform.
"""
import numpy as np

from molstyle.shading.outline import HullOutline
from molstyle.shading.rim import RimLight
from molstyle.shading.properties import Float
from molstyle.shading.registry import ObjectShader, register_object


@register_object("basic")
class Basic(RimLight, HullOutline, ObjectShader):
    summary = "physically based shading: GGX specular, Schlick Fresnel, metallic-roughness"
    glsl = "shading/basic.glsl"

    smoothness = Float(0.5, min=0.0, max=1.0, help="1 - roughness: 0 is matte, 1 is a mirror-like highlight",
                       uniform=False)   # the shader reads it through u_basic_terms
    metallic = Float(0.0, min=0.0, max=1.0, help="0 dielectric (white highlights), 1 metal (highlights take the atom colour)")
    ambient = Float(0.25, min=0.0, max=1.0, help="ambient light, a fraction of the base colour")

    derived_uniforms = frozenset({"u_basic_terms"})
    LIGHT_SIZE = np.float32(0.07)    # the softboxes' size, in GGX alpha (basic.glsl's header)

    @classmethod
    def derive(cls, values):
        """u_basic_terms: GGX alpha squared, Smith-Schlick k, the studio reflection's
        half-width (0.25 + roughness) and 1 - metallic."""
        f = np.float32
        roughness = np.clip(f(1.0) - f(values["smoothness"]), f(0.0), f(1.0))
        alpha = min(roughness * roughness + cls.LIGHT_SIZE, f(1.0))
        k = (roughness + f(1.0)) * (roughness + f(1.0)) / f(8.0)
        return {"u_basic_terms": tuple(float(v) for v in (alpha * alpha, k, f(0.25) + roughness,
                                                          f(1.0) - f(values["metallic"])))}
