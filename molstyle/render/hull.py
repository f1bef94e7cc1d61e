"""The hull outline pass (DESIGN.md §3): back faces pushed out past the silhouette.

After the scene pass, atoms and bonds whose shader has a `hull_size` above 0 are
drawn again with front faces culled and every vertex pushed sideways along its
view-space normal, in the shader's `outline_color`. Depth testing against the
scene keeps the hull behind the molecule's front surfaces, so only a rim around
each silhouette shows. The hull writes colour, normal and depth like the scene
pass, so the post effects treat it as part of the object it outlines.

Bonds get their hull as one cylinder from atom to atom (the impostors' own bond
rows; the mesh's two half-cylinders would draw a line across the bond where they
meet), half a bond only where another instance draws the other half. The cylinder mesh is open, so only its side is
extruded: no caps to show through where bonds overlap at an atom.

The push is `hull_size` in clip space (DESIGN.md §3), capped at a fraction of a
typical atom's radius so that small atoms on screen are not buried in ink.

The hull's depth is not its own: every hull fragment stands on the plane facing
the viewer `hull_gap` radii behind its object's centre (the atom's centre, the
point of the bond's axis). The back faces' own depth ran from the centre at the
line's outer edge to most of a radius behind it at the inner edge, so an object
a little behind showed through the inner part of the line: a thin hairline with
a sliver of the object between it and the silhouette, and touching atoms one
behind the other lost the line between them. On one plane the whole width of
the line covers what lies more than the gap behind, and nothing nearer: a line
where one object passes in front of another, none where two intersect at about
the same depth. Behind the centre plane, the hull stays behind its own front.
"""
from dataclasses import dataclass
from typing import List

import moderngl
import numpy as np

from molstyle.molecule.model import Molecule
from molstyle.providers.camera import Camera
from molstyle.render.hull_gaps import HullGaps
from molstyle.render.instances import atom_radii
from molstyle.render.programs import ProgramCache, set_uniforms
from molstyle.render.scene import Drawables, Group, vertex_array
from molstyle.shading.outline import HullOutline
from molstyle.style.model import Representation

# Uniforms the hull pass sets (beside u_view, u_projection and the shader's outline_color).
HULL_UNIFORMS = frozenset({"u_hull_size", "u_hull_aspect", "u_hull_limit", "u_hull_gap", "u_hull_taper",
                           "u_hull_extra", "u_hull_mode", "u_hull_depth_range", "u_hull_apart", "t_hull_keys",
                           "u_outline_color", "u_view", "u_projection"})


def hull_size(group) -> float:
    """The group's hull width; 0 for shaders without a hull (or with it off)."""
    return float(group.shader.properties.get("hull_size", 0.0))


# The line may be at most this fraction of a typical atom's radius wide: where
# atoms are a few pixels across (a protein) a fixed screen width would bury them.
# The cap grows with hull_size past REFERENCE_SIZE (as its square root, to a whole
# radius at most), so every hull_size of the declared range widens the line.
LIMIT_OF_ATOM_RADIUS = 0.3
REFERENCE_SIZE = 0.02


def hull_gap(group) -> float:
    """How far behind its object's centre the hull stands, in the object's radii."""
    return float(group.shader.properties.get("hull_gap", HullOutline.hull_gap.default))


def hull_taper(group) -> float:
    """The share the line loses from the molecule's front to its back."""
    return float(group.shader.properties.get("hull_depth_taper", HullOutline.hull_depth_taper.default))


def limit_fraction(size: float) -> float:
    """The cap on the line's width, as a fraction of the atom radius, for hull_size."""
    return min(1.0, LIMIT_OF_ATOM_RADIUS * (max(size, REFERENCE_SIZE) / REFERENCE_SIZE) ** 0.5)


def hull_uniforms(camera: Camera, size: float, atom_radius: float,
                  gap: float = HullOutline.hull_gap.default, taper: float = HullOutline.hull_depth_taper.default,
                  depth_range=(0.0, 1.0)) -> dict:
    """hull_size as the vertex shaders use it: clip-space push, aspect, limit; the depth
    gap; the taper over the molecule's depth range (view distances, front and back)."""
    p = camera.projection
    return {"u_hull_size": float(size), "u_hull_gap": float(gap), "u_hull_taper": float(taper),
            "u_hull_depth_range": tuple(float(d) for d in depth_range),
            "u_hull_aspect": (float(p[0, 0] / p[1, 1]), 1.0),
            # a world length L at view distance w spans L * p[1,1] in clip space (before / w)
            "u_hull_limit": float(limit_fraction(size) * atom_radius * p[1, 1])}


