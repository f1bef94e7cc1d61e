"""The pass of `edgePost` (declared in molstyle/shading/edge.py): image-space
outlines from the normal and depth buffers (Sobel).

One full-screen pass (shaders/post/edge.frag). It finds silhouettes against the
background and against other atoms (depth and normal jumps) and the creases
where a bond enters an atom (normal jumps). The stride is in pixels, times the
frame's pixel scale (pixel ratio x render scale), so lines keep their look on a high-density screen.
"""
from molstyle.render.effects import EffectPass, register_pass

EDGE_FRAGMENT = "post/edge.frag"


def stride_pixels(sample_distance: int, pixel_scale: float) -> int:
    return max(1, int(round(sample_distance * pixel_scale)))


@register_pass("edgePost")
class EdgePass(EffectPass):
    glsl = (EDGE_FRAGMENT,)
    internal_uniforms = frozenset({"u_stride"})   # sample_distance in device pixels

    def reach(self, post, properties):
        # ink lies at most one stride outside a silhouette
        return stride_pixels(properties["sample_distance"], post.pixel_scale) + 2

    def run(self, post, properties) -> None:
        uniforms = {**self.uniforms(properties),
                    "u_stride": stride_pixels(properties["sample_distance"], post.pixel_scale)}
        post.draw(post.program(EDGE_FRAGMENT), post.output,
                  {"color": post.color, "normal": post.normal, "depth": post.depth}, uniforms)
