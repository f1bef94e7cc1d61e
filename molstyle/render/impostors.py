"""GPU side of ball-and-stick as ray-cast impostors, parallel to scene.SceneDrawables.

Each atom and each bond is one quad (a half-bond where two shader instances
share the bond: instances.BondInstances); the fragment shader casts a
ray against the exact sphere or cylinder and writes its depth through
gl_FragDepth and its exact normal into the G-buffer (shaders/scene_impostor.frag).
On a CPU renderer the cost of a mesh is its vertices (80+ triangles an atom, on
one thread); an impostor has 4 vertices (two triangles) an atom or bond and
costs fill rate, which the adaptive resolution and culling can cut. Where the
spheres are a few pixels (a large molecule), the scene pass draws each atom as
one point sprite instead of its quad (points_pay; geometry/sphere_impostor.vert,
POINT_SPRITE): the same rays, one primitive instead of two.

The groups have the same shape as the mesh's (scene.Group), over the same
instance arrays (instances.SceneGeometry), so the scene pass, the hull and the
shadow pass draw either (scene.Drawables); the proxies stand where the meshes do
(`sphere`, `cylinder`), with the same `a_position` attribute.
"""
from dataclasses import dataclass
from typing import Dict, Optional, Sequence

import moderngl
import numpy as np

from molstyle.providers.shaders import ResolvedShader
from molstyle.render.instances import SceneGeometry, instance_layout
from molstyle.render.programs import ProgramCache
from molstyle.render.scene import Draw, Drawables, Mesh, scene_defines

SPHERE_IMPOSTOR_VERTEX = "geometry/sphere_impostor.vert"
CYLINDER_IMPOSTOR_VERTEX = "geometry/cylinder_impostor.vert"
IMPOSTOR_FRAGMENT = "scene_impostor.frag"
IMPOSTOR_HULL_FRAGMENT = "scene_impostor_hull.frag"
IMPOSTOR_DEPTH_FRAGMENT = "scene_impostor_depth.frag"
DEPTH_COPY_UNIT = 12          # texture unit of the pre-pass depth copy (shadow maps use 8-11)
# (vertex, fragment, defines) of the hull pass: atoms, then bonds (scene.HULL_PROGRAMS' order)
IMPOSTOR_HULL_PROGRAMS = (
    (SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_HULL_FRAGMENT, {"HULL": True, "FAR_SIDE": True}),
    (CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_HULL_FRAGMENT, {"HULL": True, "FAR_SIDE": True, "CONNECTOR": True}))
# the hull's gap passes (render/hull_gaps.py): atoms, then bonds
IMPOSTOR_GAP_PROGRAMS = tuple((vertex, fragment, {**defines, "HULL_GAPS": True})
                              for vertex, fragment, defines in IMPOSTOR_HULL_PROGRAMS)
# the shadow pass: atoms, then bonds (scene.SHADOW_PROGRAMS' order)
IMPOSTOR_SHADOW_PROGRAMS = (
    (SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {"FAR_SIDE": True}),
    (CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {"FAR_SIDE": True, "CONNECTOR": True}))


# `auto` draws impostors from this many atoms on. Measured on llvmpipe at 1024x768
# (bench/scaling.py and bench/fps.py --geometry, docs/benchmark.md): impostors win at
# every size, from water (scene pass 9 vs 15 ms) and C60 (28 vs 60 ms) to 1k atoms
# (4x) and 1M (5x), so `auto` means impostors; `mesh` stays for comparison and for
# drivers where fragment depth writes are slow.
AUTO_IMPOSTOR_ATOMS = 0
GEOMETRY_MODES = ("auto", "mesh", "impostor")


def choose_geometry(mode: str, n_atoms: int) -> str:
    """"mesh" or "impostor" for a molecule of n_atoms, as `mode` asks."""
    if mode not in GEOMETRY_MODES:
        raise ValueError(f"geometry {mode!r}: expected one of {', '.join(GEOMETRY_MODES)}")
    if mode == "auto":
        return "impostor" if n_atoms >= AUTO_IMPOSTOR_ATOMS else "mesh"
    return mode


