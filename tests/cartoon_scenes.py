"""Synthetic polymers for cartoon tests: straight chains and ideal helices of
residues with N, CA and C atoms, their secondary structure set by hand."""
import numpy as np

from molstyle.molecule import elements
from molstyle.molecule.model import Molecule
from molstyle.molecule.residues import build_residues

RISE = 3.8   # Cα to Cα


def chain(ca_positions, numbers=None, secondary=None, chain_id="A", ions=()):
    """A protein chain with one residue per Cα (N and C placed beside it), then
    `ions`: (element, position) pairs, each a hetero residue of its own."""
    ca = np.asarray(ca_positions, np.float64)
    n, k = len(ca), len(ions)
    numbers = np.arange(1, n + 1) if numbers is None else np.asarray(numbers)
    offsets = np.array([[0.0, 0.0, 0.6], [0.0, 0.0, 0.0], [0.0, 0.0, -0.6]])
    positions = np.vstack([(ca[:, None, :] + offsets[None]).reshape(-1, 3),
                           np.asarray([p for _, p in ions], float).reshape(-1, 3)])
    names = np.r_[np.tile(np.array(["N", "CA", "C"]), n), [e.upper() for e, _ in ions]]
    symbols = np.r_[np.tile(np.array(["N", "C", "C"]), n), [e for e, _ in ions]]
    mol = Molecule(
        elements=symbols, numbers=np.array([elements.atomic_number(s) for s in symbols], np.int16),
        frames=positions[None].astype(np.float32), bonds=np.zeros((0, 2), np.int32),
        bond_orders=np.zeros(0, np.int8), name="chain", format="pdb",
        atom_names=names, residue_names=np.r_[np.full(3 * n, "ALA"), [e.upper() for e, _ in ions]],
        residue_numbers=np.r_[np.repeat(numbers, 3), 1000 + np.arange(k)].astype(np.int32),
        chains=np.full(3 * n + k, chain_id), hetero=np.r_[np.zeros(3 * n, bool), np.ones(k, bool)])
    residues = build_residues(mol.chains, mol.residue_numbers, np.full(3 * n + k, ""), mol.residue_names,
                              mol.atom_names, mol.elements, mol.frames[0])
    residues.set_runs(np.r_[np.zeros(n, np.int8) if secondary is None else np.asarray(secondary, np.int8),
                            np.zeros(k, np.int8)])
    residues.secondary_source = "file"
    mol.residues = residues
    return mol


def straight(n, axis=(1.0, 0.0, 0.0), skip=()):
    """n residues on a line; residue numbers in `skip` are missing (a gap in space too)."""
    numbers = [k for k in range(1, n + 1 + len(skip)) if k not in skip]
    return np.outer(np.asarray(numbers, float) - 1, axis) * RISE, numbers


def alpha_helix(n, radius=2.3, rise=1.5, turn_degrees=100.0):
    """Cα of an ideal right-handed α-helix along +z."""
    angle = np.radians(turn_degrees) * np.arange(n)
    return np.column_stack([radius * np.cos(angle), radius * np.sin(angle), rise * np.arange(n)])
