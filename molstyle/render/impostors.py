"""GPU side of ball-and-stick as ray-cast impostors, parallel to scene.SceneDrawables.

Each atom is one quad and each half-bond one box; the fragment shader casts a
ray against the exact sphere or cylinder and writes its depth through
gl_FragDepth and its exact normal into the G-buffer (shaders/scene_impostor.frag).
On a CPU renderer the cost of a mesh is its vertices (80+ triangles an atom, on
one thread); an impostor has 4 vertices an atom and costs fill rate, which the
adaptive resolution and culling can cut.

The groups have the same shape as the mesh's (scene.Group), over the same
instance arrays (instances.SceneGeometry), so the scene pass, the hull and the
shadow pass draw either. The hull and shadow passes ask the drawables which
programs to use (`hull_programs`, `shadow_programs`); the proxies stand where
the meshes do (`sphere`, `cylinder`), with the same `a_position` attribute.
"""
from typing import Dict, List

import moderngl
import numpy as np

from molstyle.providers.shaders import ResolvedShader
from molstyle.render.instances import SceneGeometry
from molstyle.render.programs import ProgramCache
from molstyle.render.scene import CYLINDER_LAYOUT, SPHERE_LAYOUT, Group, Mesh, scene_defines

SPHERE_IMPOSTOR_VERTEX = "geometry/sphere_impostor.vert"
CYLINDER_IMPOSTOR_VERTEX = "geometry/cylinder_impostor.vert"
IMPOSTOR_FRAGMENT = "scene_impostor.frag"
IMPOSTOR_HULL_FRAGMENT = "scene_impostor_hull.frag"
IMPOSTOR_DEPTH_FRAGMENT = "scene_impostor_depth.frag"
# (vertex, fragment, defines) of the hull pass: atoms, then bonds (hull.HULL_PROGRAMS' order)
IMPOSTOR_HULL_PROGRAMS = (
    (SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_HULL_FRAGMENT, {"HULL": True, "FAR_SIDE": True}),
    (CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_HULL_FRAGMENT, {"HULL": True, "FAR_SIDE": True, "CONNECTOR": True}))
# the shadow pass: atoms, then half-bonds (shadows.SHADOW_PROGRAMS' order)
IMPOSTOR_SHADOW_PROGRAMS = (
    (SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {"FAR_SIDE": True}),
    (CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_DEPTH_FRAGMENT, {"FAR_SIDE": True, "CONNECTOR": True}))


# `auto` draws impostors from this many atoms on (bench/scaling.py measures where
# they overtake meshes; see docs/benchmark.md, Scaling)
AUTO_IMPOSTOR_ATOMS = 10_000
GEOMETRY_MODES = ("auto", "mesh", "impostor")


def choose_geometry(mode: str, n_atoms: int) -> str:
    """"mesh" or "impostor" for a molecule of n_atoms, as `mode` asks."""
    if mode not in GEOMETRY_MODES:
        raise ValueError(f"geometry {mode!r}: expected one of {', '.join(GEOMETRY_MODES)}")
    if mode == "auto":
        return "impostor" if n_atoms >= AUTO_IMPOSTOR_ATOMS else "mesh"
    return mode


def impostor_program_variants(shader_glsl: str):
    """The scene programs for one object shader (for variants.py)."""
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"'}
    yield CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{shader_glsl}"', "CONNECTOR": True}


def quad():
    """The atom's proxy: corners (+-1, +-1, 0), two counter-clockwise triangles."""
    vertices = np.array([(-1, -1, 0), (1, -1, 0), (-1, 1, 0), (1, 1, 0)], np.float32)
    return vertices, np.array([(0, 1, 2), (2, 1, 3)], np.int32)


def box():
    """The half-bond's proxy: x, y in +-1 (times the radius), z 0..1 along the axis.

    Twelve triangles, counter-clockwise seen from outside, so back-face culling
    keeps the faces toward the eye (scene) or away from it (hull, shadow).
    """
    corners = np.array([(x, y, z) for z in (0, 1) for y in (-1, 1) for x in (-1, 1)], np.float32)
    centre = np.array([0.0, 0.0, 0.5])
    triangles = []
    for axis in range(3):
        for side in (corners[:, axis].min(), corners[:, axis].max()):
            face = [i for i in range(8) if corners[i, axis] == side]   # 4 corners, a square
            a, b, c, d = face          # in binary order: a and d are opposite corners
            for tri in ((a, b, d), (a, d, c)):
                p = corners[list(tri)]
                outward = np.dot(np.cross(p[1] - p[0], p[2] - p[0]), p[0] - centre) > 0
                triangles.append(tri if outward else (tri[0], tri[2], tri[1]))
    return corners, np.array(triangles, np.int32)


class ImpostorDrawables:
    """Instance buffers and vertex arrays for impostors, one Group per shader instance."""

    geometry = "impostor"
    hull_programs = IMPOSTOR_HULL_PROGRAMS
    shadow_programs = IMPOSTOR_SHADOW_PROGRAMS

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, geometry: SceneGeometry,
                 shaders: Dict[str, ResolvedShader]):
        self.ctx = ctx
        self.sphere = Mesh(ctx, *quad())
        self.cylinder = Mesh(ctx, *box())
        self.groups: List[Group] = []
        for name, atoms in geometry.atoms.items():
            self._add(programs, shaders[name], False, atoms.interleaved(), self.sphere,
                      SPHERE_IMPOSTOR_VERTEX, SPHERE_LAYOUT)
        outlines = getattr(geometry, "outlines", {})   # the bonds each group's hull outlines
        for name, bonds in geometry.bonds.items():
            self._add(programs, shaders[name], True, bonds.interleaved(), self.cylinder,
                      CYLINDER_IMPOSTOR_VERTEX, CYLINDER_LAYOUT, outlines.get(name))

    def _add(self, programs, shader, connector, data, mesh, vertex, layout, outline=None):
        if len(data) == 0:
            return
        program = programs.get(vertex, IMPOSTOR_FRAGMENT, scene_defines(shader, connector))
        instances = self.ctx.buffer(data.tobytes())
        vao = self.ctx.vertex_array(program, [(mesh.vertices, "3f", "a_position"),
                                              (instances, *layout)],
                                    index_buffer=mesh.indices, index_element_size=4)
        self.groups.append(Group(shader, connector, len(data), instances, vao, program, outline))

    def update_shaders(self, shaders: Dict[str, ResolvedShader]) -> None:
        """New property values for the same shader instances (uniforms only)."""
        for group in self.groups:
            group.shader = shaders[group.shader.instance]

    def release(self) -> None:
        for group in self.groups:
            group.vao.release()
            group.instances.release()
        self.groups.clear()
        self.sphere.release()
        self.cylinder.release()
