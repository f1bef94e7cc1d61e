import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from molstyle.molecule import read_molecule
from molstyle.molecule.bonds import merge_bonds, normalize_bonds, perceive_bonds
from molstyle.molecule.elements import covalent_radii


def brute_force_bonds(positions, numbers, tolerance=0.45, min_distance=0.4):
    """Every pair tested, for comparison; H-H kept only between two otherwise unbonded H."""
    radii = covalent_radii(numbers).astype(float)
    d = np.linalg.norm(positions[:, None] - positions[None], axis=2)
    bonded = (d <= radii[:, None] + radii[None] + tolerance) & (d >= min_distance)
    bonded &= (numbers[:, None] > 0) & (numbers[None] > 0)
    np.fill_diagonal(bonded, False)
    hh = (numbers[:, None] == 1) & (numbers[None] == 1)
    lone = (bonded & ~hh).sum(axis=1) == 0
    bonded &= ~hh | (lone[:, None] & lone[None])
    return {tuple(p) for p in np.argwhere(np.triu(bonded, 1)).tolist()}


def bond_set(bonds):
    return {tuple(b) for b in bonds.tolist()}


@pytest.mark.parametrize("name, count", [
    ("water.xyz", 2), ("caffeine.xyz", 25), ("anthracene.xyz", 26), ("c60.xyz", 90),
    ("as4o6_constructed.xyz", 12),
])
def test_known_molecules(bundled, name, count):
    molecule = read_molecule(bundled / name)
    bonds, orders = perceive_bonds(molecule.frames[0], molecule.numbers)
    assert len(bonds) == count
    assert (orders == 1).all()


@pytest.mark.parametrize("seed", range(4))
def test_grid_finds_exactly_the_brute_force_bonds(seed):
    rng = np.random.default_rng(seed)
    # Dense random atoms, with a few large ones (Fe, Cs) that reach past one cell.
    positions = rng.uniform(0, 12, (1500, 3))
    numbers = rng.choice([1, 1, 6, 6, 7, 8, 16, 26, 55], 1500, p=[.25, .25, .2, .1, .08, .08, .02, .01, .01])
    bonds, _ = perceive_bonds(positions, numbers)
    assert bond_set(bonds) == brute_force_bonds(positions, numbers)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-6, 6), st.floats(-6, 6), st.floats(-6, 6),
                          st.sampled_from([0, 1, 6, 8, 17, 26, 92])), min_size=0, max_size=40))
def test_grid_agrees_with_brute_force_on_any_small_set(atoms):
    positions = np.array([a[:3] for a in atoms], dtype=np.float64).reshape(-1, 3)
    numbers = np.array([a[3] for a in atoms], dtype=np.int16)
    bonds, orders = perceive_bonds(positions, numbers)
    assert bonds.dtype == np.int32 and orders.dtype == np.int8
    assert bond_set(bonds) == brute_force_bonds(positions, numbers)


def test_bonds_are_sorted_pairs_with_i_below_j(bundled):
    molecule = read_molecule(bundled / "caffeine.xyz")
    bonds, _ = perceive_bonds(molecule.frames[0], molecule.numbers)
    assert (bonds[:, 0] < bonds[:, 1]).all()
    assert bonds.tolist() == sorted(bonds.tolist())


def test_isolated_h2_is_bonded():
    bonds, _ = perceive_bonds([[0, 0, 0], [0.74, 0, 0]], [1, 1])
    assert bonds.tolist() == [[0, 1]]


def test_hydrogens_of_one_carbon_are_not_bonded_to_each_other():
    # A squeezed CH2: the two H are 1.0 A apart, closer than H-H's limit (1.07 A).
    positions = [[0, 0, 0], [0.6, 0.8, 0], [-0.4, 0.8, 0]]
    bonds, _ = perceive_bonds(positions, [6, 1, 1])
    assert bond_set(bonds) == {(0, 1), (0, 2)}


def test_overlapping_and_unknown_atoms_do_not_bond():
    assert len(perceive_bonds([[0, 0, 0], [0.2, 0, 0]], [6, 6])[0]) == 0
    assert len(perceive_bonds([[0, 0, 0], [1.0, 0, 0]], [6, 0])[0]) == 0


@pytest.mark.parametrize("n", [0, 1])
def test_fewer_than_two_atoms(n):
    bonds, orders = perceive_bonds(np.zeros((n, 3)), np.full(n, 6))
    assert bonds.shape == (0, 2) and orders.shape == (0,)


def test_tolerance_widens_the_search():
    positions, numbers = [[0, 0, 0], [1.8, 0, 0]], [6, 6]  # C-C limit 1.97 A at 0.45
    assert len(perceive_bonds(positions, numbers, tolerance=0.45)[0]) == 1
    assert len(perceive_bonds(positions, numbers, tolerance=0.2)[0]) == 0


