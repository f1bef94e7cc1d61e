"""Closing the threads of background between two hull lines (issue 13, point 8).

In the back layers of a crystal two outlines often lie one or two pixels apart,
and the background between them reads as a white hairline. A closing pass over
the image removed them but cost more than the whole hull (60-100 ms a frame on
llvmpipe). This does it with the hull's own quads, drawn twice more on the
background only (they stand behind everything, so the depth test drops every
other pixel before its fragment shader runs):

1. every line one pixel wider (its inner ring) into an RGBA8 key target, blended
   by MIN: each background pixel keeps the least and greatest depth level of the
   objects whose rings lie over it (common/hull.glsl: hull_level);
2. every line `hull_bridge` pixels wider into the G-buffer, in the outline
   colour, where such a ring's object lies more than APART_RADII atom radii
   nearer or farther than its own: the pixel is within one pixel of another
   line and within `hull_bridge` of this one, so the gap it lies in is at most
   that wide. A gap one wider is left alone (its middle pixel is a pixel too
   far from both lines for either's inner ring).

The depth rule keeps an atom's line and its own bond's apart: with any two lines
bridged, the corners where they meet grew one-pixel teeth (anthracene). Filled
pixels keep the quads' depth, just inside the far plane.
Only the impostor hull has these passes (Drawables.gap_programs).
"""
from typing import Dict, Optional

import moderngl
import numpy as np

from molstyle.render.programs import ProgramCache, set_uniforms
from molstyle.render.scene import Drawables, Mesh, vertex_array
from molstyle.shading.outline import HullOutline

KEY_UNIT = 13        # texture unit of the key target in pass 2 (shadows 8-11, depth copy 12)
INNER_PIXELS = 1.0   # the ring of a line whose key marks the background
# Two lines are bridged only where their objects lie this many typical atom radii
# apart in depth: one layer seen past another, not an atom and its own bond.
APART_RADII = 2.0


RING_SEGMENTS = 16   # sides of an atom's ring (common/hull.glsl: RING_SEGMENTS)


def ring():
    """An atom's ring, (cos, sin, 0) inner and (cos, sin, 1) outer corners, counter-clockwise
    as impostors.quad's (geometry/sphere_impostor.vert scales them round the line)."""
    angles = np.arange(RING_SEGMENTS) * 2.0 * np.pi / RING_SEGMENTS
    circle = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    vertices = np.vstack([np.c_[circle, np.zeros(RING_SEGMENTS)], np.c_[circle, np.ones(RING_SEGMENTS)]])
    i = np.arange(RING_SEGMENTS)
    j, o = (i + 1) % RING_SEGMENTS, RING_SEGMENTS
    triangles = np.vstack([np.stack([i, o + i, j], 1), np.stack([j, o + i, o + j], 1)])
    return vertices.astype(np.float32), triangles.astype(np.int32)


def strips():
    """A bond's two side strips, (along, side, 0 inner or 1 outer) corners counter-clockwise
    as impostors.quad's (geometry/cylinder_impostor.vert lays them along the bond): on
    llvmpipe a quad's pixels cost even where the depth test drops them, and a bond's
    whole quad is several times the strips' area."""
    vertices, triangles = [], []
    for side in (-1.0, 1.0):
        n = len(vertices)
        first, second = (0.0, 1.0) if side > 0 else (1.0, 0.0)   # the lower row first
        vertices += [(-1.0, side, first), (1.0, side, first), (-1.0, side, second), (1.0, side, second)]
        triangles += [(n, n + 1, n + 2), (n + 2, n + 1, n + 3)]
    return np.array(vertices, np.float32), np.array(triangles, np.int32)


def bridge(group) -> int:
    """The widest gap, in pixels, the group's lines bridge (HullOutline.hull_bridge)."""
    return int(group.source.shader.properties.get("hull_bridge", HullOutline.hull_bridge.default))


