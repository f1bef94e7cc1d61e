"""The post-effect chain: effects in stylesheet order, ping-ponging two colour targets.

Each effect gets a PostFrame: its input colour, the G-buffer (depth, normal), the
target to write, and small helpers so that a multi-pass effect stays one class.
"""
from dataclasses import dataclass
from typing import Callable, Dict, Mapping, Optional, Sequence, Tuple

import moderngl
import numpy as np

from molstyle.providers.camera import Camera
from molstyle.providers.shaders import ResolvedShader
from molstyle.render.programs import ProgramCache, set_uniforms
from molstyle.render.region import Rect, grown, scaled
from molstyle.render.targets import GBuffer

FULLSCREEN = "post/fullscreen.vert"
# Uniforms every post pass may read (PostFrame.common_uniforms); samplers are t_<name>.
POST_UNIFORMS = frozenset({"u_near", "u_far", "u_orthographic", "u_texel", "u_depth_range",
                           "u_projection"})


def half_size(size: Tuple[int, int]) -> Tuple[int, int]:
    """A half-resolution target's size (odd sizes round up: every pixel has its texel)."""
    return max(1, (size[0] + 1) // 2), max(1, (size[1] + 1) // 2)


class Scratch:
    """Intermediate render targets, cached by key and size, reused every frame."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._targets: Dict[Tuple, Tuple[moderngl.Texture, moderngl.Framebuffer]] = {}
        self._many: Dict[Tuple, Tuple[Tuple[moderngl.Texture, ...], moderngl.Framebuffer]] = {}

    def get(self, key, size, components=4, dtype="f1") -> Tuple[moderngl.Texture, moderngl.Framebuffer]:
        full_key = (key, tuple(size), components, dtype)
        if full_key not in self._targets:
            texture = self.ctx.texture(size, components, dtype=dtype)
            texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
            texture.repeat_x = texture.repeat_y = False
            self._targets[full_key] = (texture, self.ctx.framebuffer(color_attachments=[texture]))
        return self._targets[full_key]

    def get_many(self, key, size, count, components=4, dtype="f1"
                 ) -> Tuple[Tuple[moderngl.Texture, ...], moderngl.Framebuffer]:
        """`count` textures behind one framebuffer (multiple render targets), cached like get."""
        full_key = ("mrt", key, tuple(size), count, components, dtype)
        if full_key not in self._many:
            textures = tuple(self.get((key, i), size, components, dtype)[0] for i in range(count))
            self._many[full_key] = (textures, self.ctx.framebuffer(color_attachments=list(textures)))
        return self._many[full_key]

    def release(self) -> None:
        for _, fbo in self._many.values():
            fbo.release()
        self._many.clear()
        for texture, fbo in self._targets.values():
            fbo.release()
            texture.release()
        self._targets.clear()


@dataclass
class PostFrame:
    ctx: moderngl.Context
    programs: ProgramCache
    scratch: Scratch
    gbuffer: GBuffer
    camera: Camera
    color: moderngl.Texture              # this effect's input
    output: moderngl.Framebuffer         # where this effect writes its result
    depth_range: Tuple[float, float]     # the molecule's own front/back view distance
    pixel_ratio: float = 1.0
    _vao_cache: Optional[dict] = None
    # selection -> (front, back) view distances of the atoms it picks, or None if none;
    # the renderer computes it once per view (an effect may focus on a selection)
    selection_depth_range: Optional[Callable[[Mapping], Optional[Tuple[float, float]]]] = None
    # where the pass that writes `output` runs (None: everywhere); the chain has
    # already copied the input there, so pixels outside keep it (render/region.py)
    region: Optional[Rect] = None

    @property
    def size(self) -> Tuple[int, int]:
        return self.gbuffer.size

    @property
    def depth(self) -> moderngl.Texture:
        return self.gbuffer.depth

    @property
    def normal(self) -> moderngl.Texture:
        return self.gbuffer.normal

    def program(self, fragment: str, defines: Mapping[str, object] = None) -> moderngl.Program:
        return self.programs.get(FULLSCREEN, fragment, defines)

    def common_uniforms(self, size) -> Dict[str, object]:
        c = self.camera
        return {"u_near": c.near, "u_far": c.far, "u_orthographic": c.orthographic,
                "u_texel": (1.0 / size[0], 1.0 / size[1]),
                "u_depth_range": tuple(float(v) for v in self.depth_range),
                "u_projection": tuple(c.projection.T.astype("f4").ravel())}

    def draw(self, program: moderngl.Program, target: moderngl.Framebuffer,
             textures: Mapping[str, moderngl.Texture], uniforms: Mapping[str, object] = None,
             grow: Optional[float] = None) -> None:
        """One full-screen pass: bind `t_<name>` samplers, set uniforms, draw into target.

        The pass into `output` runs inside `region`. An intermediate pass runs
        everywhere unless it gives `grow`: then inside the region grown by that
        many (full-resolution) pixels, which must cover what later passes read."""
        for unit, (name, texture) in enumerate(textures.items()):
            texture.use(location=unit)
            set_uniforms(program, {f"t_{name}": unit})
        set_uniforms(program, {**self.common_uniforms(target.size), **dict(uniforms or {})})
        scissor = self._scissor(target, grow)
        if scissor is not None:
            target.scissor = scissor
        target.use()
        self._vao(program).render(moderngl.TRIANGLES, vertices=3)
        if scissor is not None:
            target.scissor = None   # the framebuffer's other users (clears) want all of it

    def _scissor(self, target, grow) -> Optional[Rect]:
        if self.region is None:
            return None
        if target is self.output:
            return self.region
        if grow is None:
            return None
        area = grown(self.region, grow, self.size)
        return None if area is None else scaled(area, self.size, target.size)

    def _vao(self, program):
        key = program.glo
        if key not in self._vao_cache:
            self._vao_cache[key] = self.ctx.vertex_array(program, [])
        return self._vao_cache[key]


class PostChain:
    """The stylesheet's post effects, one object each, run first to last."""

    def __init__(self, ctx: moderngl.Context, effects: Sequence[ResolvedShader]):
        self.ctx = ctx
        self.resolved = tuple(effects)
        self.effects = [r.shader() for r in self.resolved]
        self.scratch = Scratch(ctx)
        self.vaos: dict = {}

    def signature(self) -> Tuple:
        return tuple((r.instance, r.shader.name) for r in self.resolved)

    def update_properties(self, effects: Sequence[ResolvedShader]) -> None:
        """Same effects, new property values: nothing to rebuild."""
        self.resolved = tuple(effects)

    def run(self, programs, gbuffer: GBuffer, camera: Camera, depth_range, timer,
            pixel_ratio=1.0, selection_depth_range=None, region: Optional[Rect] = None) -> moderngl.Texture:
        """Runs every effect; returns the colour texture that holds the result.

        `region`: where the scene drew (None: anywhere). Each effect's output pass
        then runs only there, grown by the effect's reach; what lies outside is
        the input, copied."""
        current = gbuffer.color
        for resolved, effect in zip(self.resolved, self.effects):
            frame = PostFrame(self.ctx, programs, self.scratch, gbuffer, camera, current,
                              gbuffer.target_for(gbuffer.other(current)), depth_range,
                              pixel_ratio, self.vaos, selection_depth_range)
            with timer.measure(resolved.instance):
                region = grown(region, effect.reach(frame, resolved.properties), frame.size)
                if region is not None:
                    self.ctx.copy_framebuffer(frame.output, gbuffer.target_for(current))
                frame.region = region
                effect.run(frame, resolved.properties)
            current = gbuffer.other(current)
        return current

    def release(self) -> None:
        for effect in self.effects:
            effect.release()
        for vao in self.vaos.values():
            vao.release()
        self.vaos.clear()
        self.scratch.release()
