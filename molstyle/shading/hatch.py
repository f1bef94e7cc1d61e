"""`hatch`: pen-and-ink hatching, procedural tonal art maps in screen or object space.

Black strokes on white paper whose density follows the light (and, as much as
`albedo` says, the atom's colour): one direction of thin strokes in light
areas, then cross-hatching. No textures: shaders/shading/hatch.glsl draws the
strokes. The built-in style `print` uses it with outlines, in black and white.
"""
from molstyle.shading.outline import HullOutline
from molstyle.shading.properties import Color, Float, Int, Option
from molstyle.shading.registry import ObjectShader, register_object
from molstyle.shading.rim import RimLight


@register_object("hatch")
class Hatch(RimLight, HullOutline, ObjectShader):
    summary = "pen-and-ink hatching: procedural tonal art maps, stroke density following the light"
    glsl = "shading/hatch.glsl"

    space = Option("screen", ("screen", "object"), help=(
        "where the strokes lie: screen (parallel lines on the image) or object (planes through the "
        "molecule: strokes curve over each atom and turn with it)"))
    spacing = Float(6.0, min=2.0, max=64.0, help=(
        "screen space: pixels (times the screen's pixel ratio) between neighbouring strokes; object space: the fewest pixels between them "
        "(where strokes crowd, as in a far or small atom, every second one goes, as in a tonal art map's mip levels)"))
    object_spacing = Float(0.25, min=0.02, max=4.0, help="object space: ångström between neighbouring strokes")
    line_width = Float(0.5, min=0.05, max=1.0, help="stroke width in the darkest tone, a fraction of the spacing")
    layers = Int(3, min=1, max=4, help="hatching directions: 1 parallel strokes only, 2 cross-hatching, 3-4 denser darks")
    angle = Float(45.0, min=-180.0, max=180.0, help="direction of the first strokes, degrees from the image's x axis")
    ink = Color((0, 0, 0), help="stroke colour")
    paper = Color((255, 255, 255), help="colour between the strokes")
    albedo = Float(0.5, min=0.0, max=1.0, help="how much the atom colour's lightness darkens the tone (0: light only)")
    ambient = Float(0.1, min=0.0, max=1.0, help="tone of surfaces the light does not reach (higher: fewer strokes in the dark)")