class HullGaps:
    """The key target (the G-buffer's size) and the gap programs' vertex arrays."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, drawables: Drawables):
        self.ctx = ctx
        self.programs = [programs.get(*p) for p in drawables.gap_programs]
        self.meshes = (Mesh(ctx, *ring()), Mesh(ctx, *strips())) if self.programs else ()
        self.vaos: Dict[int, moderngl.VertexArray] = {}
        self.keys: Optional[moderngl.Texture] = None
        self.fbo = self.clear_fbo = self.depth = None

    def _vao(self, group):
        """The gap program's vertex array over the hull group's rows (made once)."""
        if id(group) not in self.vaos:
            connector = group.source.connector
            buffer = group.buffer if group.buffer is not None else group.source.instances
            self.vaos[id(group)] = vertex_array(self.ctx, self.programs[connector], self.meshes[connector],
                                                buffer, connector, colour=False)
        return self.vaos[id(group)]

    def _target(self, gbuffer) -> None:
        if self.keys is not None and self.keys.size == tuple(gbuffer.size) and self.depth is gbuffer.depth:
            return
        self._release_target()
        self.keys = self.ctx.texture(tuple(gbuffer.size), 4, dtype="f1")
        self.keys.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.depth = gbuffer.depth      # tested, never written: the scene's
        self.fbo = self.ctx.framebuffer(color_attachments=[self.keys], depth_attachment=gbuffer.depth)
        self.clear_fbo = self.ctx.framebuffer(color_attachments=[self.keys])   # clear() would clear depth too

    def draw(self, frame, groups, view: bytes, projection: bytes) -> None:
        """Both passes for the hull groups drawn this frame (their uniforms as the hull's)."""
        groups = [g for g in groups if bridge(g) > 0] if self.programs else []
        if not groups:
            return
        self._target(frame.gbuffer)
        pixel = 2.0 / frame.size[1]          # one pixel in clip space per unit w
        self.clear_fbo.clear(1.0, 1.0, 1.0, 1.0)   # no key (keys are at most 254)
        self.fbo.use()
        self.fbo.depth_mask = False
        self.ctx.enable(moderngl.BLEND)
        self.ctx.blend_equation = moderngl.MIN
        self._pass(groups, 1, lambda g: INNER_PIXELS * pixel, view, projection, frame.depth_range)
        self.ctx.blend_equation = moderngl.FUNC_ADD
        self.ctx.disable(moderngl.BLEND)
        frame.gbuffer.fbo.use()
        self.keys.use(KEY_UNIT)
        self._pass(groups, 2, lambda g: bridge(g) * pixel, view, projection, frame.depth_range)

    def _pass(self, groups, mode: int, extra, view: bytes, projection: bytes, depth_range) -> None:
        for group in groups:
            program = self.programs[group.source.connector]
            set_uniforms(program, {key: group.program[key].value
                                   for key in ("u_hull_size", "u_hull_limit", "u_hull_taper") if key in group.program})
            set_uniforms(program, {"u_hull_mode": mode, "u_hull_extra": extra(group),
                                   "u_hull_depth_range": tuple(float(d) for d in depth_range),
                                   "u_hull_apart": APART_RADII * group.atom_radius, "t_hull_keys": KEY_UNIT,
                                   "u_outline_color": group.source.shader.uniforms["u_outline_color"]})
            program["u_view"].write(view)
            program["u_projection"].write(projection)
            self._vao(group).render(moderngl.TRIANGLES, instances=group.count)

    def _release_target(self) -> None:
        for obj in (self.fbo, self.clear_fbo, self.keys):
            if obj is not None:
                obj.release()
        self.keys = self.fbo = self.clear_fbo = self.depth = None

    def release(self) -> None:
        self._release_target()
        for vao in self.vaos.values():
            vao.release()
        self.vaos.clear()
        for mesh in self.meshes:
            mesh.release()
        self.meshes = ()
