"""The post-effect chain: effects in stylesheet order, ping-ponging two colour targets.

Each effect's pass (render/effects/) gets a PostFrame: the frame (render/frame.py),
its input colour, the target to write, and small helpers so that a multi-pass
effect stays one class.
"""
from dataclasses import dataclass
from typing import Dict, Mapping, Optional, Sequence, Tuple

import moderngl

from molstyle.providers.shaders import ResolvedShader
from molstyle.render.effects import effect_pass
from molstyle.render.frame import Frame
from molstyle.render.programs import ProgramCache, set_uniforms
from molstyle.render.region import Rect, grown, scaled

FULLSCREEN = "post/fullscreen.vert"
# Uniforms every post pass may read (PostFrame.common_uniforms); samplers are t_<name>.
POST_UNIFORMS = frozenset({"u_near", "u_far", "u_orthographic", "u_texel", "u_depth_range",
                           "u_projection"})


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
    """What one effect's run() gets: the frame, its input and output, the chain's helpers."""
    frame: Frame
    ctx: moderngl.Context
    programs: ProgramCache
    scratch: Scratch
    color: moderngl.Texture              # this effect's input
    output: moderngl.Framebuffer         # where this effect writes its result
    _vao_cache: dict
    # where the pass that writes `output` runs (None: everywhere); the chain has
    # already filled the output outside it with what the input holds there (the
    # background), so pixels outside keep it (render/region.py)
    region: Optional[Rect] = None

    @property
    def camera(self):
        return self.frame.camera

    @property
    def gbuffer(self):
        return self.frame.gbuffer

    @property
    def size(self) -> Tuple[int, int]:
        return self.frame.gbuffer.size

    @property
    def pixel_scale(self) -> float:
        return self.frame.pixel_scale

    @property
    def depth(self) -> moderngl.Texture:
        return self.gbuffer.depth

    @property
    def normal(self) -> moderngl.Texture:
        return self.gbuffer.normal

    @property
    def id(self) -> moderngl.Texture:
        """The object IDs (shaders/common/object_id.glsl), there when the effect needs "id"."""
        return self.gbuffer.id

    def program(self, fragment: str, defines: Mapping[str, object] = None) -> moderngl.Program:
        return self.programs.get(FULLSCREEN, fragment, defines)

    def common_uniforms(self, size) -> Dict[str, object]:
        c = self.camera
        return {"u_near": c.near, "u_far": c.far, "u_orthographic": c.orthographic,
                "u_texel": (1.0 / size[0], 1.0 / size[1]),
                "u_depth_range": tuple(float(v) for v in self.frame.depth_range),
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
    """The stylesheet's post effects, one pass object each, run first to last."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, effects: Sequence[ResolvedShader]):
        self.ctx = ctx
        self.programs = programs
        self.resolved = tuple(effects)
        self.effects = [effect_pass(r.shader.name)() for r in self.resolved]
        # the scene pass writes object IDs only for a chain that reads them
        self.needs_id = any("id" in r.shader.needs for r in self.resolved)
        self.scratch = Scratch(ctx)
        self.vaos: dict = {}

    def signature(self) -> Tuple:
        return tuple((r.instance, r.shader.name) for r in self.resolved)

    def update_properties(self, effects: Sequence[ResolvedShader]) -> None:
        """Same effects, new property values: nothing to rebuild."""
        self.resolved = tuple(effects)

    def run(self, frame: Frame) -> moderngl.Texture:
        """Runs every effect; returns the colour texture that holds the result.

        `frame.region`: where the scene drew (None: anywhere). Each effect's output
        pass then runs only there, grown by the effect's reach; what lies outside
        is the flat background (`_background`)."""
        gbuffer = frame.gbuffer
        current, region = gbuffer.color, frame.region
        for resolved, effect in zip(self.resolved, self.effects):
            post = PostFrame(frame, self.ctx, self.programs, self.scratch, current,
                             gbuffer.target_for(gbuffer.other(current)), self.vaos)
            with frame.timer.measure(resolved.instance):
                region = grown(region, effect.reach(post, resolved.properties), post.size)
                if region is not None:
                    self._background(post.output, frame)
                post.region = region
                effect.run(post, resolved.properties)
            current = gbuffer.other(current)
        self.last_region = region   # where the result differs from the background (antialias.py)
        return current

    @staticmethod
    def _background(output: moderngl.Framebuffer, frame: Frame) -> None:
        """The output outside the effect's region: what the input holds there, the
        background as GBuffer.clear left it (the scene draws inside frame.region,
        each effect inside its grown region). A clear costs a fraction of the copy
        it replaces (a full-screen blit, 2.5 ms at 1024x768 on llvmpipe)."""
        r, g, b = (c / 255.0 for c in frame.camera.bgcolor)
        output.clear(r, g, b, 0.0)

    def release(self) -> None:
        for effect in self.effects:
            effect.release()
        for vao in self.vaos.values():
            vao.release()
        self.vaos.clear()
        self.scratch.release()
