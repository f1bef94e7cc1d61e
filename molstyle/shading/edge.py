"""`edgePost`: image-space outlines from the normal and depth buffers (Sobel).

The declaration; the GL pass is molstyle/render/effects/edge.py. It finds
silhouettes against the background and against other atoms (depth and normal
jumps) and the creases where a bond enters an atom (normal jumps).
"""
from molstyle.shading.properties import Color, Float, Int
from molstyle.shading.registry import PostEffect, register_post


@register_post("edgePost")
class EdgePost(PostEffect):
    summary = "outlines where the normal or the depth changes sharply (Sobel on the G-buffer)"
    needs = frozenset({"depth", "normal"})

    sample_distance = Int(1, min=1, max=16, uniform=False, help=(
        "Sobel stride in pixels (times the screen's pixel ratio): lines are about twice this wide"))
    normal_threshold = Float(0.5, min=0.0, max=8.0, help=(
        "an edge where the normal changes by more than this across the Sobel window "
        "(0.5 is about 30 degrees; lower also outlines gentle curvature)"))
    depth_threshold = Float(0.08, min=0.0, max=10.0, help=(
        "an edge where the depth changes by more than this fraction of the local depth across the window"))
    edge_color = Color((0, 0, 0), help="colour of the edge lines")
