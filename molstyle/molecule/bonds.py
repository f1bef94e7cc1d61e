"""Bonds perceived from distances: i-j bonded when d <= r_i + r_j + tolerance.

r are covalent radii (Cordero 2008). Candidate pairs come from a uniform grid of
cubic cells, so only atoms in nearby cells are compared and the cost grows
linearly with the number of atoms. The cells are as wide as the longest bond
between two *common* atoms (the radius 98% of atoms do not exceed); the few
larger atoms (S, P, metals in a protein) look further, over more rings of
cells. Everything is numpy on whole arrays; there is no loop over atoms.

The work is bounded whatever the file: a cell holding more than
MAX_ATOMS_PER_CELL atoms is denser than any matter (some 8 atoms per cubic
ångström; diamond has 0.18), so its atoms get no perceived bonds (with a
warning) and every atom has at most 27 cells' worth of candidates. Over the
whole file, past MAX_CANDIDATES_PER_ATOM candidates or MAX_BONDS_PER_ATOM
bonds per atom on average, perception stops (no bonds, a warning). Candidate
pairs are tested in batches of at most MAX_PAIRS_PER_BATCH, so time is at most
linear in the atoms and memory stays bounded.
"""
import itertools
import math

import numpy as np

from molstyle.molecule.elements import MAX_NUMBER, covalent_radii

HYDROGEN = 1
COMMON_FRACTION = 0.98
# Real structures hold a few atoms per cell (a cell is about 2 Å wide), a few tens
# where conformers or docking poses overlap; beyond this the cell is not matter.
MAX_ATOMS_PER_CELL = 64
# Budgets over the whole file, per atom on average (the samples: <= 25 and <= 4).
MAX_CANDIDATES_PER_ATOM = 256
MAX_BONDS_PER_ATOM = 16
MAX_PAIRS_PER_BATCH = 1 << 21