@dataclass
class HullGroup:
    source: Group                       # the scene group whose shader and properties it follows
    vao: moderngl.VertexArray
    program: moderngl.Program
    count: int
    buffer: moderngl.Buffer = None      # owned here (whole bonds); None: the scene's buffer
    atom_radius: float = 0.5            # typical radius of the group's atoms: caps the width


class HullPass:
    """Hull vertex arrays for the scene's groups whose shader declares `hull_size`."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache, drawables: Drawables,
                 molecule: Molecule, rep: Representation, frame: int):
        self.ctx = ctx
        self.groups: List[HullGroup] = []
        self.gaps = HullGaps(ctx, programs, drawables)
        self.cartoon = drawables.cartoon
        radii = atom_radii(molecule, rep)
        self.atom_radius = float(np.median(radii)) if len(radii) else 0.5
        # per shader instance: enlarged atoms (a rule's radius_scale) get a wider line
        self.group_radius = {g.shader.instance: float(np.median(g.data[:, 3]))
                             for g in drawables.groups
                             if not g.connector and len(g.data)}
        for group in drawables.groups:
            if "hull_size" not in group.shader.shader.properties():
                continue
            if group.connector:  # the group's own bonds (style rules split them by instance)
                self._add_bonds(programs, drawables, group, group.outline)
            else:
                self._add_atoms(programs, drawables, group)

    def _add_atoms(self, programs, drawables, group) -> None:
        program = programs.get(*drawables.hull_programs[0])
        vao = vertex_array(self.ctx, program, drawables.sphere, group.instances, False, colour=False)
        self.groups.append(HullGroup(group, vao, program, group.count, None, self._radius(group)))

    def _add_bonds(self, programs, drawables, group, bonds) -> None:
        """`bonds`: rows of their own (the mesh's halves are not what the hull
        outlines), or None: the group's rows, whole bonds already (impostors)."""
        if bonds is not None and len(bonds) == 0:
            return
        program = programs.get(*drawables.hull_programs[1])
        buffer = None if bonds is None else self.ctx.buffer(bonds.tobytes())
        rows = group.instances if buffer is None else buffer
        vao = vertex_array(self.ctx, program, drawables.cylinder, rows, True, colour=False)
        count = group.count if bonds is None else len(bonds)
        self.groups.append(HullGroup(group, vao, program, count, buffer, self._radius(group)))

    def _radius(self, group) -> float:
        return self.group_radius.get(group.shader.instance, self.atom_radius)

    def draw(self, frame) -> None:
        """Draw the hulls that are on into frame.gbuffer (after the scene pass)."""
        active = [group for group in self.groups if hull_size(group.source) > 0.0]
        cartoon = [(g, program, vao) for g, program, vao in
                   (self.cartoon.hull_groups() if self.cartoon is not None else ())
                   if hull_size(g) > 0.0]
        if not active and not cartoon:
            return
        camera = frame.camera
        frame.gbuffer.fbo.use()
        self.ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        self.ctx.disable(moderngl.BLEND)
        self.ctx.cull_face = "front"
        view = np.asarray(camera.view, "f4").T.tobytes()
        projection = np.asarray(camera.projection, "f4").T.tobytes()
        for group in active:
            set_uniforms(group.program, {
                **hull_uniforms(camera, hull_size(group.source), group.atom_radius, hull_gap(group.source),
                                hull_taper(group.source), frame.depth_range),
                "u_outline_color": group.source.shader.uniforms["u_outline_color"]})
            group.program["u_view"].write(view)
            group.program["u_projection"].write(projection)
            group.vao.render(moderngl.TRIANGLES, instances=group.count)
        if active:
            self.gaps.draw(frame, active, view, projection)
            frame.gbuffer.fbo.use()
        for group, program, vao in cartoon:   # the cartoon's own mesh, pushed out the same way
            set_uniforms(program, {**hull_uniforms(camera, hull_size(group), self.cartoon.hull_radius,
                                                 taper=hull_taper(group), depth_range=frame.depth_range),
                                   "u_outline_color": group.shader.uniforms["u_outline_color"]})
            program["u_view"].write(view)
            program["u_projection"].write(projection)
            vao.render(moderngl.TRIANGLES)
        self.ctx.cull_face = "back"

    def release(self) -> None:
        for group in self.groups:
            group.vao.release()
            if group.buffer is not None:
                group.buffer.release()
        self.groups.clear()
        self.gaps.release()
