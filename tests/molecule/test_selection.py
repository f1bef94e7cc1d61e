"""Atom selections on real files: each kind picks the right atoms of 4HHB (haemoglobin)."""
import numpy as np
import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.molecule.selection import KEYS, select
from molstyle.resources import molecules_dir


@pytest.fixture(scope="module")
def hemoglobin():
    return read_molecule(molecules_dir() / "4hhb.pdb")


@pytest.fixture(scope="module")
def caffeine():
    return read_molecule(molecules_dir() / "caffeine.xyz")


def _records(path):
    """(record, residue name, chain, element, atom name) per atom, straight from the PDB
    text: the reference counts do not depend on the reader or on selection.py."""
    rows = []
    for line in path.read_text().splitlines():
        if line.startswith(("ATOM  ", "HETATM")):
            rows.append((line[:6].strip(), line[17:20].strip(), line[21], line[76:78].strip(),
                         line[12:16].strip()))
        if line.startswith("ENDMDL"):
            break
    return rows


def test_the_reference_counts_come_from_the_file(hemoglobin):
    rows = _records(molecules_dir() / "4hhb.pdb")
    assert len(rows) == hemoglobin.n_atoms == 4779
    hetero = [r for r in rows if r[0] == "HETATM"]
    assert sum(r[0] == "ATOM" for r in rows) == 4384 and len(hetero) == 395
    assert sum(r[1] == "HOH" for r in hetero) == 221
    assert sum(r[1] != "HOH" for r in hetero) == 174
    assert sum(r[1] == "HEM" for r in rows) == 172
    assert sum(r[2] == "A" for r in rows) == 1168
    assert sum(r[3] in ("O", "N") for r in rows) == 1807


@pytest.mark.parametrize("selection,count", [
    ({}, 4779),
    ({"protein": True}, 4384),
    ({"hetero": True}, 395),
    ({"water": True}, 221),
    ({"ligand": True}, 174),
    ({"residue": ["HEM"]}, 172),
    ({"chain": ["A"]}, 1168),
    ({"element": ["O", "N"]}, 1807),
    ({"element": ["Fe"]}, 4),
    ({"protein": False}, 395),
    ({"water": False}, 4779 - 221),
], ids=str)
def test_each_kind_selects_the_right_number_of_4hhb_atoms(hemoglobin, selection, count):
    assert select(hemoglobin, selection).sum() == count


def test_atom_names_and_residue_numbers(hemoglobin):
    rows = _records(molecules_dir() / "4hhb.pdb")
    ca = np.array([r[4] == "CA" and r[0] == "ATOM" for r in rows])
    assert np.array_equal(select(hemoglobin, {"atom_name": ["CA"], "protein": True}), ca)
    assert ca.sum() == 141 + 146 + 141 + 146
    first_ten = select(hemoglobin, {"residue_number": [[1, 10]], "chain": ["A"], "protein": True})
    assert np.array_equal(np.unique(hemoglobin.residue_numbers[first_ten]), np.arange(1, 11))


def test_the_masks_are_the_right_atoms_not_just_the_right_counts(hemoglobin):
    rows = _records(molecules_dir() / "4hhb.pdb")
    heme = np.array([r[1] == "HEM" for r in rows])
    chain_a = np.array([r[2] == "A" for r in rows])
    assert np.array_equal(select(hemoglobin, {"residue": ["HEM"]}), heme)
    assert np.array_equal(select(hemoglobin, {"chain": ["A"]}), chain_a)
    assert np.array_equal(select(hemoglobin, {"residue": ["HEM"], "chain": ["A"]}), heme & chain_a)


def test_index_ranges_and_single_values(hemoglobin):
    mask = select(hemoglobin, {"index": [[0, 99], 120, [4777, 5000]]})
    assert np.array_equal(np.flatnonzero(mask), list(range(100)) + [120, 4777, 4778])


def test_not_any_and_all_combine(hemoglobin):
    ligand = select(hemoglobin, {"ligand": True})
    assert np.array_equal(select(hemoglobin, {"hetero": True, "not": {"water": True}}), ligand)
    assert select(hemoglobin, {"not": {"protein": True}}).sum() == 395
    assert select(hemoglobin, {"any": [{"water": True}, {"residue": ["HEM"]}]}).sum() == 221 + 172
    assert select(hemoglobin, {"all": [{"chain": ["A"]}, {"residue": ["HEM"]}]}).sum() == 43
    assert select(hemoglobin, {"any": []}).sum() == 0
    assert select(hemoglobin, {"not": {}}).sum() == 0


def test_names_are_matched_case_insensitively_where_files_differ(hemoglobin):
    assert select(hemoglobin, {"element": ["fe"]}).sum() == 4
    assert select(hemoglobin, {"residue": ["hem"]}).sum() == 172


def test_fields_a_format_lacks_select_nothing(caffeine):
    assert select(caffeine, {"chain": ["A"]}).sum() == 0
    assert select(caffeine, {"protein": True}).sum() == 0
    assert select(caffeine, {"hetero": False}).sum() == caffeine.n_atoms
    assert select(caffeine, {"element": ["N"]}).sum() == 4


def test_an_unknown_key_says_what_was_meant(hemoglobin):
    with pytest.raises(MolstyleError, match=r"unknown key 'residu' \(did you mean 'residue'\?\)"):
        select(hemoglobin, {"residu": ["HEM"]})
    with pytest.raises(MolstyleError, match="unknown key 'elemnt'"):
        select(hemoglobin, {"not": {"elemnt": ["O"]}})


def test_every_key_has_a_kind_the_schema_knows():
    assert {kind for kind, _ in KEYS.values()} <= {"strings", "ranges", "flag", "selection", "selections"}
