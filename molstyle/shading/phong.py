"""`default`: plain Phong shading, the reference style for benchmarks."""
from molstyle.shading.outline import HullOutline
from molstyle.shading.rim import RimLight
from molstyle.shading.properties import Float
from molstyle.shading.registry import ObjectShader, register_object


@register_object("default")
class Phong(RimLight, HullOutline, ObjectShader):
    summary = "plain Phong shading (diffuse + specular + ambient); the benchmark reference"
    glsl = "shading/phong.glsl"

    ambient = Float(0.25, min=0.0, max=1.0, help="ambient light, a fraction of the base colour")
    specular = Float(0.35, min=0.0, max=1.0, help="strength of the specular highlight")
    shininess = Float(32.0, min=1.0, max=512.0, help="Phong exponent: higher is a smaller, sharper highlight")
