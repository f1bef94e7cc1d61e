"""GPU side of the cartoon: the mesh geometry/cartoon.py builds, uploaded once per
molecule frame and style, drawn into the same G-buffer as the atoms and bonds.

One vertex buffer (position, normal, colour) for the whole cartoon; one index
buffer per shader instance, since the rules may give residues different object
shaders (each residue follows its trace atom). Besides the scene draw it has a
depth-only draw for the shadow pass and a hull draw for shaders with `hull_size`,
so every pass that sees atoms sees the cartoon. The atoms' back-ends
(scene.Drawables) carry it as `drawables.cartoon`.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import moderngl
import numpy as np

from molstyle.geometry.cartoon import CartoonMesh, shape_of, shape_reach
from molstyle.providers.shaders import ResolvedShader
from molstyle.render.instances import AtomStyling
from molstyle.render.programs import ProgramCache, set_uniforms
from molstyle.render.scene import (DEPTH_FRAGMENT, HULL_FRAGMENT, SCENE_FRAGMENT, object_group, scene_defines,
                                   write_block)
from molstyle.style.model import Representation

MESH_VERTEX = "geometry/mesh.vert"
MESH_SHADOW_PROGRAM = ("geometry/mesh_depth.vert", DEPTH_FRAGMENT, {})
MESH_HULL_PROGRAM = ("geometry/hull_mesh.vert", HULL_FRAGMENT, {})
# vertex rows: position, normal, colour (9 floats); what each program reads of them
_LAYOUTS = {"scene": ("3f 3f 3f", "a_position", "a_normal", "a_color"),
            "depth": ("3f 24x", "a_position"),
            "hull": ("3f 3f 12x", "a_position", "a_normal")}


@dataclass
class CartoonGroup:
    shader: ResolvedShader
    indices: moderngl.Buffer
    vaos: Dict[str, moderngl.VertexArray] = field(default_factory=dict)
    programs: Dict[str, moderngl.Program] = field(default_factory=dict)


class CartoonDrawables:
    """The cartoon's buffers and vertex arrays; empty (no groups) where none is drawn."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, built, molecule,
                 styling: AtomStyling, rep: Representation, shaders: Dict[str, ResolvedShader],
                 shadow_maps: Optional[int] = None, lights: Optional[Sequence] = None):
        """`built`: (mesh, vertex rows) from instances.build_mesh (SceneGeometry.cartoon), or None.
        `shadow_maps`, `lights`: compiled into the programs (scene.scene_defines)."""
        self.ctx = ctx
        self.shadow_maps, self.lights = shadow_maps, lights
        self.groups: List[CartoonGroup] = []
        self.mesh: CartoonMesh = None
        self.vertices = None
        # caps the hull's width: a fraction of the tube's width (its thinnest part), not
        # of a ribbon's, so where the cartoon is a few pixels across (9BHH in a
        # thumbnail) the line does not bury the tubes
        self.hull_radius = 2.0 * rep.tube_radius
        self.reach = shape_reach(shape_of(rep))   # from the trace atoms
        if built is None:
            return
        self.mesh, rows = built
        self.vertices = ctx.buffer(rows.tobytes())
        residues = molecule.residues
        group_of_residue = styling.atom_group[np.maximum(residues.trace, 0)]
        triangle_group = group_of_residue[self.mesh.triangle_residue]
        for index, name in enumerate(styling.names):
            triangles = self.mesh.triangles[triangle_group == index]
            if len(triangles):
                self._add(programs, shaders[name], triangles)

    def _add(self, programs, shader, triangles) -> None:
        group = CartoonGroup(shader, self.ctx.buffer(triangles.astype("i4").tobytes()))
        group.programs = {"scene": programs.get(MESH_VERTEX, SCENE_FRAGMENT, scene_defines(shader, False, self.shadow_maps,
                                                                             self.lights)),
                          "depth": programs.get(*MESH_SHADOW_PROGRAM)}
        if "hull_size" in shader.shader.properties():
            group.programs["hull"] = programs.get(*MESH_HULL_PROGRAM)
        for kind, program in group.programs.items():
            group.vaos[kind] = self.ctx.vertex_array(program, [(self.vertices, *_LAYOUTS[kind])],
                                                     index_buffer=group.indices, index_element_size=4)
        self.groups.append(group)

    def draw_scene(self, values, blocks) -> None:
        """Into the bound G-buffer, with the scene pass's uniforms and each group's shader."""
        for group in self.groups:
            program = group.programs["scene"]
            set_uniforms(program, {**values, **group.shader.uniforms,
                                   "u_object_group": object_group(group.shader.instance)})
            for name, data in blocks.items():
                if name in program:
                    write_block(program[name], data)
            group.vaos["scene"].render(moderngl.TRIANGLES)

    def draw_depth(self, view: bytes, projection: bytes) -> None:
        """The shadow pass: depth only, seen from a light."""
        for group in self.groups:
            program = group.programs["depth"]
            program["u_view"].write(view)
            program["u_projection"].write(projection)
            group.vaos["depth"].render(moderngl.TRIANGLES)

    def hull_groups(self):
        """(group, program, vao) of the groups whose shader declares a hull."""
        return [(g, g.programs["hull"], g.vaos["hull"]) for g in self.groups if "hull" in g.vaos]

    def update_shaders(self, shaders: Dict[str, ResolvedShader]) -> None:
        for group in self.groups:
            group.shader = shaders[group.shader.instance]

    def release(self) -> None:
        for group in self.groups:
            for vao in group.vaos.values():
                vao.release()
            group.indices.release()
        self.groups.clear()
        if self.vertices is not None:
            self.vertices.release()
            self.vertices = None