def impostor_program_variants(shader_glsl: str):
    """The scene programs for one object shader (for variants.py): one pass, and the
    shading pass after the depth pre-pass."""
    for vertex, connector in ((SPHERE_IMPOSTOR_VERTEX, {}), (CYLINDER_IMPOSTOR_VERTEX, {"CONNECTOR": True})):
        yield vertex, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"', **connector}
        yield vertex, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"', **connector, **TESTED}
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {}
    yield CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {"CONNECTOR": True}
    # atoms as point sprites (POINTS_OF): the same three
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"', **SPRITE}
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"', **SPRITE, **TESTED}
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, SPRITE


TESTED = {"FRONT_PLANE": True, "DEPTH_TESTED": True}
SPRITE = {"POINT_SPRITE": True}
# an atom group's point-sprite draw of each scene kind (impostors' points_pay)
POINTS_OF = {"single": "points", "depth": "points depth", "shade": "points shade"}


@dataclass
class PointDraw(Draw):
    """A draw of an atom group's rows as points, one vertex a row (not instanced)."""

    def render(self, vao, count: int) -> None:
        vao.render(moderngl.POINTS, vertices=count)


def point_vertex_array(ctx: moderngl.Context, program, rows: moderngl.Buffer,
                       colour: bool = True) -> moderngl.VertexArray:
    """The atom rows (instances.instance_layout) as per-vertex attributes."""
    fmt, *names = instance_layout(False, colour, program)
    return ctx.vertex_array(program, [(rows, fmt[:-len("/i")], *names)])


def quad():
    """The atom's proxy: corners (+-1, +-1, 0), two counter-clockwise triangles."""
    vertices = np.array([(-1, -1, 0), (1, -1, 0), (-1, 1, 0), (1, 1, 0)], np.float32)
    return vertices, np.array([(0, 1, 2), (2, 1, 3)], np.int32)


