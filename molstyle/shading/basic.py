"""`basic`: physically based shading (GGX / Schlick, metallic-roughness)."""
from molstyle.shading.outline import HullOutline
from molstyle.shading.rim import RimLight
from molstyle.shading.properties import Float
from molstyle.shading.registry import ObjectShader, register_object


@register_object("basic")
class Basic(RimLight, HullOutline, ObjectShader):
    summary = "physically based shading: GGX specular, Schlick Fresnel, metallic-roughness"
    glsl = "shading/basic.glsl"

    smoothness = Float(0.5, min=0.0, max=1.0, help="1 - roughness: 0 is matte, 1 is a mirror-like highlight")
    metallic = Float(0.0, min=0.0, max=1.0, help="0 dielectric (white highlights), 1 metal (highlights take the atom colour)")
    ambient = Float(0.25, min=0.0, max=1.0, help="ambient light, a fraction of the base colour")
