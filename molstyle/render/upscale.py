"""Presenting the finished frame: a copy, or a depth-aware upscale of a reduced one.

While the view moves the window draws at a reduced render scale
(Renderer.set_render_scale) and the present pass brings the frame up to the
screen. Bilinear filtering blurs every silhouette across a low-resolution texel,
a blocky mosaic at scale 0.375; shaders/post/upscale.frag splits each 2x2
footprint by depth and keeps the silhouette one output pixel wide, the colours
of both sides their own. The depth is the frame's own (the G-buffer it was drawn
into), packed with the colour at the reduced size first (upscale_pack.frag), so
the full-size pass reads four RGBA8 texels per pixel. At scale 1 (and for the
overlays) the present pass is the plain copy.
"""
from typing import Optional, Tuple

import moderngl

from molstyle.render.postchain import FULLSCREEN
from molstyle.render.programs import set_uniforms
from molstyle.render.region import scaled

COPY_FRAGMENT = "post/copy.frag"
UPSCALE_FRAGMENT = "post/upscale.frag"
PACK_FRAGMENT = "post/upscale_pack.frag"
SPLIT_ANGSTROM = 1.5     # a depth step this deep separates two surfaces


class Presenter:
    def __init__(self, ctx: moderngl.Context, programs):
        self.ctx, self.programs = ctx, programs
        self.edge_aware = True       # False: bilinear (what the upscale is measured against)
        self._vaos = {}
        self._packed = None      # (texture, framebuffer) at the reduced size

    def draw(self, texture: moderngl.Texture, target: moderngl.Framebuffer,
             viewport: Optional[Tuple[int, int, int, int]] = None, frame=None, region=None) -> None:
        """`texture` onto `target` (all of it, or `viewport`). `frame` (render/frame.py):
        the frame `texture` was drawn in; a smaller one is upscaled by its depth, inside
        `region` (x, y, w, h on `texture`; None: all of it) where it differs from the
        background; the rest, flat, is the copy (the same pixels, a cheaper pass)."""
        full = target.viewport
        area = viewport or full
        depth = self._depth_for(texture, area, frame)
        if depth is None or region is not None:
            texture.use(location=0)
            self._pass(COPY_FRAGMENT, {"t_color": 0}, target, area)
        if depth is not None and region != (0, 0, 0, 0):
            values = self._pack(texture, depth, frame, region)
            values["u_scale"] = (texture.width / area[2], texture.height / area[3])
            self._pass(UPSCALE_FRAGMENT, values, target, area, region and self._on_target(region, texture, area))
        target.viewport = full

    def _pass(self, fragment, values, target, area, scissor=None) -> None:
        program = self.programs.get(FULLSCREEN, fragment)
        set_uniforms(program, values)
        target.viewport = area
        target.scissor = scissor
        target.use()
        self._vao(program).render(moderngl.TRIANGLES, vertices=3)
        target.scissor = None

    @staticmethod
    def _on_target(region, texture, area):
        x, y, w, h = scaled(region, texture.size, area[2:])
        return area[0] + x, area[1] + y, w, h

    def _depth_for(self, texture, area, frame) -> Optional[moderngl.Texture]:
        if not self.edge_aware or frame is None or texture.size != frame.gbuffer.size:
            return None
        if texture.width >= area[2] and texture.height >= area[3]:
            return None    # nothing to upscale: the copy is exact
        return frame.gbuffer.depth

    def _pack(self, texture, depth, frame, region=None):
        """Colour and depth into one RGBA8 texture at the reduced size; the upscale
        program's uniforms, the packed texture bound to unit 0."""
        if self._packed is None or self._packed[0].size != texture.size:
            self._release_packed()
            packed = self.ctx.texture(texture.size, 4)
            self._packed = (packed, self.ctx.framebuffer(color_attachments=[packed]))
        packed, fbo = self._packed
        camera, (front, back) = frame.camera, frame.depth_range
        pack = self.programs.get(FULLSCREEN, PACK_FRAGMENT)
        texture.use(location=0)
        depth.use(location=1)
        set_uniforms(pack, {"t_color": 0, "t_depth": 1, "u_near": camera.near, "u_far": camera.far,
                            "u_orthographic": camera.orthographic, "u_depth_range": (front, back)})
        fbo.scissor = region       # the upscale reads no texel outside it
        fbo.use()
        self._vao(pack).render(moderngl.TRIANGLES, vertices=3)
        fbo.scissor = None
        packed.use(location=0)
        split = max(SPLIT_ANGSTROM / max(back - front, 1e-3) * 254.0 / 255.0, 0.5 / 255.0)
        return {"t_packed": 0, "u_split": split}

    def _release_packed(self) -> None:
        if self._packed is not None:
            for obj in reversed(self._packed):
                obj.release()
            self._packed = None

    def _vao(self, program):
        if program.glo not in self._vaos:
            self._vaos[program.glo] = self.ctx.vertex_array(program, [])
        return self._vaos[program.glo]

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
        self._release_packed()
