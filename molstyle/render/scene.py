"""The scene pass's geometry: shared unit meshes, instance buffers and, per group,
one vertex array per draw. Built when the molecule, its frame or the representation
changes; drawing only binds and draws.

Both geometry back-ends (triangle meshes here, ray-cast impostors in impostors.py)
are Drawables: the same groups over the same instance rows (instances.py), each
group's draws by kind ("single": the one-pass scene; impostors add "depth", the
pre-pass, and "shade", the shading after it), their hull and shadow programs, and
`draw_scene(frame, values, blocks, culled)`. The passes never ask which one they have.
"""
import zlib
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import moderngl
import numpy as np

from molstyle.providers.shaders import ResolvedShader
from molstyle.render import meshes
from molstyle.render.instances import SceneGeometry, instance_layout
from molstyle.render.programs import ProgramCache, set_uniforms

SCENE_FRAGMENT = "scene.frag"
SPHERE_VERTEX = "geometry/sphere.vert"
CYLINDER_VERTEX = "geometry/cylinder.vert"
# Uniforms the renderer sets on every scene program, beside the shader's own properties.
SCENE_UNIFORMS = frozenset({"u_view", "u_projection", "u_orthographic", "u_light_count",
                            "u_light_vector", "u_light_color", "u_background", "u_depth_range",
                            "u_object_group", "u_pixel_scale",
                            # atoms as point sprites (impostors.sprite_uniforms)
                            "u_viewport", "u_inverse_projection"})
# the mesh hull and shadow programs: atoms, then bonds (impostors bring their own)
HULL_FRAGMENT = "hull.frag"
HULL_PROGRAMS = (("geometry/hull_sphere.vert", HULL_FRAGMENT, {}),
                 ("geometry/hull_cylinder.vert", HULL_FRAGMENT, {"CONNECTOR": True}))
DEPTH_FRAGMENT = "depth_only.frag"
SHADOW_PROGRAMS = (("geometry/sphere_depth.vert", DEPTH_FRAGMENT, {}),
                   ("geometry/cylinder_depth.vert", DEPTH_FRAGMENT, {}))


def scene_defines(shader: ResolvedShader, connector: bool, shadow_maps: Optional[int] = None,
                  lights: Optional[Sequence] = None) -> Dict[str, object]:
    """`shadow_maps`: how many shadow maps the style can cast (shadows.shadow_map_count);
    None: as many as there are samplers. `lights`: the style's placed lights (their
    count makes the loops over them constant, and all directional leaves the point
    lights' code out: common/lights.glsl); None: up to MAX_LIGHTS of either kind."""
    defines = {"SHADING": f'"{shader.shader.glsl}"'}
    if not has_rim(shader):
        defines["NO_RIM"] = True     # no rim light: its code left out (common/rim.glsl)
    if connector:
        defines["CONNECTOR"] = True
    if shadow_maps is not None:
        defines["SHADOW_MAPS"] = int(shadow_maps)
    if lights is not None:
        defines["LIGHT_COUNT"] = max(1, len(lights))
        if all(light.type == "directional" for light in lights):
            defines["DIRECTIONAL_LIGHTS"] = True
    return defines


def has_rim(shader: ResolvedShader) -> bool:
    """The instance draws a rim light (shading/rim.py: width above 0)."""
    return float(shader.properties.get("rim_width", 0.0) or 0.0) > 0.0


class Mesh:
    def __init__(self, ctx: moderngl.Context, vertices: np.ndarray, indices: np.ndarray):
        self.vertices = ctx.buffer(vertices.astype("f4").tobytes())
        self.indices = ctx.buffer(indices.astype("i4").tobytes())

    def release(self) -> None:
        self.vertices.release()
        self.indices.release()


def vertex_array(ctx: moderngl.Context, program, mesh: Mesh, instances: moderngl.Buffer,
                 connector: bool, colour: bool = True) -> moderngl.VertexArray:
    """The unit mesh instanced over instance rows (instances.instance_layout)."""
    return ctx.vertex_array(program, [(mesh.vertices, "3f", "a_position"),
                                      (instances, *instance_layout(connector, colour, program))],
                            index_buffer=mesh.indices, index_element_size=4)


@dataclass
class Draw:
    """One way of drawing a group: its program, and a vertex array over the group's rows."""
    program: moderngl.Program
    vao: moderngl.VertexArray
    colour: bool = True                    # reads a_color (the depth pre-pass does not)

    def render(self, vao, count: int) -> None:
        """`count` rows of `vao` (this draw's, or culling's compacted one): instanced."""
        vao.render(moderngl.TRIANGLES, instances=count)


@dataclass
class Group:
    """The atoms or bonds one shader instance draws."""
    shader: ResolvedShader
    connector: bool
    count: int
    instances: moderngl.Buffer
    data: np.ndarray                       # the instance rows on the CPU (culling.py compacts them)
    draws: Dict[str, Draw] = field(default_factory=dict)
    # bond groups: the bonds their hull outlines (instances.SceneGeometry.outline); None:
    # the group's own rows
    outline: Optional[np.ndarray] = None


