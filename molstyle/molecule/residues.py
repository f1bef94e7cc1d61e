"""Residues of a biomolecule: chain and residue identity, the polymer trace atom and
the secondary structure, one entry per residue (numpy arrays, no per-residue objects).

The trace atom is the one a cartoon runs through: Cα for amino acids (a carbon
named CA in a residue with N and C, so a calcium ion named CA is not one), P for
nucleotides (C1' where a nucleotide has no P, as the 5' end often has none).
Secondary structure comes from the file (PDB HELIX/SHEET, mmCIF _struct_conf and
_struct_sheet_range, as gemmi reads them) or, where the file has none, is computed
from the Cα trace with biotite's P-SEA (secondary.py).
"""
from dataclasses import dataclass

import numpy as np

COIL, HELIX, STRAND = 0, 1, 2
NONE, PROTEIN, NUCLEIC = 0, 1, 2
# trace atoms further apart than this (ångström) are not bonded: the chain has a gap
MAX_STEP = {PROTEIN: 4.3, NUCLEIC: 8.0}


@dataclass(eq=False)
class Residues:
    """R residues in file order; every array has R rows except atom_residue (N,)."""

    chain: np.ndarray          # (R,) str
    number: np.ndarray         # (R,) int32 residue sequence number
    icode: np.ndarray          # (R,) str insertion code ("" for none)
    name: np.ndarray           # (R,) str residue name
    atom_start: np.ndarray     # (R,) int32 first atom of the residue
    atom_residue: np.ndarray   # (N,) int32 each atom's residue
    trace: np.ndarray          # (R,) int32 trace atom, -1 where the residue has none
    kind: np.ndarray           # (R,) int8 NONE | PROTEIN | NUCLEIC
    secondary: np.ndarray      # (R,) int8 COIL | HELIX | STRAND
    element: np.ndarray        # (R,) int32 which helix or strand (from 1; 0 in coil)
    secondary_source: str = "none"   # "file" | "computed" | "none" (no amino acids)

    @property
    def n_residues(self) -> int:
        return int(len(self.number))

    def polymer(self) -> np.ndarray:
        return self.trace >= 0

    def segments(self, secondary: int) -> int:
        """How many helices (or strands) there are: distinct elements of that kind."""
        return int(len(np.unique(self.element[(self.secondary == secondary) & (self.element > 0)])))

    def set_runs(self, secondary: np.ndarray) -> None:
        """Secondary structure per residue; each run of one kind in one chain an element."""
        self.secondary[:] = np.where(self.kind == PROTEIN, secondary, COIL)
        ss = self.secondary
        new = np.r_[True, (ss[1:] != ss[:-1]) | (self.chain[1:] != self.chain[:-1])]
        ids = np.cumsum(new).astype(np.int32)
        self.element[:] = np.where(ss != COIL, ids, 0)


def residue_starts(chains, numbers, icodes, names) -> np.ndarray:
    """(R,) first atom of each residue: where chain, number, insertion code or name changes."""
    n = len(numbers)
    if n == 0:
        return np.zeros(0, np.int32)
    change = np.zeros(n, bool)
    change[0] = True
    for values in (chains, numbers, icodes, names):
        change[1:] |= values[1:] != values[:-1]
    return np.flatnonzero(change).astype(np.int32)


def build_residues(chains, numbers, icodes, names, atom_names, elements, positions) -> Residues:
    """Residues from per-atom arrays (str arrays, int numbers, (N, 3) positions)."""
    starts = residue_starts(chains, numbers, icodes, names)
    n_atoms = len(numbers)
    atom_residue = (np.searchsorted(starts, np.arange(n_atoms), side="right") - 1).astype(np.int32)
    trace, kind = _trace_atoms(starts, atom_residue, atom_names, elements, n_atoms)
    residues = Residues(chain=chains[starts], number=numbers[starts].astype(np.int32),
                        icode=icodes[starts], name=names[starts], atom_start=starts,
                        atom_residue=atom_residue, trace=trace, kind=kind,
                        secondary=np.zeros(len(starts), np.int8),
                        element=np.zeros(len(starts), np.int32))
    return residues


def _per_residue(mask, atom_residue, n_residues) -> np.ndarray:
    """(R,) index of the last atom in each residue where mask holds, -1 where none does."""
    found = np.full(n_residues, -1, np.int64)
    hits = np.flatnonzero(mask)
    found[atom_residue[hits]] = hits
    return found


def _trace_atoms(starts, atom_residue, atom_names, elements, n_atoms):
    n_res = len(starts)
    names = np.char.strip(np.asarray(atom_names, str))
    carbon = np.asarray(elements, str) == "C"
    ca = _per_residue((names == "CA") & carbon, atom_residue, n_res)
    n = _per_residue(names == "N", atom_residue, n_res)
    c = _per_residue(names == "C", atom_residue, n_res)
    p = _per_residue(names == "P", atom_residue, n_res)
    c1 = _per_residue(names == "C1'", atom_residue, n_res)
    protein = (ca >= 0) & (n >= 0) & (c >= 0)
    nucleic = ~protein & ((p >= 0) & (c1 >= 0) | (c1 >= 0) & (_per_residue(names == "C4'", atom_residue, n_res) >= 0))
    trace = np.where(protein, ca, np.where(nucleic, np.where(p >= 0, p, c1), -1)).astype(np.int32)
    kind = np.where(protein, PROTEIN, np.where(nucleic, NUCLEIC, NONE)).astype(np.int8)
    return trace, kind


def mark_ranges(residues: Residues, ranges, code: int) -> int:
    """Set `code` over each (chain, first (num, icode), last (num, icode)) range, each
    range its own element; returns how many ranges were found."""
    index = {(c, int(n), i): k for k, (c, n, i) in
             enumerate(zip(residues.chain.tolist(), residues.number.tolist(), residues.icode.tolist()))}
    marked = 0
    for chain, first, last in ranges:
        a, b = index.get((chain, *first)), index.get((chain, *last))
        if a is None or b is None or b < a:
            continue
        protein = residues.kind[a:b + 1] == PROTEIN
        residues.secondary[a:b + 1] = np.where(protein, code, residues.secondary[a:b + 1])
        residues.element[a:b + 1] = np.where(protein, residues.element.max() + 1, residues.element[a:b + 1])
        marked += 1
    return marked
