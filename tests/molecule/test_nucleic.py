"""The `nucleic` selection key: DNA and RNA residues by gemmi's residue table, and the
built-in styles drawing them as cartoon.

tests/data/nucleic.pdb is constructed (its REMARKs say how): no DNA or RNA entry is
among the bundled or shared molecules. Chain A is a 6-nucleotide DNA strand (DA DC
DG DT DA DC, ATOM records), chain B a 4-nucleotide RNA (A PSU G U, the
pseudouridine PSU a HETATM record, as in deposited files), then one water.
"""
from pathlib import Path

import numpy as np
import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.molecule.residues import NUCLEIC
from molstyle.molecule.selection import select
from molstyle.render.instances import build_mesh, style_atoms
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style, load_style_text
from molstyle.style.sources import builtin_names

NUCLEIC_PDB = Path(__file__).resolve().parent.parent / "data" / "nucleic.pdb"


@pytest.fixture(scope="module")
def nucleic():
    return read_molecule(NUCLEIC_PDB)


def _records(path):
    """(record, residue name) per atom, from the PDB text itself."""
    return [(line[:6].strip(), line[17:20].strip()) for line in path.read_text().splitlines()
            if line.startswith(("ATOM  ", "HETATM"))]


def test_nucleic_selects_the_nucleotides_and_nothing_else(nucleic):
    residues = nucleic.residues
    assert list(residues.name) == ["DA", "DC", "DG", "DT", "DA", "DC", "A", "PSU", "G", "U", "HOH"]
    assert (residues.kind[:10] == NUCLEIC).all()
    rows = _records(NUCLEIC_PDB)
    expected = np.array([name != "HOH" for _, name in rows])
    mask = select(nucleic, {"nucleic": True})
    assert np.array_equal(mask, expected) and mask.sum() == 207
    # the pseudouridine is a HETATM record in the RNA chain, and still a nucleotide
    psu = np.array([name == "PSU" for _, name in rows])
    assert mask[psu].all() and select(nucleic, {"hetero": True})[psu].all()
    assert select(nucleic, {"nucleic": False}).sum() == 1       # the water
    assert select(nucleic, {"protein": True}).sum() == 0


def test_nucleic_selects_no_protein_ligand_or_small_molecule():
    hemoglobin = read_molecule(molecules_dir() / "4hhb.pdb")
    assert select(hemoglobin, {"nucleic": True}).sum() == 0
    assert select(hemoglobin, {"nucleic": False}).sum() == hemoglobin.n_atoms
    assert select(read_molecule(molecules_dir() / "caffeine.xyz"), {"nucleic": True}).sum() == 0


def test_free_nucleotides_are_not_nucleic(nucleic, tmp_path):
    # ATP and AMP are ligands (gemmi does not tabulate them as nucleic acids)
    path = tmp_path / "atp.pdb"
    path.write_text("HETATM    1  PA  ATP A 401       0.000   0.000   0.000  1.00 20.00           P\n"
                    "HETATM    2  PA  AMP A 402       5.000   0.000   0.000  1.00 20.00           P\nEND\n")
    molecule = read_molecule(path)
    assert select(molecule, {"nucleic": True}).sum() == 0 and select(molecule, {"ligand": True}).sum() == 2


def test_a_misspelt_nucleic_says_what_was_meant(nucleic):
    with pytest.raises(MolstyleError, match=r"unknown key 'nucleik' \(did you mean 'nucleic'\?\)"):
        select(nucleic, {"nucleik": True})
    text = '{"rules": [{"select": {"nucliec": true}, "representation": "cartoon"}]}'
    with pytest.raises(MolstyleError, match="nucleic"):
        load_style_text(text, "typo.json")


@pytest.mark.parametrize("style", builtin_names())
def test_every_builtin_draws_dna_and_rna_as_cartoon(nucleic, style):
    sheet = load_style(style)
    rep, mapping = sheet.representation, sheet.mapping
    styling = style_atoms(nucleic, rep, mapping.atom, mapping.connector, sheet.rules)
    assert styling.cartoon_residues(nucleic).sum() == 10              # both chains, PSU too
    assert not styling.spheres()[select(nucleic, {"nucleic": True})].any()
    mesh, _ = build_mesh(nucleic, styling, rep, 0)
    assert mesh.segments == 2 and len(mesh.triangles) > 0           # one piece per chain
