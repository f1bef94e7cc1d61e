"""`edgePost`: image-space outlines from the normal and depth buffers (Sobel).

One full-screen pass (shaders/post/edge.frag). It finds silhouettes against the
background and against other atoms (depth and normal jumps) and the creases
where a bond enters an atom (normal jumps). The stride is in pixels, times the
frame's pixel ratio, so lines keep their look on a high-density screen.
"""
from molstyle.shading.properties import Color, Float, Int
from molstyle.shading.registry import PostEffect, register_post

EDGE_FRAGMENT = "post/edge.frag"


def stride_pixels(sample_distance: int, pixel_ratio: float) -> int:
    return max(1, int(round(sample_distance * pixel_ratio)))


@register_post("edgePost")
class EdgePost(PostEffect):
    summary = "outlines where the normal or the depth changes sharply (Sobel on the G-buffer)"
    glsl = (EDGE_FRAGMENT,)
    needs = frozenset({"depth", "normal"})
    internal_uniforms = ("u_stride",)   # sample_distance in device pixels

    sample_distance = Int(1, min=1, max=16, uniform=False, help=(
        "Sobel stride in pixels (times the screen's pixel ratio): lines are about twice this wide"))
    normal_threshold = Float(0.5, min=0.0, max=8.0, help=(
        "an edge where the normal changes by more than this across the Sobel window "
        "(0.5 is about 30 degrees; lower also outlines gentle curvature)"))
    depth_threshold = Float(0.08, min=0.0, max=10.0, help=(
        "an edge where the depth changes by more than this fraction of the local depth across the window"))
    edge_color = Color((0, 0, 0), help="colour of the edge lines")

    def reach(self, frame, properties):
        # ink lies at most one stride outside a silhouette
        return stride_pixels(properties["sample_distance"], frame.pixel_ratio) + 2

    def run(self, frame, properties) -> None:
        uniforms = {**self.uniforms(properties),
                    "u_stride": stride_pixels(properties["sample_distance"], frame.pixel_ratio)}
        frame.draw(frame.program(EDGE_FRAGMENT), frame.output,
                   {"color": frame.color, "normal": frame.normal, "depth": frame.depth}, uniforms)