def object_group(instance: str) -> int:
    """The ID target's 8 group bits (1..255) for a shader instance: groups drawn by
    different instances (a rule's selection) get different IDs."""
    return zlib.crc32(instance.encode("utf-8")) % 255 + 1


def draw_instances(draw: "Draw", vao, count: int, values, blocks) -> None:
    """Set plain uniforms and raw-bytes blocks of the draw's program, then draw `count` rows."""
    if count == 0:
        return
    set_uniforms(draw.program, values)
    for name, data in blocks.items():
        if name in draw.program:
            write_block(draw.program[name], data)
    draw.render(vao, count)


def write_block(uniform, data: bytes) -> None:
    """Raw bytes into a uniform; an array the program declares shorter (LIGHT_COUNT
    lights of the renderer's MAX_LIGHTS) takes its first elements."""
    size = uniform.array_length * uniform.dimension * 4   # float, int: 4 bytes a component
    uniform.write(data[:size] if len(data) > size else data)


class Drawables:
    """What both geometry back-ends share (see the module docstring)."""

    geometry = ""             # "mesh" | "impostor"
    hull_programs = HULL_PROGRAMS
    gap_programs = ()            # the hull's gap passes: impostors only (render/hull_gaps.py)
    shadow_programs = SHADOW_PROGRAMS
    sphere: Mesh              # the atom's unit mesh (an impostor's quad)
    cylinder: Mesh            # the bond's
    groups: List[Group]
    cartoon = None            # cartoon.CartoonDrawables: drawn first, then the atoms

    def _group(self, ctx, shader, connector, data, outline) -> Optional[Group]:
        if len(data) == 0:
            return None
        group = Group(shader, connector, len(data), ctx.buffer(data.tobytes()), data, outline=outline)
        self.groups.append(group)
        return group

    def _add_draw(self, group: Group, kind: str, program, colour: bool = True) -> None:
        mesh = self.cylinder if group.connector else self.sphere
        vao = vertex_array(self.ctx, program, mesh, group.instances, group.connector, colour)
        group.draws[kind] = Draw(program, vao, colour)

    def _draw_groups(self, kind: str, values, blocks, culled, shaded: bool = True) -> None:
        """Every group's `kind` draw; `culled` (culling.SceneCulling) cuts the instances."""
        for i, group in enumerate(self.groups):
            own_kind = self._kind(group, kind)
            draw = group.draws[own_kind]
            vao, count = culled.draw(i, own_kind) if culled else (draw.vao, group.count)
            own = {**group.shader.uniforms, "u_object_group": object_group(group.shader.instance)}
            draw_instances(draw, vao, count, {**values, **own} if shaded else values, blocks)

    def _kind(self, group, kind: str) -> str:
        """The draw of `group` that draws `kind` this frame (impostors: atoms as points)."""
        return kind

    def draw_scene(self, frame, values, blocks, culled=None) -> None:
        """The scene pass into frame.gbuffer (cleared, bound, depth test on)."""
        self._draw_groups("single", values, blocks, culled)

    def update_shaders(self, shaders: Dict[str, ResolvedShader]) -> None:
        """New property values for the same shader instances (uniforms only)."""
        for group in self.groups:
            group.shader = shaders[group.shader.instance]
        if self.cartoon is not None:
            self.cartoon.update_shaders(shaders)

    def release(self) -> None:
        if self.cartoon is not None:
            self.cartoon.release()
        for group in self.groups:
            for draw in group.draws.values():
                draw.vao.release()
            group.instances.release()
        self.groups.clear()
        self.sphere.release()
        self.cylinder.release()


class SceneDrawables(Drawables):
    """Atoms as icospheres, half-bonds as open cylinders (each bond row drawn as its
    halves, instances.BondInstances.halves), one draw each."""

    geometry = "mesh"

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, geometry: SceneGeometry,
                 shaders: Dict[str, ResolvedShader], sphere_level: int, shadow_maps: Optional[int] = None,
                 lights: Optional[Sequence] = None):
        self.ctx = ctx
        self.shadow_maps, self.lights = shadow_maps, lights
        self.sphere = Mesh(ctx, *meshes.icosphere(sphere_level))
        self.cylinder = Mesh(ctx, *meshes.cylinder(meshes.CYLINDER_SEGMENTS[sphere_level]))
        self.sphere_level = sphere_level
        self.groups: List[Group] = []
        # one group per shader instance: atoms, then half-bonds (the rules may give several)
        for name, atoms in geometry.atoms.items():
            self._add(programs, shaders[name], False, atoms.interleaved(), SPHERE_VERTEX)
        for name, bonds in geometry.bonds.items():
            self._add(programs, shaders[name], True, bonds.halves().interleaved(), CYLINDER_VERTEX,
                      geometry.outline(name))

    def _add(self, programs, shader, connector, data, vertex, outline=None):
        group = self._group(self.ctx, shader, connector, data, outline)
        if group is not None:
            self._add_draw(group, "single", programs.get(vertex, SCENE_FRAGMENT,
                                                         scene_defines(shader, connector, self.shadow_maps,
                                                                       self.lights)))
