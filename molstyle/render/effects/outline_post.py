"""The pass of `outlinePost` (declared in molstyle/shading/outline_post.py): lines
where the object ID (shaders/common/object_id.glsl) changes.

One full-screen pass (shaders/post/outline.frag) over the ID target the scene
pass writes because this effect needs "id" (render/targets.py: GBuffer.use_id).
The width is in pixels times the frame's pixel scale (at a reduced render scale:
`width_pixels`, the ink kept on screen); the search takes only the rings of
samples that ink (`rings`: one for a 1.5-pixel line, at any scale, of the two
its 2-pixel window holds).
"""
import math

from molstyle.render.effects import EffectPass, register_pass

OUTLINE_FRAGMENT = "post/outline.frag"
MAX_REACH = 9          # pixels: outline.frag's search window radius limit


def width_pixels(width: float, pixel_scale: float, render_scale: float = 1.0) -> float:
    """The line width on the render target. outline.frag inks the pixels 1, 2, ...
    away by what the width + 0.5 has left past them, a line of width - 0.5 pixels'
    ink; at a reduced render scale (presented larger) the width shrinks so that
    this ink, not the width, keeps its size on screen: a 1.5-pixel line at 0.6 is
    1.1 pixels (0.6 of ink, 1.0 on screen), not 0.9 (0.4 of ink, two thirds)."""
    full = float(width) * pixel_scale / render_scale
    return min(render_scale * (full - 0.5) + 0.5, MAX_REACH - 1.0)


def rings(width: float) -> int:
    """The rings of samples outline.frag searches: those with a sample (the axis
    one, r pixels away) nearer than the width and its half pixel of fade (one
    that far inks nothing: clamp(width + 0.5 - r) is 0). A 1.5-pixel line: one
    ring, not the two of its window."""
    return math.ceil(width + 0.5) - 1


@register_pass("outlinePost")
class OutlinePass(EffectPass):
    glsl = (OUTLINE_FRAGMENT,)
    internal_uniforms = frozenset({"u_width_px", "u_reach", "u_rings"})

    def reach(self, post, properties):
        return math.ceil(width_pixels(properties["width"], post.pixel_scale, post.frame.render_scale)) + 1

    def run(self, post, properties) -> None:
        width = width_pixels(properties["width"], post.pixel_scale, post.frame.render_scale)
        uniforms = {**self.uniforms(properties), "u_width_px": width, "u_reach": math.ceil(width + 0.5),
                    "u_rings": rings(width)}
        post.draw(post.program(OUTLINE_FRAGMENT), post.output,
                  {"color": post.color, "id": post.id, "depth": post.depth}, uniforms)
