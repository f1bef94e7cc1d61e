"""`ssaoPost`: screen-space ambient occlusion with a bilateral blur (DESIGN.md §3)."""
from molstyle.shading.properties import Float, Int
from molstyle.shading.registry import PostEffect, register_post


@register_post("ssaoPost")
class SSAOPost(PostEffect):
    summary = "ambient occlusion: darkens creases and contacts, blurred without crossing silhouettes"
    glsl = ("post/ssao.frag", "post/blur_bilateral.frag", "post/ssao_blend.frag")
    needs = frozenset({"depth", "normal"})

    radius = Float(0.03, min=0.0, max=1.0, help="sample radius, a fraction of the screen, divided by 1 + depth")
    ssao_factor = Float(1.0, min=0.0, max=8.0, help="exponent k in c * ao^k: 0 disables, higher is darker")
    samples = Int(8, min=1, max=32, help="kernel samples per pixel")
    blur_size = Int(4, min=0, max=16, uniform=False, help="bilateral blur radius in pixels (0: no blur)")
