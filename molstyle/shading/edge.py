"""`edgePost`: image-space outlines from the normal and depth buffers.

The declaration; the GL pass is molstyle/render/effects/edge.py. It finds
silhouettes against the background and against other atoms (depth and normal
steps between neighbouring pixels) and the junctions where a bond enters an
atom, then widens them evenly (an exact distance transform) instead of
sampling a Sobel window a stride apart, which drew ghost lines and hatching.
"""
from molstyle.shading.properties import Bool, Color, Float, Int
from molstyle.shading.registry import PostEffect, register_post


@register_post("edgePost")
class EdgePost(PostEffect):
    summary = "outlines where the normal or the depth steps between neighbouring pixels, widened evenly"
    needs = frozenset({"depth", "normal"})

    sample_distance = Int(1, min=1, max=16, uniform=False, help=(
        "half the line width, in pixels of a 768-pixel-high image (it scales with the image); "
        "a silhouette's line lies on its far side, so the object in front keeps its colour; "
        "two pixels wide at least"))
    normal_threshold = Float(0.5, min=0.0, max=8.0, help=(
        "an edge where the normal changes by more than this between neighbouring pixels "
        "(0.5 is about 30 degrees) over a quarter of depth_threshold's depth step (one object just "
        "in front of another); atom-bond junctions need a quarter of it, other creases all of it "
        "(with `creases`)"))
    depth_threshold = Float(0.08, min=0.0, max=10.0, help=(
        "an edge where the depth changes by more than this fraction of the nearer depth between "
        "neighbouring pixels"))
    edge_color = Color((0, 0, 0), help="colour of the edge lines")
    creases = Bool(False, help=(
        "also ink every normal jump over normal_threshold, such as where two atoms intersect in a "
        "space-filling model (false: silhouettes and atom-bond junctions only)"))
    fade_below = Float(8.0, min=0.0, max=64.0, uniform=False, help=(
        "line density: where the median radius on screen of what is drawn (atoms; a cartoon's ribbons "
        "and tubes) is under this many pixels the lines fade, gone at a third of it, so a protein seen "
        "whole is not a mat of ink (0: full lines at any size)"))
