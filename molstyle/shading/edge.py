"""`edgePost`: image-space outlines from the normal and depth buffers (Sobel)."""
from molstyle.shading.properties import Color, Float, Int
from molstyle.shading.registry import PostEffect, register_post


@register_post("edgePost")
class EdgePost(PostEffect):
    summary = "outlines where the normal or the depth changes sharply (Sobel on the G-buffer)"
    glsl = ("post/edge.frag",)
    needs = frozenset({"depth", "normal"})

    sample_distance = Int(1, min=1, max=16, help="Sobel stride in pixels: larger gives thicker lines")
    normal_threshold = Float(0.5, min=0.0, max=8.0, help="an edge where the normal gradient exceeds this")
    depth_threshold = Float(0.08, min=0.0, max=10.0, help="an edge where the depth gradient exceeds this fraction of the local depth")
    edge_color = Color((0, 0, 0), help="colour of the edge lines")
