"""`xtoon`: X-Toon, the extended toon shader (Barla, Thollot, Markosian, NPAR 2006).

A 2D toon ramp: the tone (n.l) picks a colour stop, the detail (depth or
orientation) fades it toward the background, so far atoms (or silhouettes)
lose detail. The ramp is a list of colour stops in the stylesheet, multiplied
by each atom's colour (white keeps it). Shading in shaders/shading/xtoon.glsl.
"""
from molstyle.shading.outline import HullOutline
from molstyle.shading.properties import ColorList, Float, Option
from molstyle.shading.registry import ObjectShader, register_object
from molstyle.shading.rim import RimLight

# dark violet shadow, a cool mid tone, the atom's own colour, a pale highlight band
DEFAULT_RAMP = ((70, 60, 120), (160, 160, 190), (255, 255, 255), (255, 255, 235))


@register_object("xtoon")
class XToon(RimLight, HullOutline, ObjectShader):
    summary = "X-Toon: toon bands from a colour ramp, faded toward the background by depth or orientation"
    glsl = "shading/xtoon.glsl"

    ramp = ColorList(DEFAULT_RAMP, min_items=1, max_items=8, help=(
        "the toon ramp, darkest tone first: equal bands of n.l, each stop multiplied by the atom colour "
        "([255, 255, 255] keeps the atom's own colour)"))
    detail = Option("depth", ("depth", "orientation"), help=(
        "what lowers detail: depth (far atoms fade, D = 1 - log(z/z_min)/log(z_max/z_min)) or "
        "orientation (toward the silhouette, D = |n.v|^r)"))
    near = Float(0.2, min=0.0, max=1.0, help=(
        "depth detail: where fading starts (z_min), a fraction of the molecule's depth (0 its front, 1 its back)"))
    far = Float(1.0, min=0.0, max=2.0, help=(
        "depth detail: where atoms have faded as far as `fade` says (z_max), a fraction of the molecule's depth"))
    fade = Float(0.85, min=0.0, max=1.0, help="how far the lowest detail goes toward the background colour (1: all the way)")
    silhouette = Float(2.0, min=0.05, max=16.0, help="orientation detail: r in |n.v|^r; higher fades more of each atom toward its rim")
    softness = Float(0.0, min=0.0, max=1.0, help="width of the step between ramp bands: 0 hard toon borders, 1 a smooth blend")
