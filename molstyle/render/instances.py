"""Per-instance arrays for ball-and-stick: one sphere per atom, one cylinder per half-bond.

Pure numpy, built once per molecule and frame (never per draw), grouped by the
shader instance that draws them so that different atom sets can use different
shaders. Colours are converted from sRGB 0-255 to linear floats here, once.
"""
from dataclasses import dataclass
from typing import Dict

import numpy as np

from molstyle.molecule import elements
from molstyle.molecule.model import Molecule
from molstyle.providers.camera import Bounds
from molstyle.style.model import Representation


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


def bounds(molecule: Molecule, radii: np.ndarray) -> Bounds:
    """A sphere around every atom of every frame, so the camera holds still in playback."""
    frames = molecule.frames
    low = frames.min(axis=(0, 1)) - radii.max(initial=0.0)
    high = frames.max(axis=(0, 1)) + radii.max(initial=0.0)
    center = (low + high) / 2.0
    reach = np.linalg.norm(frames - center, axis=2).max(initial=0.0) + radii.max(initial=0.0)
    return Bounds(center=center.astype(np.float64), radius=float(max(reach, 0.5)))


@dataclass(frozen=True)
class SceneGeometry:
    atoms: Dict[str, AtomInstances]       # shader instance name -> its atoms
    bonds: Dict[str, BondInstances]       # shader instance name -> its half-bonds
    bounds: Bounds


def build_geometry(molecule: Molecule, rep: Representation, atom_shader: str,
                   connector_shader: str, frame: int = 0) -> SceneGeometry:
    positions = molecule.positions(frame).astype(np.float32)
    radii = atom_radii(molecule, rep)
    colors = atom_colors(molecule, rep)
    atoms = {atom_shader: AtomInstances(positions, radii, colors)}
    bonds = {}
    if rep.bond_radius > 0 and molecule.n_bonds:
        bonds[connector_shader] = half_bonds(positions, molecule.bonds, colors, rep)
    return SceneGeometry(atoms, bonds, bounds(molecule, radii))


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