def test_normalize_and_merge_keep_the_highest_order_once():
    bonds, orders = normalize_bonds([[3, 1], [1, 3], [0, 2]], [1, 2, 1])
    assert bonds.tolist() == [[0, 2], [1, 3]] and orders.tolist() == [1, 2]
    merged, orders = merge_bonds(bonds, orders, np.array([[0, 2], [4, 5]]), np.array([3, 1]))
    assert merged.tolist() == [[0, 2], [1, 3], [4, 5]] and orders.tolist() == [3, 2, 1]


def test_batched_candidate_pairs_give_the_same_bonds(bundled, monkeypatch):
    from molstyle.molecule import bonds as module
    molecule = read_molecule(bundled / "4hhb.pdb")
    whole = perceive_bonds(molecule.frames[0], molecule.numbers)[0]
    monkeypatch.setattr(module, "MAX_PAIRS_PER_BATCH", 997)
    batched = perceive_bonds(molecule.frames[0], molecule.numbers)[0]
    assert len(whole) > 4000 and whole.tolist() == batched.tolist()


def test_every_sample_file_is_far_below_the_crowding_cap(shared):
    from molstyle.molecule.bonds import MAX_ATOMS_PER_CELL, CellGrid
    for name in ("4hhb.pdb", "1crn.pdb", "c60.xyz", "mg_hcp_4x4x3.extxyz", "nacl_rocksalt_3x3x3.extxyz"):
        positions = read_molecule(shared / name).frames[0]
        grid = CellGrid(positions.astype(np.float64), 2.0)
        assert np.diff(grid.bounds).max() * 4 <= MAX_ATOMS_PER_CELL, name


def test_a_crowded_blob_gets_no_bonds_and_a_warning_while_the_rest_keeps_its_own(bundled):
    from molstyle.molecule.bonds import MAX_ATOMS_PER_CELL
    caffeine = read_molecule(bundled / "caffeine.xyz")
    blob = np.zeros((MAX_ATOMS_PER_CELL + 1, 3))  # all at one point, 100 Å away
    blob[:, 0] = 100 + np.linspace(0, 0.3, len(blob))
    positions = np.concatenate([caffeine.frames[0], blob])
    numbers = np.concatenate([caffeine.numbers, np.full(len(blob), 6, np.int16)])
    warnings = []
    bonds, _ = perceive_bonds(positions, numbers, warnings=warnings)
    assert bonds.tolist() == caffeine.bonds.tolist()
    assert warnings == [f"{len(blob)} atoms sit more than {MAX_ATOMS_PER_CELL} to a 2 Å cube, "
                        "denser than any matter: no bonds perceived for them"]


def test_a_full_but_possible_cell_is_still_perceived(bundled):
    from molstyle.molecule.bonds import MAX_ATOMS_PER_CELL
    # MAX_ATOMS_PER_CELL atoms on a line through one cell: crowded but not over the cap.
    positions = np.zeros((MAX_ATOMS_PER_CELL // 4, 3))
    positions[:, 0] = np.linspace(0, 1.9, len(positions))
    warnings = []
    bonds, _ = perceive_bonds(positions, np.full(len(positions), 6), warnings=warnings)
    assert warnings == [] and len(bonds) > 0


def test_more_bonds_per_atom_than_matter_has_stop_perception_with_a_warning():
    from molstyle.molecule.bonds import MAX_BONDS_PER_ATOM
    # A cubic lattice 0.7 Å apart: 22 atoms to a cell (under the cell cap), 46 neighbours in reach.
    side = np.arange(20) * 0.7
    positions = np.stack(np.meshgrid(side, side, side), -1).reshape(-1, 3)
    warnings = []
    bonds, _ = perceive_bonds(positions, np.full(len(positions), 6), warnings=warnings)
    assert len(bonds) == 0
    assert warnings == [f"more than {MAX_BONDS_PER_ATOM} bonds per atom, denser than any matter: "
                        "no bonds perceived"]


def test_more_candidates_per_atom_than_matter_has_stop_perception_with_a_warning():
    from molstyle.molecule.bonds import MAX_CANDIDATES_PER_ATOM
    # Clumps of 60 overlapping atoms (never bonded, closer than min_distance), 2.3 Å apart.
    side = np.arange(5) * 2.3
    centres = np.stack(np.meshgrid(side, side, side), -1).reshape(-1, 3)
    offsets = np.random.default_rng(0).uniform(0, 0.1, (len(centres), 60, 3))
    positions = (centres[:, None] + offsets).reshape(-1, 3)
    warnings = []
    bonds, _ = perceive_bonds(positions, np.full(len(positions), 6), warnings=warnings)
    assert len(bonds) == 0
    assert warnings == [f"more than {MAX_CANDIDATES_PER_ATOM} neighbours per atom, denser than any "
                        "matter: no bonds perceived"]
