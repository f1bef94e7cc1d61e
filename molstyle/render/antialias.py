"""Image-space anti-aliasing (FXAA-class, shaders/post/fxaa.frag) after the post
effects, and the jitter of progressive accumulation (render/accumulate.py).

FXAA needs the colour only: one pass from the chain's result into the G-buffer's
other colour target (the chain is done with both), inside the rectangle where
the molecule and the effects drew (the rest is copied: flat background), and
there only on edges: the input is copied first and flat pixels discard. The front
ends turn it on (`molview render`, the window); the Renderer's default is off,
so effect tests measure the effects' own pixels.
"""
import moderngl

from molstyle.render.postchain import FULLSCREEN
from molstyle.render.programs import set_uniforms

FXAA_FRAGMENT = "post/fxaa.frag"


class FXAA:
    def __init__(self, ctx: moderngl.Context, programs):
        self.ctx, self.programs = ctx, programs
        self._vao = None

    def run(self, gbuffer, texture: moderngl.Texture, region=None) -> moderngl.Texture:
        """`texture` (one of the G-buffer's colour targets) anti-aliased into the
        other; only inside `region` (x, y, w, h: where the molecule and its
        effects drew, None: everywhere), the rest copied as it is."""
        program = self.programs.get(FULLSCREEN, FXAA_FRAGMENT)
        if self._vao is None:
            self._vao = self.ctx.vertex_array(program, [])
        output = gbuffer.other(texture)
        target = gbuffer.target_for(output)
        # the input first: the flat pixels FXAA leaves alone discard (shaders/post/fxaa.frag)
        self.ctx.copy_framebuffer(target, gbuffer.target_for(texture))
        if region is not None:
            target.scissor = tuple(int(v) for v in region)
        target.use()
        texture.use(location=0)
        width, height = gbuffer.size
        set_uniforms(program, {"t_color": 0, "u_texel": (1.0 / width, 1.0 / height)})
        self._vao.render(moderngl.TRIANGLES, vertices=3)
        target.scissor = None
        return output

    def release(self) -> None:
        if self._vao is not None:
            self._vao.release()
            self._vao = None


def halton(index: int, base: int) -> float:
    """The index-th element (from 1) of the van der Corput sequence in `base`."""
    result, fraction = 0.0, 1.0
    while index > 0:
        fraction /= base
        result += fraction * (index % base)
        index //= base
    return result


def jitter(index: int):
    """Sub-pixel offset (pixels, in (-0.5, 0.5)) for accumulation frame `index`:
    a Halton (2, 3) set, which covers the pixel evenly at any count; 0: none."""
    if index <= 0:
        return 0.0, 0.0
    return halton(index, 2) - 0.5, halton(index, 3) - 0.5
