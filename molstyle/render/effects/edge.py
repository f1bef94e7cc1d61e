"""The pass of `edgePost` (declared in molstyle/shading/edge.py): image-space
outlines from the normal and depth buffers (Sobel).

One full-screen pass (shaders/post/edge.frag). It finds silhouettes against the
background and against other atoms (depth jumps) and the junctions where a bond
enters an atom (a change of kind in the window); other creases with `creases`.
The stride is in pixels of a 768-pixel-high image and scales with the target,
so a 2048-wide still has the lines of the 1024 one; a line is one pixel at
least (a hairline), so a small image keeps its outlines. Lines also fade with the drawn
objects' size on screen (`fade_below`): line density control for proteins.
"""
import numpy as np

from molstyle.render.effects import EffectPass, register_pass

EDGE_FRAGMENT = "post/edge.frag"
REFERENCE_HEIGHT = 768.0


def stride_width(sample_distance: float, height: int) -> float:
    """The stride in pixels of the target (before rounding)."""
    return float(sample_distance) * height / REFERENCE_HEIGHT


def stride_pixels(sample_distance: float, height: int) -> int:
    return max(1, int(round(stride_width(sample_distance, height))))


def full_height(post) -> float:
    """The target's height at full scale: a frame drawn smaller while the view
    moves (adaptive resolution) keeps the lines' look, upscaled."""
    return post.size[1] / max(getattr(post.frame, "render_scale", 1.0), 1e-6)


def feature_pixels(post) -> float:
    """The median radius on screen of what is drawn, in pixels at full scale: the
    spheres, and the cartoon by its ribbon or tube (not the atoms under it)."""
    if not post.frame.selections.visible.any():
        return float("inf")
    camera = post.camera
    scale = camera.projection[1, 1] * full_height(post) / 2.0  # pixels per view unit at depth 1
    per_unit = scale if camera.orthographic else scale / max(camera.distance, 1e-6)
    return float(post.frame.feature_radius) * per_unit


def line_opacity(properties, post) -> float:
    """1, or less where the atoms are small on screen (`fade_below`)."""
    fade = float(properties["fade_below"])
    if fade <= 0.0:
        return 1.0
    t = np.clip((feature_pixels(post) - fade / 3.0) / (fade - fade / 3.0), 0.0, 1.0)
    return float(t * t * (3.0 - 2.0 * t))


@register_pass("edgePost")
class EdgePass(EffectPass):
    glsl = (EDGE_FRAGMENT,)
    internal_uniforms = frozenset({"u_stride", "u_line_opacity"})

    def reach(self, post, properties):
        # ink lies at most one stride outside a silhouette
        return stride_pixels(properties["sample_distance"], post.size[1]) + 2

    def run(self, post, properties) -> None:
        uniforms = {**self.uniforms(properties),
                    "u_stride": stride_pixels(properties["sample_distance"], post.size[1]),
                    "u_line_opacity": line_opacity(properties, post)}
        post.draw(post.program(EDGE_FRAGMENT), post.output,
                  {"color": post.color, "normal": post.normal, "depth": post.depth}, uniforms)
