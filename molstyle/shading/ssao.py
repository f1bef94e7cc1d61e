"""`ssaoPost`: screen-space ambient occlusion with a bilateral blur (DESIGN.md §3).

The declaration: properties and what the effect reads. The GL passes are in
molstyle/render/effects/ssao.py. `radius` is divided by 1 + the depth normalised
over the molecule's own depth extent (0 its front, 1 its back), so it means the
same for every molecule and zoom.
"""
from molstyle.shading.properties import Float, Int
from molstyle.shading.registry import PostEffect, register_post

MAX_SAMPLES = 32          # the kernel array in post/ssao.frag


@register_post("ssaoPost")
class SSAOPost(PostEffect):
    summary = "ambient occlusion: darkens creases and contacts, blurred without crossing silhouettes"
    needs = frozenset({"depth", "normal"})

    radius = Float(0.04, min=0.0, max=1.0, help="sample radius, a fraction of the screen height, divided by 1 + depth (0 front, 1 back of the molecule)")
    ssao_factor = Float(1.0, min=0.0, max=8.0, help="exponent k in c * ao^k: 0 disables, higher is darker")
    intensity = Float(7.0, min=0.0, max=10.0, help="scales the mean occlusion before it is stored: 1 is DESIGN.md's plain mean, which alone barely shows on ball-and-stick")
    samples = Int(8, min=1, max=MAX_SAMPLES, help="kernel samples per pixel")
    blur_size = Int(4, min=0, max=16, uniform=False, help="bilateral blur radius in pixels (0: no blur)")
