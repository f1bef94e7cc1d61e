"""Large synthetic structures for the scaling curve: a real protein tiled in a grid.

Built in numpy: positions are shifted copies, bonds the original bonds offset by
each copy's first atom index, so a million atoms take well under a second.
"""
import math

import numpy as np

from molstyle.molecule.model import Molecule

GAP = 2.0  # ångström between neighbouring copies


def tiled(molecule: Molecule, copies: int) -> Molecule:
    """`copies` copies of `molecule` in a near-cubic grid, as one Molecule."""
    copies = max(1, int(copies))
    positions = molecule.positions(0).astype(np.float32)
    low, high = positions.min(axis=0), positions.max(axis=0)
    pitch = (high - low) + GAP
    side = math.ceil(copies ** (1.0 / 3.0) - 1e-9)
    cells = np.stack(np.unravel_index(np.arange(copies), (side, side, side)), axis=1)
    offsets = (cells * pitch).astype(np.float32)                       # (copies, 3)
    frames = (positions[None, :, :] - low + offsets[:, None, :]).reshape(1, -1, 3)
    n = molecule.n_atoms
    bonds = (molecule.bonds[None, :, :] + (np.arange(copies) * n)[:, None, None]).reshape(-1, 2)
    return Molecule(
        elements=np.tile(molecule.elements, copies),
        numbers=np.tile(molecule.numbers, copies),
        frames=np.ascontiguousarray(frames, np.float32),
        bonds=bonds.astype(np.int32),
        bond_orders=np.tile(molecule.bond_orders, copies),
        name=f"{molecule.name}x{copies}",
        format=molecule.format,
        source=f"{molecule.source} tiled {copies}x",
    )


def copies_for(atoms: int, molecule: Molecule) -> int:
    """How many copies come closest to `atoms` atoms (at least one)."""
    return max(1, int(round(atoms / molecule.n_atoms)))
