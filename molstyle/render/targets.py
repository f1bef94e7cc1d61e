"""Render targets: the G-buffer and the two colour targets the post chain ping-pongs.

OpenGL ES 3.0 limits: colour in RGBA8, depth in a depth texture.
"""
from typing import Tuple

import moderngl


def half_size(size: Tuple[int, int]) -> Tuple[int, int]:
    """A half-resolution target's size (odd sizes round up: every pixel has its texel)."""
    return max(1, (size[0] + 1) // 2), max(1, (size[1] + 1) // 2)


def _color_texture(ctx: moderngl.Context, size: Tuple[int, int]) -> moderngl.Texture:
    texture = ctx.texture(size, 4, dtype="f1")
    texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
    texture.repeat_x = texture.repeat_y = False
    return texture


class GBuffer:
    """colour (sRGB-encoded RGBA8, alpha = coverage), view normal (RGBA8), depth."""

    def __init__(self, ctx: moderngl.Context, size: Tuple[int, int]):
        self.ctx = ctx
        self.size = size
        self.id = None   # the object-ID target (RGBA8), only while an effect needs "id" (use_id)
        self.color = _color_texture(ctx, size)
        self.normal = ctx.texture(size, 4, dtype="f1")
        self.normal.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.normal.repeat_x = self.normal.repeat_y = False
        self.depth = ctx.depth_texture(size)
        self.depth.compare_func = ""  # post effects read depth values; no shadow comparison
        self.depth.repeat_x = self.depth.repeat_y = False
        self.fbo = ctx.framebuffer(color_attachments=[self.color, self.normal],
                                   depth_attachment=self.depth)
        # the second colour target of the ping-pong, sharing the depth for later passes
        self.spare = _color_texture(ctx, size)
        self.spare_fbo = ctx.framebuffer(color_attachments=[self.spare])
        self.color_fbo = ctx.framebuffer(color_attachments=[self.color])
        self.normal_fbo = ctx.framebuffer(color_attachments=[self.normal], depth_attachment=self.depth)

    def clear(self, bgcolor) -> None:
        r, g, b = (c / 255.0 for c in bgcolor)
        # background colour exact (no encoding round trip) with coverage 0; the
        # background normal faces the viewer with alpha 0 (no object)
        self.color_fbo.clear(r, g, b, 0.0)
        self.normal_fbo.clear(0.5, 0.5, 1.0, 0.0, depth=1.0)
        if self.id is not None:
            self.id_fbo.clear(0.0, 0.0, 0.0, 0.0)   # ID 0: no object

    def use_id(self, wanted: bool) -> None:
        """Give the scene pass an object-ID target (shaders/common/object_id.glsl) or take
        it away: allocated only while a post effect reads it, so other styles pay nothing."""
        if wanted == (self.id is not None):
            return
        if wanted:
            self.id = self.ctx.texture(self.size, 4, dtype="f1")
            self.id.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self.id.repeat_x = self.id.repeat_y = False
            self.id_fbo = self.ctx.framebuffer(color_attachments=[self.id])
            self._plain_fbo, self.fbo = self.fbo, self.ctx.framebuffer(
                color_attachments=[self.color, self.normal, self.id], depth_attachment=self.depth)
        else:
            self._release_id()

    def _release_id(self) -> None:
        if self.id is not None:
            for obj in (self.fbo, self.id_fbo, self.id):
                obj.release()
            self.fbo, self.id = self._plain_fbo, None

    def target_for(self, texture: moderngl.Texture) -> moderngl.Framebuffer:
        return self.color_fbo if texture is self.color else self.spare_fbo

    def other(self, texture: moderngl.Texture) -> moderngl.Texture:
        return self.spare if texture is self.color else self.color

    def release(self) -> None:
        self._release_id()
        for obj in (self.fbo, self.spare_fbo, self.color_fbo, self.normal_fbo, self.color, self.normal,
                    self.depth, self.spare):
            obj.release()
