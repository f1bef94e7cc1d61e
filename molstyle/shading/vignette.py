"""`vignettePost`: a poster's vignette, darkening (or tinting) toward the corners.

The declaration; the pass is molstyle/render/effects/vignette.py.
"""
from molstyle.shading.properties import Color, Float
from molstyle.shading.registry import PostEffect, register_post


@register_post("vignettePost")
class VignettePost(PostEffect):
    summary = "vignette: the image fades toward a colour at its edges and corners, drawing the eye to the centre"
    needs = frozenset()

    strength = Float(0.5, min=0.0, max=1.0, help="how far the corners go toward the vignette colour (0 disables)")
    radius = Float(0.55, min=0.0, max=1.5, help="where the fading starts: distance from the centre, 1 at the corners")
    softness = Float(0.5, min=0.01, max=2.0, help="how far beyond `radius` the fading reaches its full strength")
    vignette_color = Color((0, 0, 0), help="the colour the edges fade toward")
