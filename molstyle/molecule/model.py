"""The Molecule: numpy arrays, one per atom property, no per-atom objects."""
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from molstyle.molecule.residues import Residues


@dataclass(eq=False)
class Molecule:
    """A molecule (or crystal fragment, or biomolecule) read from one file.

    elements:  (N,) str, element symbols as written in the periodic table ("C", "Fe")
    numbers:   (N,) int16 atomic numbers (0 for unknown)
    frames:    (F, N, 3) float32 positions in ångström; F >= 1
    bonds:     (B, 2) int32 atom index pairs, i < j
    bond_orders: (B,) int8 (1, 2, 3; 4 aromatic)
    Biomolecule fields are None for small-molecule formats.
    """

    elements: np.ndarray
    numbers: np.ndarray
    frames: np.ndarray
    bonds: np.ndarray
    bond_orders: np.ndarray
    name: str = ""
    format: str = ""
    source: str = ""
    charges: Optional[np.ndarray] = None        # (N,) int8 formal charges
    atom_names: Optional[np.ndarray] = None     # (N,) str
    residue_names: Optional[np.ndarray] = None  # (N,) str
    residue_numbers: Optional[np.ndarray] = None  # (N,) int32
    chains: Optional[np.ndarray] = None         # (N,) str
    hetero: Optional[np.ndarray] = None         # (N,) bool (HETATM)
    cell: Optional[np.ndarray] = None           # (3, 3) float, lattice vectors as rows
    warnings: list = field(default_factory=list)
    bond_source: str = ""   # "file", "perceived" or "file+perceived"
    records: int = 1        # molecules in the file (SDF records); only the first is read
    residues: Optional[Residues] = None   # PDB/mmCIF: per-residue chain, trace, secondary structure

    @property
    def n_atoms(self) -> int:
        return int(self.frames.shape[1])

    @property
    def n_frames(self) -> int:
        return int(self.frames.shape[0])

    @property
    def n_bonds(self) -> int:
        return int(self.bonds.shape[0])

    def positions(self, frame: int = 0) -> np.ndarray:
        return self.frames[frame]

    def bounds(self, frame: Optional[int] = None) -> np.ndarray:
        """(2, 3) [min corner, max corner] of one frame, or of all frames by default."""
        points = self.frames.reshape(-1, 3) if frame is None else self.frames[frame]
        if not len(points):
            return np.zeros((2, 3), np.float32)
        return np.stack([points.min(axis=0), points.max(axis=0)])

    def element_counts(self) -> dict:
        """Symbol -> atom count, in Hill order (C, H, then alphabetical; alphabetical without C)."""
        symbols, counts = np.unique(self.elements.astype(str), return_counts=True)
        found = dict(zip(symbols.tolist(), counts.tolist()))
        first = ["C", "H"] if "C" in found else []
        order = [s for s in first if s in found] + sorted(s for s in found if s not in first)
        return {s: found[s] for s in order}