class ImpostorDrawables(Drawables):
    """Instance buffers and vertex arrays for impostors, one Group per shader instance:
    each with a "single" draw, and "depth" and "shade" for the pre-pass and after it."""

    geometry = "impostor"
    hull_programs = IMPOSTOR_HULL_PROGRAMS
    gap_programs = IMPOSTOR_GAP_PROGRAMS
    shadow_programs = IMPOSTOR_SHADOW_PROGRAMS

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, geometry: SceneGeometry,
                 shaders: Dict[str, ResolvedShader], shadow_maps: Optional[int] = None,
                 lights: Optional[Sequence] = None):
        self.ctx = ctx
        self.shadow_maps, self.lights = shadow_maps, lights   # scene.scene_defines
        self.sphere = Mesh(ctx, *quad())
        self.cylinder = Mesh(ctx, *quad())   # laid along the bond by geometry/cylinder_impostor.vert
        self.groups = []
        self.use_prepass = None                    # None: by prepass_pays(); True / False: forced
        self._targets: Dict[int, "PrepassTargets"] = {}
        self.proxy_area = 0.0                      # the quads' area, square angstrom (overdraw)
        self.atom_area, self.atom_count, self.max_radius = 0.0, 0, 0.0   # the atoms' quads (points_pay)
        self.use_points = None                     # None: by points_pay(); True / False: forced
        self.points = False                        # the last scene pass drew atoms as points
        # moderngl reports GL_POINT_SIZE_RANGE (not the aliased range; llvmpipe: 1 to 255 both)
        self.max_point_size = float(ctx.info.get("GL_POINT_SIZE_RANGE", (1.0, 1.0))[1])
        for name, atoms in geometry.atoms.items():
            self._add(programs, shaders[name], False, atoms.interleaved(), SPHERE_IMPOSTOR_VERTEX)
        for name, bonds in geometry.bonds.items():
            # the hull outlines the group's own rows (whole bonds, halves drawn alone)
            self._add(programs, shaders[name], True, bonds.interleaved(), CYLINDER_IMPOSTOR_VERTEX)

    def _add(self, programs, shader, connector, data, vertex):
        group = self._group(self.ctx, shader, connector, data, None)
        if group is None:
            return
        self.proxy_area += proxy_area(data, connector)
        defines = scene_defines(shader, connector, self.shadow_maps, self.lights)
        self._add_draw(group, "single", programs.get(vertex, IMPOSTOR_FRAGMENT, defines))
        # the depth pre-pass reads no colour (its programs have no a_color)
        self._add_draw(group, "depth", programs.get(vertex, IMPOSTOR_DEPTH_FRAGMENT,
                                                    {"CONNECTOR": True} if connector else {}),
                       colour=False)
        self._add_draw(group, "shade", programs.get(vertex, IMPOSTOR_FRAGMENT, {**defines, **TESTED}))
        if connector:
            return
        self.atom_area += proxy_area(data, False)
        self.atom_count += len(data)
        self.max_radius = max(self.max_radius, float(data[:, 3].max()))
        for kind, fragment, extra, colour in (("single", IMPOSTOR_FRAGMENT, defines, True),
                                              ("depth", IMPOSTOR_DEPTH_FRAGMENT, {}, False),
                                              ("shade", IMPOSTOR_FRAGMENT, {**defines, **TESTED}, True)):
            program = programs.get(vertex, fragment, {**extra, **SPRITE})
            group.draws[POINTS_OF[kind]] = PointDraw(
                program, point_vertex_array(self.ctx, program, group.instances, colour), colour)

    def _kind(self, group, kind: str) -> str:
        """An atom group's point-sprite draw where self.points says, else `kind`."""
        points = POINTS_OF.get(kind)
        return points if self.points and points in group.draws else kind

    def draw_scene(self, frame, values: Dict[str, object], blocks: Dict[str, bytes],
                   culled=None) -> None:
        """The scene pass (the renderer has cleared the G-buffer and set the depth test).

        A ray-cast depth turns the early depth test off, so in one pass every
        fragment of every quad is shaded, hidden or not. With the pre-pass the
        depth is ray-cast first with a cheap shader; the shading pass then draws
        quads in front of their objects with the depth test on and depth writes
        off, and only the visible fragments are shaded: the same pixels, less work.
        `culled` (culling.SceneCulling) draws only the instances that can be seen.
        """
        gbuffer = frame.gbuffer
        prepass = self.use_prepass if self.use_prepass is not None else self.prepass_pays(frame)
        self.points = self.use_points if self.use_points is not None else self.points_pay(frame)
        if self.points:
            values = {**values, **sprite_uniforms(frame)}
            self.ctx.enable(moderngl.PROGRAM_POINT_SIZE)
        try:
            self._draw_scene(frame, gbuffer, prepass, values, blocks, culled)
        finally:
            if self.points:
                self.ctx.disable(moderngl.PROGRAM_POINT_SIZE)

    def _draw_scene(self, frame, gbuffer, prepass, values, blocks, culled) -> None:
        if not prepass:
            self._draw_groups("single", values, blocks, culled)
            return
        targets = self._prepass_targets(gbuffer)
        targets.depth_fbo.use()
        with frame.timer.measure("depth prepass"):
            self._draw_groups("depth", {}, blocks, culled, shaded=False)
        with frame.timer.measure("depth copy"):
            # all of it: scissored to the molecule, llvmpipe's blit measured slower (1.7 vs 1.2 ms on water)
            self.ctx.copy_framebuffer(targets.copy_fbo, gbuffer.normal_fbo)   # one colour + depth, like the copy
        gbuffer.fbo.use()
        gbuffer.fbo.depth_mask = False
        self.ctx.depth_func = "<="
        targets.copy_depth.use(location=DEPTH_COPY_UNIT)
        try:
            self._draw_groups("shade", {**values, "t_scene_depth": DEPTH_COPY_UNIT}, blocks, culled)
        finally:
            gbuffer.fbo.depth_mask = True
            self.ctx.depth_func = "<"

    def prepass_pays(self, frame) -> bool:
        """The pre-pass's choice for this frame (prepass_pays, over this scene's quads)."""
        return prepass_pays(self.quad_pixels(frame), self.overdraw(frame), shadowed=bool(self.shadow_maps))

    def points_pay(self, frame) -> bool:
        """Draw the atoms as points this frame (see points_pay below)?"""
        if self.atom_count < POINTS_MIN_ATOMS:
            return False
        scale = self._pixels_per_unit(frame)
        camera = frame.camera
        if not camera.orthographic:
            # the nearest atom is the largest: pixels per unit grow as 1 / distance
            nearest = max(frame.depth_range[0], camera.near, 1e-6)
            scale *= camera.distance / nearest
        return points_pay(self.atom_area * self._pixels_per_unit(frame) ** 2 / self.atom_count,
                          2.0 * self.max_radius * scale, self.max_point_size)

    def overdraw(self, frame) -> float:
        """About how many quads cover each pixel of the molecule's rectangle (all
        quads at the scale of the molecule's centre)."""
        width, height = frame.gbuffer.size
        region = frame.region
        area = width * height if region is None else max(region[2] * region[3], 1)
        return self.proxy_area * self._pixels_per_unit(frame) ** 2 / area

    def quad_pixels(self, frame) -> float:
        """The quads' mean area in pixels (at the scale of the molecule's centre)."""
        quads = sum(group.count for group in self.groups)
        return self.proxy_area * self._pixels_per_unit(frame) ** 2 / max(quads, 1)

    @staticmethod
    def _pixels_per_unit(frame) -> float:
        return frame.gbuffer.size[1] / max(frame.camera.viewport_height, 1e-9)

    def _prepass_targets(self, gbuffer) -> "PrepassTargets":
        key = id(gbuffer)   # PrepassTargets holds the G-buffer: its id is not reused
        if key not in self._targets:
            if len(self._targets) >= 2:    # the renderer keeps two G-buffers at most
                self._release_targets()
            self._targets[key] = PrepassTargets(self.ctx, gbuffer)
        return self._targets[key]

    def _release_targets(self) -> None:
        for targets in self._targets.values():
            targets.release()
        self._targets.clear()

    def release(self) -> None:
        super().release()
        self._release_targets()


