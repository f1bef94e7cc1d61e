"""The pass of `outlinePost` (declared in molstyle/shading/outline_post.py): lines
where the object ID (shaders/common/object_id.glsl) changes.

One full-screen pass (shaders/post/outline.frag) over the ID target the scene
pass writes because this effect needs "id" (render/targets.py: GBuffer.use_id).
The width is in pixels times the frame's pixel scale; the search takes only the
rings of samples the width reaches (at a reduced render scale a 1.5-pixel line
is 0.9 pixels wide: one ring of the two its 2-pixel window holds).
"""
import math

from molstyle.render.effects import EffectPass, register_pass

OUTLINE_FRAGMENT = "post/outline.frag"
MAX_REACH = 9          # pixels: outline.frag's search window radius limit


def width_pixels(width: float, pixel_scale: float) -> float:
    return min(float(width) * pixel_scale, MAX_REACH - 1.0)


def rings(width: float) -> int:
    """The rings of samples outline.frag searches: those with a sample (the axis
    one, r pixels away) within the width and its half pixel of fade."""
    return math.floor(width + 0.5)


@register_pass("outlinePost")
class OutlinePass(EffectPass):
    glsl = (OUTLINE_FRAGMENT,)
    internal_uniforms = frozenset({"u_width_px", "u_reach", "u_rings"})

    def reach(self, post, properties):
        return math.ceil(width_pixels(properties["width"], post.pixel_scale)) + 1

    def run(self, post, properties) -> None:
        width = width_pixels(properties["width"], post.pixel_scale)
        uniforms = {**self.uniforms(properties), "u_width_px": width, "u_reach": math.ceil(width + 0.5),
                    "u_rings": rings(width)}
        post.draw(post.program(OUTLINE_FRAGMENT), post.output,
                  {"color": post.color, "id": post.id, "depth": post.depth}, uniforms)
