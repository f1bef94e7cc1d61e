"""Per-instance arrays for ball-and-stick: one sphere per atom, one cylinder per bond
(or per half-bond, where two shader instances share it); and the cartoon's vertex
rows (build_mesh, over geometry/cartoon.py).

Pure numpy, built once per molecule and frame (never per draw), grouped by the
shader instance that draws them so that different atom sets can use different
shaders. Colours are converted from sRGB 0-255 to linear floats here, once.

The style rules (docs/rules.md) decide per atom which instance draws it, which
draws the half-bond at it, its colour, radius and visibility (AtomStyling, made
once per molecule and style); a bond within one group is one row whose shader
colours each half after its atom, a bond between atoms of two groups is drawn
half by each. A bond touching a hidden atom is hidden.
"""
from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from molstyle.geometry.cartoon import build_cartoon, residue_reach, shape_of
from molstyle.geometry.colors import residue_colors
from molstyle.molecule import elements
from molstyle.molecule.model import Molecule
from molstyle.molecule.selection import select
from molstyle.providers import framing
from molstyle.providers.camera import Bounds
from molstyle.style.model import MODES, Representation, Rule

BALL_AND_STICK, SPACEFILL, LICORICE, CARTOON, HIDDEN = range(len(MODES))


# The instance rows below as vertex attributes: (format, name) per column group.
# Atoms: centre, radius, colour. Bonds: start, end, radius, split, colour at the
# start, colour at the end (a whole bond: atom to atom, split 0.5; a half-bond whose
# other half another instance draws: atom to midpoint, split 1, both colours its
# atom's); hull bonds are laid out the same, colour 0.
ATOM_ATTRIBUTES = (("3f", "a_center"), ("1f", "a_radius"), ("3f", "a_color"))
BOND_ATTRIBUTES = (("3f", "a_start"), ("3f", "a_end"), ("1f", "a_radius"), ("1f", "a_split"),
                   ("3f", "a_color"), ("3f", "a_color_end"))
SHADING_ATTRIBUTES = frozenset({"a_color", "a_split", "a_color_end"})
ATOM_COLUMNS, BOND_COLUMNS = 7, 14
WHOLE, HALF = 0.5, 1.0          # a bond row's split: where its end's colour and object begin


def instance_layout(connector: bool, colour: bool = True, program=None) -> tuple:
    """moderngl buffer format and attribute names for instance rows. Passes that need no
    colour (depth, shadow, hull) skip the shading columns; so are the attributes the
    program lacks (the mesh cylinder reads one colour)."""
    formats, names, skipped = [], [], 0
    for fmt, name in BOND_ATTRIBUTES if connector else ATOM_ATTRIBUTES:
        if (not colour and name in SHADING_ATTRIBUTES) or (program is not None and name not in program):
            skipped += 4 * int(fmt[0])
            continue
        if skipped:
            formats.append(f"{skipped}x")
            skipped = 0
        formats.append(fmt)
        names.append(name)
    if skipped:
        formats.append(f"{skipped}x")
    return (" ".join(formats) + "/i", *names)


@dataclass(frozen=True)
class AtomInstances:
    centers: np.ndarray   # (n, 3) float32
    radii: np.ndarray     # (n,) float32
    colors: np.ndarray    # (n, 3) float32 linear

    def interleaved(self) -> np.ndarray:
        return np.column_stack([self.centers, self.radii, self.colors]).astype(np.float32)


@dataclass(frozen=True)
class BondInstances:
    """One shader instance's bond rows (BOND_ATTRIBUTES): whole bonds where it draws
    both halves (one impostor quad a bond), and the halves it draws alone."""
    starts: np.ndarray    # (m, 3) float32: an atom
    ends: np.ndarray      # (m, 3) float32: the other atom (whole) or the bond's midpoint (half)
    radii: np.ndarray     # (m,) float32
    colors: np.ndarray    # (m, 3) float32 linear, from the start to the split
    splits: np.ndarray = None       # (m,) float32: WHOLE or HALF (None: all HALF)
    end_colors: np.ndarray = None   # (m, 3) float32 linear, from the split to the end (None: colors)

    def __post_init__(self):
        if self.splits is None:
            object.__setattr__(self, "splits", np.full(len(self.radii), HALF, np.float32))
        if self.end_colors is None:
            object.__setattr__(self, "end_colors", self.colors)

    def interleaved(self) -> np.ndarray:
        return np.column_stack([self.starts, self.ends, self.radii, self.splits, self.colors,
                                self.end_colors]).astype(np.float32)

    def halves(self) -> "BondInstances":
        """Every row as half-bonds (the mesh back-end draws each half as its own
        cylinder): the start halves of all rows, then the end halves of the whole ones."""
        whole = self.splits < HALF
        middle = (self.starts[whole] + self.ends[whole]) / np.float32(2.0)
        ends = self.ends.copy()
        ends[whole] = middle
        return BondInstances(np.concatenate([self.starts, self.ends[whole]]),
                             np.concatenate([ends, middle]),
                             np.concatenate([self.radii, self.radii[whole]]),
                             np.concatenate([self.colors, self.end_colors[whole]]))


