"""Progressive accumulation: while the view rests, the window draws the frame
again with the projection moved by a sub-pixel jitter (antialias.jitter) and
keeps the running mean, so a resting window converges to a supersampled image
(as Mol* does). The mean is of the sRGB-encoded values, as --supersample
averages, in half-float targets ping-ponged; add() returns it in an RGBA8
texture, ready for Renderer.present.
"""
from typing import Optional, Tuple

import moderngl

from molstyle.render.postchain import FULLSCREEN
from molstyle.render.programs import set_uniforms

FRAMES = 16     # the Halton points after which the mean changes by under 1/255


class Accumulation:
    def __init__(self, ctx: moderngl.Context, programs):
        self.ctx, self.programs = ctx, programs
        self.count = 0                       # frames in the mean
        self._size: Optional[Tuple[int, int]] = None
        self._targets = []
        self._output = None
        self._vao = {}

    @property
    def done(self) -> bool:
        return self.count >= FRAMES

    def reset(self) -> None:
        self.count = 0

    def add(self, texture: moderngl.Texture, shown: Optional[moderngl.Texture] = None) -> moderngl.Texture:
        """Add one frame (RGBA8, before FXAA: image-space AA would blur the mean)
        and return the mean in RGBA8; the first time, `shown` (the frame with
        FXAA) or the frame itself, to the bit."""
        self._allocate(texture.size)
        history, target = self._targets[self.count % 2], self._targets[(self.count + 1) % 2]
        self._pass("post/accumulate.frag", target[1],
                   {"t_color": (texture, 0), "t_history": (history[0], 1)},
                   {"u_weight": 1.0 / (self.count + 1)})
        self.count += 1
        if self.count == 1:
            return shown if shown is not None else texture
        self._pass("post/accumulate_present.frag", self._output[1], {"t_color": (target[0], 0)}, {})
        return self._output[0]

    def _pass(self, fragment, fbo, textures, uniforms) -> None:
        program = self.programs.get(FULLSCREEN, fragment)
        if fragment not in self._vao:
            self._vao[fragment] = self.ctx.vertex_array(program, [])
        fbo.use()
        values = dict(uniforms)
        for name, (texture, unit) in textures.items():
            texture.use(location=unit)
            values[name] = unit
        set_uniforms(program, values)
        self._vao[fragment].render(moderngl.TRIANGLES, vertices=3)

    def _allocate(self, size) -> None:
        if size == self._size:
            return
        self._release_targets()
        for dtype, store in (("f2", self._targets), ("f2", self._targets)):
            texture = self.ctx.texture(size, 4, dtype=dtype)
            store.append((texture, self.ctx.framebuffer(color_attachments=[texture])))
        output = self.ctx.texture(size, 4, dtype="f1")
        output.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self._output = (output, self.ctx.framebuffer(color_attachments=[output]))
        self._size = tuple(size)
        self.count = 0

    def _release_targets(self) -> None:
        for texture, fbo in self._targets + ([self._output] if self._output else []):
            fbo.release()
            texture.release()
        self._targets, self._output, self._size = [], None, None

    def release(self) -> None:
        self._release_targets()
        for vao in self._vao.values():
            vao.release()
        self._vao.clear()
