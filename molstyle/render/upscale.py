"""Presenting the finished frame: a copy, or a depth-aware upscale of a reduced one.

While the view moves the window draws at a reduced render scale
(Renderer.set_render_scale) and the present pass brings the frame up to the
screen. Bilinear filtering blurs every silhouette across a low-resolution texel,
a blocky mosaic at scale 0.375; shaders/post/upscale.frag splits each 2x2
footprint by depth and keeps the silhouette one output pixel wide, the colours
of both sides their own. The depth is the frame's own (the G-buffer it was drawn
into), packed with the colour at the reduced size first (upscale_pack.frag), so
the full-size pass reads four RGBA8 texels per pixel. At scale 1 (and for the
overlays) the present pass is the plain copy; outside the rectangle where the
frame differs from the background the copy alone (the upscale of flat texels is
the copy), inside it the upscale alone.

On llvmpipe a branch runs both of its sides (a full-screen upscale behind an
`if` that no pixel takes costs what the upscale costs) and a pass of 4x4 blocks
that all discard costs more than a copy, so a cheaper path for the pixels whose
2x2 texels are one surface, or a separate pass for the edges, saves nothing:
the cost is the four fetches and the split, per pixel of the region.
"""
from typing import List, Optional, Tuple

import moderngl

from molstyle.render.postchain import FULLSCREEN
from molstyle.render.programs import set_uniforms
from molstyle.render.region import grown, scaled

COPY_FRAGMENT = "post/copy.frag"
UPSCALE_FRAGMENT = "post/upscale.frag"
PACK_FRAGMENT = "post/upscale_pack.frag"
SPLIT_ANGSTROM = 1.5     # a depth step this deep separates two surfaces


def depth_map(camera, front: float, back: float) -> Tuple[float, float, float, float]:
    """(a, b, c, e): (a d + b) / (c d + e) is the view distance at depth-buffer
    value d across [front, back] (0 to 1) in 254 of 255 steps. Perspective: the
    distance is n f / (f - d (f - n)); orthographic: n + d (f - n)."""
    n, f = float(camera.near), float(camera.far)
    span = max(back - front, 1e-3) * 255.0 / 254.0
    if camera.orthographic:
        return f - n, n - front, 0.0, span
    return front * (f - n), n * f - front * f, -span * (f - n), span * f


def around(area, inside) -> List[Tuple[int, int, int, int]]:
    """`area` (x, y, w, h) less the rectangle `inside` it, as up to four
    rectangles (below, above, left, right)."""
    ax, ay, aw, ah = area
    x, y, w, h = inside
    bands = [(ax, ay, aw, y - ay), (ax, y + h, aw, ay + ah - y - h),
             (ax, y, x - ax, h), (x + w, y, ax + aw - x - w, h)]
    return [band for band in bands if band[2] > 0 and band[3] > 0]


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
        inside = None if depth is None or region is None else self._on_target(region, texture, area)
        # the copy: all of it (nothing to upscale), around the region, or none (no region)
        for band in [None] if depth is None else [] if inside is None else around(area, inside):
            texture.use(location=0)
            self._pass(COPY_FRAGMENT, {"t_color": 0}, target, area, band)
        if depth is not None and region != (0, 0, 0, 0):
            # the packed texels one beyond the region too: the 2x2 reads at its border
            values = self._pack(texture, depth, frame, grown(region, 1, texture.size))
            values["u_scale"] = (texture.width / area[2], texture.height / area[3])
            self._pass(UPSCALE_FRAGMENT, values, target, area, inside)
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
        front, back = frame.depth_range
        pack = self.programs.get(FULLSCREEN, PACK_FRAGMENT)
        texture.use(location=0)
        depth.use(location=1)
        set_uniforms(pack, {"t_color": 0, "t_depth": 1, "u_depth_map": depth_map(frame.camera, front, back)})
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