# The pre-pass ray-casts every fragment once more and draws every quad twice; it
# saves the shading of hidden fragments. Measured (bench/prepass.py: one pass and
# pre-pass interleaved, llvmpipe 1024x768, pre-pass / one-pass frame time):
# - unshadowed shading (default) loses at every size the reference set has: water
#   1.43 (0.6 quads a pixel), C60 1.09 (1.2), NaCl 1.02-1.04 (1.9), 4HHB ball-and-stick
#   1.16 (1.3), 9BHH 1.32 (1.4); 9BHH zoomed 2x 1.15 (5.7); it pays from about ten
#   quads a pixel (9BHH zoomed 4x: 0.95 at 10.9)
# - shading that reads shadow maps (education) gains wherever quads overlap and are
#   not tiny: C60 0.85-0.89, NaCl 0.79-1.00, 4HHB 0.84-0.86, 9BHH zoomed 2x and 4x 0.76
#   and 0.59; water (0.6 quads a pixel) 1.02-1.12; 9BHH's quads of 4-6 pixels break
#   even (0.95-1.08 as one quad a bond, 0.83-1.17 as two: two runs), below which the
#   second pass over the quads costs more than the shading it saves.
PREPASS_MIN_QUAD_PIXELS = 5.0
PREPASS_MIN_OVERDRAW = 8.0              # unshadowed
PREPASS_MIN_OVERDRAW_SHADOWED = 1.0