def srgb_to_linear(rgb_0_255: np.ndarray) -> np.ndarray:
    c = np.asarray(rgb_0_255, np.float32) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


def atom_radii(molecule: Molecule, rep: Representation) -> np.ndarray:
    source = elements.covalent_radii if rep.atom_radius == "covalent" else elements.vdw_radii
    radii = np.asarray(source(molecule.numbers), np.float32).copy()
    for symbol, radius in rep.element_radii.items():
        radii[molecule.elements == symbol] = radius
    return radii * np.float32(rep.atom_scale)


def atom_colors(molecule: Molecule, rep: Representation) -> np.ndarray:
    colors = np.asarray(elements.element_colors(molecule.numbers), np.float32).copy()
    for symbol, rgb in rep.element_colors.items():
        colors[molecule.elements == symbol] = rgb
    return srgb_to_linear(colors)


def bounds(molecule: Molecule, radii: np.ndarray, visible: Optional[np.ndarray] = None,
           cartoon=None) -> Bounds:
    """A sphere around every atom of every frame, so the camera holds still in playback;
    the visible atoms (and the cartoon's vertices, build_mesh) to frame, and a crystal's
    default orientation."""
    frames = molecule.frames
    low = frames.min(axis=(0, 1)) - radii.max(initial=0.0)
    high = frames.max(axis=(0, 1)) + radii.max(initial=0.0)
    center = (low + high) / 2.0
    reach = np.linalg.norm(frames - center, axis=2).max(initial=0.0) + radii.max(initial=0.0)
    drawn = visible is not None and (visible.any() or cartoon is not None)
    mask = visible if drawn else np.ones(molecule.n_atoms, bool)
    points, point_radii = framing.fit_points(frames, mask, radii)
    if cartoon is not None:   # its vertices, as points of no radius (at most some 50k)
        vertices = cartoon[0].positions[::max(1, len(cartoon[0].positions) // 50_000)].astype(np.float64)
        points, point_radii = np.vstack([points, vertices]), np.r_[point_radii, np.zeros(len(vertices))]
    orientation = None if molecule.cell is None else framing.crystal_orientation(molecule.cell)
    return Bounds(center=center.astype(np.float64), radius=float(max(reach, 0.5)),
                  points=points, radii=point_radii, orientation=orientation)


@dataclass(frozen=True)
class AtomStyling:
    """What the mapping and the rules give each atom (arrays over all atoms)."""
    names: Tuple[str, ...]     # shader instances in order of first use: mapping first, then rules
    atom_group: np.ndarray     # (N,) index into names: the instance drawing the atom
    bond_group: np.ndarray     # (N,) index into names: the instance drawing the half-bond at it
    colors: np.ndarray         # (N, 3) float32 linear
    radii: np.ndarray          # (N,) float32 sphere radii
    visible: np.ndarray        # (N,) bool: drawn, as a sphere or in the cartoon
    mode: Optional[np.ndarray] = None     # (N,) int8 index into MODES
    colored: Optional[np.ndarray] = None  # (N,) bool: a rule gave the colour

    def spheres(self) -> np.ndarray:
        """(N,) bool: atoms drawn as spheres (the cartoon draws its own)."""
        if self.mode is None:
            return self.visible
        return self.visible & (self.mode <= LICORICE)

    def cartoon_residues(self, molecule: Molecule) -> np.ndarray:
        """(R,) bool: residues drawn as cartoon (their trace atom visible, in cartoon mode)."""
        residues = molecule.residues
        if residues is None or self.mode is None:
            return np.zeros(0 if residues is None else residues.n_residues, bool)
        trace = np.maximum(residues.trace, 0)
        return (residues.trace >= 0) & self.visible[trace] & (self.mode[trace] == CARTOON)

    def framed(self, molecule: Molecule, reach) -> Tuple[np.ndarray, np.ndarray]:
        """(radii, mask): what is drawn, for framing and depth ranges: the spheres, and
        the cartoon's trace atoms with its reach there ((R,) per residue, or one number;
        not the side chains under the cartoon)."""
        mask, radii = self.spheres().copy(), self.radii.copy()
        drawn = self.cartoon_residues(molecule)
        if drawn.any():
            trace = molecule.residues.trace[drawn]
            mask[trace] = True
            radii[trace] = np.broadcast_to(reach, drawn.shape)[drawn]
        return radii, mask

    def sticks(self) -> np.ndarray:
        """(N,) bool: atoms with a half-bond (spacefill spheres hide theirs)."""
        if self.mode is None:
            return self.visible
        return self.visible & ((self.mode == BALL_AND_STICK) | (self.mode == LICORICE))


def framed_atoms(molecule: Molecule, styling: AtomStyling, rep: Representation):
    """(radii, mask) of what is drawn, the cartoon by its reach at each residue
    (geometry/cartoon.py): what the camera frames and the depth range spans."""
    reach = 0.0 if molecule.residues is None else residue_reach(molecule.residues, shape_of(rep))
    return styling.framed(molecule, reach)


def style_atoms(molecule: Molecule, rep: Representation, atom_shader: str, connector_shader: str,
                rules: Sequence[Rule] = ()) -> AtomStyling:
    """Apply the rules in order over the mapping's defaults; later rules win."""
    names = [atom_shader] + ([connector_shader] if connector_shader != atom_shader else [])
    atom_group = np.zeros(molecule.n_atoms, np.int32)
    bond_group = np.full(molecule.n_atoms, names.index(connector_shader), np.int32)
    colors = atom_colors(molecule, rep)
    scale = np.ones(molecule.n_atoms, np.float32)
    visible = np.ones(molecule.n_atoms, bool)
    mode = np.full(molecule.n_atoms, MODES.index(rep.mode), np.int8)
    colored = np.zeros(molecule.n_atoms, bool)
    for rule in rules:
        mask = select(molecule, rule.select)
        for instance, target in ((rule.atom, atom_group), (rule.connector, bond_group)):
            if instance is not None:
                if instance not in names:
                    names.append(instance)
                target[mask] = names.index(instance)
        if rule.color is not None:
            colors[mask] = srgb_to_linear(rule.color)
            colored |= mask
        if rule.radius_scale is not None:
            scale[mask] *= np.float32(rule.radius_scale)
        if rule.visible is not None:
            visible[mask] = rule.visible
        if rule.representation is not None:
            mode[mask] = MODES.index(rule.representation)
    visible &= mode != HIDDEN
    radii = mode_radii(molecule, rep, mode) * scale
    return AtomStyling(tuple(names), atom_group, bond_group, colors, radii, visible, mode, colored)


def mode_radii(molecule: Molecule, rep: Representation, mode: np.ndarray) -> np.ndarray:
    """Sphere radii by each atom's mode: ball-and-stick as the representation says,
    spacefill the van der Waals radius, licorice the bond radius."""
    radii = atom_radii(molecule, rep)
    spacefill = mode == SPACEFILL
    if spacefill.any():
        radii[spacefill] = np.asarray(elements.vdw_radii(molecule.numbers[spacefill]), np.float32)
    radii[mode == LICORICE] = max(rep.bond_radius, 0.05)
    return radii


@dataclass(frozen=True)
class SceneGeometry:
    atoms: Dict[str, AtomInstances]       # shader instance name -> its atoms
    bonds: Dict[str, BondInstances]       # shader instance name -> its bond rows
    bounds: Bounds
    atom_radii: Optional[np.ndarray] = None   # (N,) every atom's sphere radius, hidden ones too
    cartoon: Optional[tuple] = None           # build_mesh's (CartoonMesh, (V, 9) vertex rows)

    def outline(self, name: str) -> np.ndarray:
        """The bonds instance `name`'s hull outlines: its rows (hull_bond_rows), whole
        bonds where it draws both halves (no seam mid-bond), else its half (a whole
        bond would reach into the other group)."""
        bonds = self.bonds[name]
        return hull_bond_rows(bonds.starts, bonds.ends, bonds.radii)


def build_geometry(molecule: Molecule, rep: Representation, atom_shader: str,
                   connector_shader: str, frame: int = 0, rules: Sequence[Rule] = (),
                   styling: Optional[AtomStyling] = None) -> SceneGeometry:
    """`styling` (from style_atoms with the same arguments) saves re-evaluating the rules."""
    styling = styling or style_atoms(molecule, rep, atom_shader, connector_shader, rules)
    positions = molecule.positions(frame).astype(np.float32)
    atoms = {}
    spheres = styling.spheres()
    for index, name in enumerate(styling.names):
        mask = (styling.atom_group == index) & spheres
        if mask.any():
            atoms[name] = AtomInstances(positions[mask], styling.radii[mask], styling.colors[mask])
    bonds = {}
    if rep.bond_radius > 0 and molecule.n_bonds:
        bonds = _bond_groups(positions, molecule.bonds, styling, rep)
    cartoon = build_mesh(molecule, styling, rep, frame)
    return SceneGeometry(atoms, bonds, bounds(molecule, styling.radii, styling.spheres(), cartoon),
                         styling.radii, cartoon)


def _bond_groups(positions, pairs, styling: AtomStyling, rep: Representation):
    """Bond rows per instance (BondInstances): a whole bond where one instance draws
    both halves, else each half by the instance at its atom."""
    a, b = pairs[:, 0], pairs[:, 1]
    sticks = styling.sticks()
    # a bond needs both atoms as spheres; each half shows where its atom has sticks
    spheres = styling.spheres()
    shown = spheres[a] & spheres[b] & sticks[a] & sticks[b]
    group_a, group_b = styling.bond_group[a], styling.bond_group[b]
    colors = bond_colors(styling.colors, rep)
    radius = np.float32(rep.bond_radius)
    bonds = {}
    for index, name in enumerate(styling.names):
        at_a, at_b = shown & (group_a == index), shown & (group_b == index)
        if not (at_a.any() or at_b.any()):
            continue
        # rows: the bonds whose first atom is here (whole where the second is too),
        # then the second halves drawn here alone; in the order the halves had
        first, second = a[at_a], b[at_a]
        whole = (group_b == index)[at_a]
        alone = b[at_b & ~at_a]                      # a second atom whose first is elsewhere
        other = a[at_b & ~at_a]
        middle = (positions[first] + positions[second]) / np.float32(2.0)
        ends = np.where(whole[:, None], positions[second], middle)
        starts = np.concatenate([positions[first], positions[alone]])
        ends = np.concatenate([ends, (positions[alone] + positions[other]) / np.float32(2.0)])
        splits = np.concatenate([np.where(whole, WHOLE, HALF), np.full(len(alone), HALF)]).astype(np.float32)
        end_colors = np.concatenate([np.where(whole[:, None], colors[second], colors[first]), colors[alone]])
        bonds[name] = BondInstances(starts, ends.astype(np.float32), np.full(len(starts), radius, np.float32),
                                    np.concatenate([colors[first], colors[alone]]), splits, end_colors)
    return bonds


def bond_colors(colors: np.ndarray, rep: Representation) -> np.ndarray:
    """(N, 3) linear: each atom's half-bond colour (its own, or the uniform bond_color)."""
    if rep.bond_coloring == "uniform":
        return np.repeat(srgb_to_linear(rep.bond_color)[None, :], len(colors), axis=0)
    return np.asarray(colors, np.float32)


def hull_bond_rows(starts, ends, radii) -> np.ndarray:
    """Bond rows for the hull pass, laid out as the scene's bonds are (the colour left 0)."""
    rows = np.zeros((len(radii), BOND_COLUMNS), np.float32)
    rows[:, 0:3], rows[:, 3:6], rows[:, 6] = starts, ends, radii
    return rows


def build_mesh(molecule, styling: AtomStyling, rep: Representation, frame: int):
    """(mesh, vertex rows) or None where nothing is drawn as cartoon."""
    residues = molecule.residues
    if residues is None or styling.mode is None or not (styling.mode == CARTOON).any():
        return None
    drawn = styling.cartoon_residues(molecule)
    if not drawn.any():
        return None
    mesh = build_cartoon(residues, molecule.positions(frame), drawn, shape_of(rep))
    if len(mesh.triangles) == 0:
        return None
    colors = srgb_to_linear(residue_colors(residues, rep))
    trace = np.maximum(residues.trace, 0)
    ruled = styling.colored[trace] & (residues.trace >= 0)   # a rule's colour wins
    colors[ruled] = styling.colors[trace[ruled]]
    return mesh, mesh.interleaved(colors)
