"""GPU side of the ball-and-stick geometry: shared unit meshes, instance buffers,
one vertex array per (group, program). Built when the molecule, its frame or the
representation changes; drawing only binds and draws.
"""
from dataclasses import dataclass
from typing import Dict, List, Optional

import moderngl
import numpy as np

from molstyle.providers.shaders import ResolvedShader
from molstyle.render import meshes
from molstyle.render.instances import SceneGeometry
from molstyle.render.programs import ProgramCache

SCENE_FRAGMENT = "scene.frag"
SPHERE_VERTEX = "geometry/sphere.vert"
CYLINDER_VERTEX = "geometry/cylinder.vert"
SPHERE_LAYOUT = ("3f 1f 3f/i", "a_center", "a_radius", "a_color")
CYLINDER_LAYOUT = ("3f 3f 1f 3f/i", "a_start", "a_end", "a_radius", "a_color")
# Uniforms the renderer sets on every scene program, beside the shader's own properties.
SCENE_UNIFORMS = frozenset({"u_view", "u_projection", "u_orthographic", "u_light_count",
                            "u_light_vector", "u_light_color"})


def scene_defines(shader: ResolvedShader, connector: bool) -> Dict[str, object]:
    defines = {"SHADING": f'"{shader.shader.glsl}"'}
    if connector:
        defines["CONNECTOR"] = True
    return defines


@dataclass
class Group:
    """The atoms or half-bonds one shader instance draws."""
    shader: ResolvedShader
    connector: bool
    count: int
    instances: moderngl.Buffer
    vao: moderngl.VertexArray
    program: moderngl.Program
    outline: Optional[np.ndarray] = None   # half-bond groups: the bonds their hull outlines
    data: Optional[np.ndarray] = None      # the instance rows on the CPU (culling.py compacts them)


class Mesh:
    def __init__(self, ctx: moderngl.Context, vertices: np.ndarray, indices: np.ndarray):
        self.vertices = ctx.buffer(vertices.astype("f4").tobytes())
        self.indices = ctx.buffer(indices.astype("i4").tobytes())

    def release(self) -> None:
        self.vertices.release()
        self.indices.release()


class Drawables:
    """What both geometry modes (meshes here, impostors.py) share: their groups."""

    groups: List[Group]

    def update_shaders(self, shaders: Dict[str, ResolvedShader]) -> None:
        """New property values for the same shader instances (uniforms only)."""
        for group in self.groups:
            group.shader = shaders[group.shader.instance]

    def release_groups(self) -> None:
        for group in self.groups:
            group.vao.release()
            group.instances.release()
        self.groups.clear()


class SceneDrawables(Drawables):
    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, geometry: SceneGeometry,
                 shaders: Dict[str, ResolvedShader], sphere_level: int):
        self.ctx = ctx
        self.sphere = Mesh(ctx, *meshes.icosphere(sphere_level))
        self.cylinder = Mesh(ctx, *meshes.cylinder(meshes.CYLINDER_SEGMENTS[sphere_level]))
        self.sphere_level = sphere_level
        self.groups: List[Group] = []
        # one group per shader instance: atoms, then half-bonds (the rules may give several)
        for name, atoms in geometry.atoms.items():
            self._add(programs, shaders[name], False, atoms.interleaved(), self.sphere,
                      SPHERE_VERTEX, SPHERE_LAYOUT)
        for name, bonds in geometry.bonds.items():
            self._add(programs, shaders[name], True, bonds.interleaved(), self.cylinder,
                      CYLINDER_VERTEX, CYLINDER_LAYOUT, geometry.outlines.get(name))

    def _add(self, programs, shader, connector, data, mesh, vertex, layout, outline=None):
        if len(data) == 0:
            return
        program = programs.get(vertex, SCENE_FRAGMENT, scene_defines(shader, connector))
        instances = self.ctx.buffer(data.tobytes())
        vao = self.ctx.vertex_array(program, [(mesh.vertices, "3f", "a_position"),
                                              (instances, *layout)],
                                    index_buffer=mesh.indices, index_element_size=4)
        self.groups.append(Group(shader, connector, len(data), instances, vao, program, outline, data))

    def release(self) -> None:
        self.release_groups()
        self.sphere.release()
        self.cylinder.release()