def prepass_pays(quad_pixels: float, overdraw: float, shadowed: bool = False) -> bool:
    """Draw the depth pre-pass? `quad_pixels`: the quads' mean area in pixels;
    `overdraw`: how many quads cover a pixel of the molecule's rectangle."""
    least = PREPASS_MIN_OVERDRAW_SHADOWED if shadowed else PREPASS_MIN_OVERDRAW
    return quad_pixels >= PREPASS_MIN_QUAD_PIXELS and overdraw >= least


# Atoms as point sprites (one vertex each) against quads (four vertices, two
# triangles each, instanced): llvmpipe's cost per primitive dominates where the
# spheres are a few pixels. Measured (points / quads frame time, same rounds,
# llvmpipe 1024x768, ball-and-stick; bench/points.py 9BHH zoomed to atom quads of a
# mean area in pixels): 0.89-0.94 at 6.8, 0.98-1.00 at 27, 1.01-1.04 at 61, 0.98-1.07
# at 109; 1CRN tiled to 1M atoms (1.7 pixels, bench/quad_floor.py): 0.95-0.96 (0.99
# and 1.11 with a quarter-pixel margin round the square). The square round a sphere holds more pixels than its quad
# (the box of the projected square), so points stop paying from about 30 pixels.
POINTS_MAX_QUAD_PIXELS = 32.0
# below this many atoms the primitives saved are worth little (1M quads 426 ms, as
# points 189: about 2 ms for 10k) and the picture may move a colour level in a pixel
# (the ray's last bits): small molecules keep their quads
POINTS_MIN_ATOMS = 10_000
# the largest sphere's square (its nearest, widest atom: the tangent cone widens it
# and the margins add a tenth of a pixel) must stay well inside the context's largest point
POINT_SIZE_SHARE = 0.5


def points_pay(quad_pixels: float, largest_pixels: float, max_point_size: float) -> bool:
    """Draw atoms as points? `quad_pixels`: the atoms' mean quad area in pixels;
    `largest_pixels`: the largest sphere's diameter in pixels at its nearest."""
    return quad_pixels <= POINTS_MAX_QUAD_PIXELS and largest_pixels <= POINT_SIZE_SHARE * max_point_size


def sprite_uniforms(frame) -> Dict[str, object]:
    """What a point sprite's fragment needs to cast its ray from gl_FragCoord."""
    inverse = np.linalg.inv(np.asarray(frame.camera.projection, np.float64)).astype("f4")
    return {"u_viewport": tuple(float(v) for v in frame.gbuffer.size),
            "u_inverse_projection": tuple(inverse.T.flatten())}


def proxy_area(rows: np.ndarray, connector: bool) -> float:
    """The area of the group's quads (instance rows, instances.instance_layout): an
    atom's square of side 2r; a bond row's rectangle, 2r across its length plus r."""
    if connector:
        radii = rows[:, 6].astype(float)
        lengths = np.linalg.norm(rows[:, 3:6] - rows[:, 0:3], axis=1)
        return float(np.sum(2.0 * radii * (lengths + radii)))
    return float(np.sum((2.0 * rows[:, 3].astype(float)) ** 2))


class PrepassTargets:
    """For one G-buffer: a depth-only target over its depth, and the copy the shading reads."""

    def __init__(self, ctx: moderngl.Context, gbuffer):
        self.gbuffer = gbuffer
        self.depth_fbo = ctx.framebuffer(depth_attachment=gbuffer.depth)
        # the blit copies depth with colour; the colour copy is not used
        self.copy_color = ctx.texture(gbuffer.size, 4)
        self.copy_depth = ctx.depth_texture(gbuffer.size)
        self.copy_depth.compare_func = ""
        self.copy_depth.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.copy_fbo = ctx.framebuffer(color_attachments=[self.copy_color],
                                        depth_attachment=self.copy_depth)

    def release(self) -> None:
        for obj in (self.depth_fbo, self.copy_fbo, self.copy_color, self.copy_depth):
            obj.release()