def perceive_bonds(positions, numbers, tolerance: float = 0.45, min_distance: float = 0.4,
                   warnings: list = None):
    """Bonds of one conformer: ((B, 2) int32 pairs with i < j, sorted; (B,) int8 orders, all 1).

    Atoms closer than min_distance are overlapping sites, not bonded. Unknown
    elements (number 0) and dummy atoms never bond. H-H pairs are bonded only when neither
    hydrogen has any other bond (an H2 molecule), not in crowded C-H groups.
    Atoms in impossibly crowded cells are left unbonded; `warnings` gets a line saying so.
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    numbers = np.asarray(numbers).reshape(-1)
    atoms = np.flatnonzero((numbers > 0) & (numbers <= MAX_NUMBER))
    if len(atoms) < 2:
        return _empty()
    radii = covalent_radii(numbers)
    common = float(np.quantile(radii[atoms], COMMON_FRACTION, method="higher"))
    reach = 2.0 * common + tolerance
    large_reach = float(radii[atoms].max()) * 2.0 + tolerance
    rings = math.ceil(large_reach / reach)
    grid, atoms = _uncrowded_grid(positions, atoms, reach, rings, warnings)
    if len(atoms) < 2:
        return _empty()
    test = _BondTest(grid, atoms, positions, radii, tolerance, min_distance)
    large = np.flatnonzero(radii[atoms[grid.order]] > common)
    batches = itertools.chain(grid.pairs_within(), grid.pairs_around(large, rings) if len(large) else ())
    pairs = _collect(test, batches, len(atoms), warnings)
    bonds, _ = normalize_bonds(np.concatenate(pairs))  # a large atom's pairs come twice
    bonds = _without_crowded_hydrogen_pairs(bonds, numbers)
    return bonds, np.ones(len(bonds), np.int8)


def _uncrowded_grid(positions, atoms, reach, rings, warnings):
    """The grid of `atoms`, less those in cells over MAX_ATOMS_PER_CELL (with a warning)."""
    grid = CellGrid(positions[atoms], reach, padding=rings)
    crowded = grid.crowded(MAX_ATOMS_PER_CELL)
    if not crowded.any():
        return grid, atoms
    _warn(warnings, f"{int(crowded.sum())} atoms sit more than {MAX_ATOMS_PER_CELL} to a "
                    f"{reach:.2g} Å cube, denser than any matter: no bonds perceived for them")
    atoms = atoms[~crowded]
    return (CellGrid(positions[atoms], reach, padding=rings) if len(atoms) >= 2 else None), atoms


def _collect(test, batches, n_atoms, warnings) -> list:
    """The bonds of every batch of candidates, within budgets of candidates and bonds per atom.

    Past either budget no atoms are matter (real files stay far below: <= 25
    candidates and 4 bonds per atom in the samples), so perception stops, with no bonds.
    """
    candidates, found, pairs = 0, 0, [np.zeros((0, 2), np.int64)]
    for a, b in batches:
        candidates += len(a)
        if candidates > MAX_CANDIDATES_PER_ATOM * n_atoms:
            _warn(warnings, f"more than {MAX_CANDIDATES_PER_ATOM} neighbours per atom, denser "
                            "than any matter: no bonds perceived")
            return pairs[:1]
        pairs.append(test(a, b))
        found += len(pairs[-1])
        if found > MAX_BONDS_PER_ATOM * n_atoms:
            _warn(warnings, f"more than {MAX_BONDS_PER_ATOM} bonds per atom, denser than any "
                            "matter: no bonds perceived")
            return pairs[:1]
    return pairs


def _warn(warnings, message: str):
    if warnings is not None:
        warnings.append(message)


class _BondTest:
    """Keeps the candidate pairs (indices into the grid's sorted order) that are bonds.

    It works in the grid's sorted order, so that neighbours are close in memory,
    with one contiguous array per axis (1-D gathers are far faster than rows).
    """

    def __init__(self, grid, atoms, positions, radii, tolerance, min_distance):
        self.original = atoms[grid.order]
        self.axes = np.ascontiguousarray(positions[self.original].T, dtype=np.float32)
        self.half_reach = radii[self.original] + np.float32(tolerance / 2)
        self.min_d2 = np.float32(min_distance * min_distance)

    def __call__(self, a, b) -> np.ndarray:
        d2 = np.zeros(len(a), np.float32)
        for axis in self.axes:
            delta = axis.take(a)
            delta -= axis.take(b)
            delta *= delta
            d2 += delta
        limit = self.half_reach.take(a) + self.half_reach.take(b)
        keep = (d2 <= limit * limit) & (d2 >= self.min_d2)
        return np.stack([self.original[a[keep]], self.original[b[keep]]], axis=1)


class CellGrid:
    """Atoms binned into cubic cells of side `reach`, sorted by cell key.

    A cell's key runs fastest along z, so the cells (x, y, z-1..z+1) have
    consecutive keys and their atoms form one run of the sorted order: each
    neighbour column is one range, found with two binary searches. `padding`
    empty cells on each side keep every neighbour's key inside the grid.
    Pairs are indices into the sorted order (`order` maps them back).
    """

    def __init__(self, positions: np.ndarray, reach: float, padding: int = 1):
        cells = np.floor((positions - positions.min(axis=0)) / reach).astype(np.int64) + padding
        self.dims = cells.max(axis=0) + 1 + padding
        keys = self._key(cells.T)
        self.order = np.argsort(keys, kind="stable")
        sorted_keys = keys[self.order]
        # One row per occupied cell: its key, and its atoms' range in `bounds`.
        starts = np.flatnonzero(np.diff(sorted_keys, prepend=-1))
        self.keys = sorted_keys[starts]
        self.bounds = np.append(starts, len(keys))
        self.cell_of_atom = np.repeat(np.arange(len(starts)), np.diff(self.bounds))

    def crowded(self, most: int) -> np.ndarray:
        """(N,) bool, in the original order: atoms of cells holding more than `most` atoms."""
        sizes = np.diff(self.bounds)
        crowded = np.zeros(len(self.order), bool)
        if sizes.max(initial=0) > most:
            crowded[self.order] = (sizes > most)[self.cell_of_atom]
        return crowded

    def _key(self, cell):
        return (cell[0] * self.dims[1] + cell[1]) * self.dims[2] + cell[2]

    def _atoms_between(self, low, high):
        """Sorted-atom range [start, stop) of the cells with keys in [low, high]."""
        return (self.bounds[np.searchsorted(self.keys, low, "left")],
                self.bounds[np.searchsorted(self.keys, high, "right")])

    def pairs_within(self):
        """Every pair of atoms in the same or adjacent cells, once."""
        n = len(self.cell_of_atom)
        atoms = np.arange(n)
        # Own column: the atoms after this one in its cell, and the cell above.
        _, stop = self._atoms_between(self.keys, self.keys + 1)
        yield from _batches(atoms, atoms + 1, stop[self.cell_of_atom] - atoms - 1)
        # Four neighbour columns (the other half are visited from their side).
        for dx, dy in ((0, 1), (1, -1), (1, 0), (1, 1)):
            centre = self.keys + self._key((dx, dy, 0))
            start, stop = self._atoms_between(centre - 1, centre + 1)
            yield from _batches(atoms, start[self.cell_of_atom], (stop - start)[self.cell_of_atom])

    def pairs_around(self, atoms: np.ndarray, rings: int):
        """Each of `atoms` (sorted indices) with every atom up to `rings` cells away per axis."""
        columns = np.array([(dx, dy, 0) for dx in range(-rings, rings + 1)
                            for dy in range(-rings, rings + 1)]).T
        # All (atom, column) lookups at once: few atoms, many columns.
        centre = (self.keys[self.cell_of_atom[atoms]][:, None] + self._key(columns)).reshape(-1)
        start, stop = self._atoms_between(centre - rings, centre + rings)
        yield from _batches(np.repeat(atoms, columns.shape[1]), start, stop - start)


def _batches(atoms, start, length):
    """_expand in slices of at most about MAX_PAIRS_PER_BATCH pairs (one slice when that is all)."""
    total = int(length.sum(dtype=np.int64))
    if total <= MAX_PAIRS_PER_BATCH:
        yield _expand(atoms, start, length)
        return
    ends = np.cumsum(length, dtype=np.int64)
    cuts = np.searchsorted(ends, np.arange(MAX_PAIRS_PER_BATCH, total, MAX_PAIRS_PER_BATCH), "right")
    edges = np.unique(np.concatenate([[0], cuts, [len(ends)]]))
    for low, high in zip(edges[:-1], edges[1:]):
        yield _expand(atoms[low:high], start[low:high], length[low:high])


def _expand(atoms, start, length):
    """int32 pairs (atoms[k], start[k] + m) for m in range(length[k]), for every k."""
    length = length.astype(np.int32)
    left = np.repeat(atoms.astype(np.int32), length)
    base = np.repeat((start - (np.cumsum(length) - length)).astype(np.int32), length)
    return left, base + np.arange(int(length.sum()), dtype=np.int32)


def _without_crowded_hydrogen_pairs(bonds, numbers):
    """Drop H-H bonds except between two hydrogens bonded to nothing else."""
    i, j = bonds[:, 0], bonds[:, 1]
    hh = (numbers[i] == HYDROGEN) & (numbers[j] == HYDROGEN)
    if not hh.any():
        return bonds
    degree = np.bincount(np.concatenate([i[~hh], j[~hh]]), minlength=len(numbers))
    lone = hh & (degree[i] == 0) & (degree[j] == 0)
    return bonds[~hh | lone]


def normalize_bonds(bonds, orders=None):
    """Bonds as (B, 2) int32 with i < j, sorted, duplicates dropped (the highest order kept)."""
    bonds = np.sort(np.asarray(bonds, dtype=np.int64).reshape(-1, 2), axis=1)
    orders = (np.ones(len(bonds), np.int8) if orders is None
              else np.asarray(orders, dtype=np.int8).reshape(-1))
    if not len(bonds):
        return _empty()
    # One int64 key per row, ordered by pair and then by descending order, so the
    # first row of each pair is the one to keep (one argsort beats a lexsort).
    n = int(bonds.max()) + 1
    key = (bonds[:, 0] * n + bonds[:, 1]) * 16 + (15 - np.clip(orders, 0, 15))
    index = np.argsort(key)
    bonds, orders, pair = bonds[index], orders[index], key[index] // 16
    new = np.ones(len(bonds), bool)
    new[1:] = pair[1:] != pair[:-1]
    return bonds[new].astype(np.int32), orders[new]


def merge_bonds(first, first_orders, second, second_orders):
    """The union of two bond lists; where both have a pair, the higher order wins."""
    return normalize_bonds(np.concatenate([first, second]),
                           np.concatenate([first_orders, second_orders]))


def _empty():
    return np.zeros((0, 2), np.int32), np.zeros(0, np.int8)
