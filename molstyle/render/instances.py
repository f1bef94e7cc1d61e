"""Per-instance arrays for ball-and-stick: one sphere per atom, one cylinder per half-bond;
and the cartoon's vertex rows (build_mesh, over geometry/cartoon.py).

Pure numpy, built once per molecule and frame (never per draw), grouped by the
shader instance that draws them so that different atom sets can use different
shaders. Colours are converted from sRGB 0-255 to linear floats here, once.

The style rules (docs/rules.md) decide per atom which instance draws it, which
draws the half-bond at it, its colour, radius and visibility (AtomStyling, made
once per molecule and style); a bond between atoms of two groups is drawn half
by each. A bond touching a hidden atom is hidden.
"""
from dataclasses import dataclass, field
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


# The instance rows below as vertex attributes: (connector, colour) -> moderngl buffer
# format and names. Passes that need no colour (depth, shadow, hull) skip it (12x).
# Atoms: centre, radius, colour; half-bonds and hull bonds: start, end, radius, colour.
INSTANCE_LAYOUTS = {
    (False, True): ("3f 1f 3f/i", "a_center", "a_radius", "a_color"),
    (True, True): ("3f 3f 1f 3f/i", "a_start", "a_end", "a_radius", "a_color"),
    (False, False): ("3f 1f 12x/i", "a_center", "a_radius"),
    (True, False): ("3f 3f 1f 12x/i", "a_start", "a_end", "a_radius"),
}
ATOM_COLUMNS, BOND_COLUMNS = 7, 10


def instance_layout(connector: bool, colour: bool = True) -> tuple:
    return INSTANCE_LAYOUTS[(bool(connector), bool(colour))]


@dataclass(frozen=True)
class AtomInstances:
    centers: np.ndarray   # (n, 3) float32
    radii: np.ndarray     # (n,) float32
    colors: np.ndarray    # (n, 3) float32 linear

    def interleaved(self) -> np.ndarray:
        return np.column_stack([self.centers, self.radii, self.colors]).astype(np.float32)


@dataclass(frozen=True)
class BondInstances:
    starts: np.ndarray    # (m, 3) float32: the atom end
    ends: np.ndarray      # (m, 3) float32: the bond's midpoint
    radii: np.ndarray     # (m,) float32
    colors: np.ndarray    # (m, 3) float32 linear

    def interleaved(self) -> np.ndarray:
        return np.column_stack([self.starts, self.ends, self.radii, self.colors]).astype(np.float32)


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
    bonds: Dict[str, BondInstances]       # shader instance name -> its half-bonds
    bounds: Bounds
    # shader instance name -> the bonds its hull outlines, (k, BOND_COLUMNS) start, end,
    # radius, colour (unused, 0): whole bonds where the instance draws both halves (no
    # seam mid-bond), else its half
    outlines: Dict[str, np.ndarray] = field(default_factory=dict)
    atom_radii: Optional[np.ndarray] = None   # (N,) every atom's sphere radius, hidden ones too
    cartoon: Optional[tuple] = None           # build_mesh's (CartoonMesh, (V, 9) vertex rows)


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
    bonds, outlines = {}, {}
    if rep.bond_radius > 0 and molecule.n_bonds:
        bonds, outlines = _bond_groups(positions, molecule.bonds, styling, rep)
    cartoon = build_mesh(molecule, styling, rep, frame)
    return SceneGeometry(atoms, bonds, bounds(molecule, styling.radii, styling.spheres(), cartoon),
                         outlines, styling.radii, cartoon)


def _bond_groups(positions, pairs, styling: AtomStyling, rep: Representation):
    """Half-bonds grouped by the instance at their atom; hull outlines per group."""
    halves = half_bonds(positions, pairs, styling.colors, rep)
    a, b = pairs[:, 0], pairs[:, 1]
    sticks = styling.sticks()
    # a bond needs both atoms as spheres; each half shows where its atom has sticks
    spheres = styling.spheres()
    shown = spheres[a] & spheres[b] & sticks[a] & sticks[b]
    group_a, group_b = styling.bond_group[a], styling.bond_group[b]
    half_group = np.concatenate([group_a, group_b])
    half_shown = np.concatenate([shown, shown])
    whole = hull_bond_rows(positions[a], positions[b], np.full(len(a), rep.bond_radius))
    bonds, outlines = {}, {}
    for index, name in enumerate(styling.names):
        mask = (half_group == index) & half_shown
        if not mask.any():
            continue
        bonds[name] = BondInstances(halves.starts[mask], halves.ends[mask], halves.radii[mask],
                                    halves.colors[mask])
        both = (group_a == index) & (group_b == index) & shown
        alone = mask & ~np.concatenate([both, both])
        half_rows = hull_bond_rows(halves.starts[alone], halves.ends[alone], halves.radii[alone])
        outlines[name] = np.vstack([whole[both], half_rows]).astype(np.float32)
    return bonds, outlines


def hull_bond_rows(starts, ends, radii) -> np.ndarray:
    """Bond rows for the hull pass, laid out as half-bonds are (the colour left 0)."""
    rows = np.zeros((len(radii), BOND_COLUMNS), np.float32)
    rows[:, 0:3], rows[:, 3:6], rows[:, 6] = starts, ends, radii
    return rows


def half_bonds(positions: np.ndarray, pairs: np.ndarray, colors: np.ndarray,
               rep: Representation) -> BondInstances:
    """Each bond as two half-cylinders, each coloured after the atom at its end."""
    a, b = pairs[:, 0], pairs[:, 1]
    middle = (positions[a] + positions[b]) / 2.0
    starts = np.concatenate([positions[a], positions[b]])
    ends = np.concatenate([middle, middle])
    if rep.bond_coloring == "uniform":
        half_colors = np.repeat(srgb_to_linear(rep.bond_color)[None, :], len(starts), axis=0)
    else:
        half_colors = np.concatenate([colors[a], colors[b]])
    radius = np.full(len(starts), rep.bond_radius, np.float32)
    return BondInstances(starts.astype(np.float32), ends.astype(np.float32), radius,
                         half_colors.astype(np.float32))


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
