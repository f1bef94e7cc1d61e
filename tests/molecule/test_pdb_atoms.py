"""PDB and mmCIF atoms never vanish; coordinates are numbers; elements are guessed from names."""
import numpy as np
import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from tests.molecule.generate import (
    Atom, ligand_with_hydrogens_named_h, mmcif_text, pdb_text, record_count, water_box)


def read(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return read_molecule(path)


def both(tmp_path, atoms, conect=()):
    """The atoms read back from a PDB and from an mmCIF file."""
    pdb = pdb_text(atoms, conect)
    assert record_count(pdb) == len(atoms)
    return read(tmp_path, "t.pdb", pdb), read(tmp_path, "t.cif", mmcif_text(atoms))


def test_hydrogens_that_share_the_name_h_are_all_kept(tmp_path):
    atoms, conect = ligand_with_hydrogens_named_h()
    pdb, cif = both(tmp_path, atoms, conect)
    assert pdb.n_atoms == cif.n_atoms == 19
    assert pdb.element_counts() == {"C": 9, "H": 10}
    assert pdb.bond_source == "file+perceived" and pdb.n_bonds == 18
    assert pdb.warnings == []


def test_a_water_box_with_wrapped_residue_numbers_keeps_every_water(tmp_path):
    atoms = water_box(12000)
    pdb, cif = both(tmp_path, atoms)
    assert pdb.n_atoms == cif.n_atoms == 36000
    assert pdb.element_counts() == {"H": 24000, "O": 12000}
    assert pdb.n_bonds == 24000
    np.testing.assert_allclose(pdb.frames[0][-1], [atoms[-1].x, atoms[-1].y, atoms[-1].z], atol=1e-3)


def test_a_water_with_the_residue_number_of_the_amino_acid_before_it_is_kept(tmp_path):
    atoms = [Atom("N", "THR", 1, 0, 0, 0, "N", record="ATOM  "),
             Atom("CA", "THR", 1, 1.46, 0, 0, "C", record="ATOM  "),
             Atom("O", "HOH", 1, 9, 9, 9, "O")]
    pdb, cif = both(tmp_path, atoms)
    assert pdb.n_atoms == cif.n_atoms == 3
    assert pdb.residue_names.tolist() == ["THR", "THR", "HOH"]
    assert pdb.hetero.tolist() == [False, False, True]


def test_only_genuine_alternate_locations_are_dropped_keeping_the_first_letter(tmp_path):
    atoms = [Atom("N", "SER", 1, 0, 0, 0, "N"),
             Atom("CA", "SER", 1, 1.46, 0, 0, "C"),
             Atom("CB", "SER", 1, 2.0, 1.4, 0, "C", altloc="A"),
             Atom("CB", "SER", 1, 2.0, -1.4, 0, "C", altloc="B"),
             Atom("OG", "SER", 1, 3.4, 1.4, 0, "O", altloc="A"),
             Atom("OG", "SER", 1, 3.4, -1.4, 0, "O", altloc="B"),
             Atom("O", "HOH", 2, 8, 8, 8, "O", altloc="B"),   # only a B: its first letter
             Atom("O", "HOH", 2, 8, 8, 9, "O", altloc="C")]
    pdb, cif = both(tmp_path, atoms)
    assert pdb.n_atoms == cif.n_atoms == 5
    for molecule in (pdb, cif):
        assert molecule.atom_names.tolist() == ["N", "CA", "CB", "OG", "O"]
        assert molecule.frames[0][2].tolist() == pytest.approx([2.0, 1.4, 0])   # altloc A
        assert molecule.frames[0][4].tolist() == pytest.approx([8, 8, 8])       # B, its first


def test_alternate_locations_listed_b_first_keep_b(tmp_path):
    atoms = [Atom("C1", "LIG", 1, 0, 0, 0, "C", altloc="B"), Atom("C1", "LIG", 1, 0, 0, 5, "C", altloc="A")]
    pdb, _ = both(tmp_path, atoms)
    assert pdb.n_atoms == 1 and pdb.frames[0][0][2] == 0


COORDINATE_LINE = "ATOM      1  N   ALA A   1      11.104   6.134  -6.504  1.00  0.00           N"


@pytest.mark.parametrize("field, text, column, words", [
    (0, "  abc.de", 31, "x coordinate (columns 31-38) is 'abc.de', not a number"),
    (1, "  17.0x7", 39, "y coordinate (columns 39-46) is '17.0x7', not a number"),
    (2, "        ", 47, "z coordinate (columns 47-54) is blank"),
])
@pytest.mark.parametrize("width", [None, 80])   # ragged lines, or all padded to 80 (as wwPDB writes)
def test_a_coordinate_that_is_not_a_number_is_refused_at_its_line_and_column(
        tmp_path, field, text, column, words, width):
    start = 30 + 8 * field
    bad = COORDINATE_LINE[:start] + text + COORDINATE_LINE[start + 8:]
    lines = ["HEADER    TEST", COORDINATE_LINE, bad, "END"]
    path = tmp_path / "bad.pdb"
    path.write_text("".join(line.ljust(width or 0) + "\n" for line in lines))
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    assert str(caught.value) == f"{path}: line 3, column {column}: {words}"


def charmm_line(serial, name, residue, number, x, segment="PROT"):
    """A CHARMM/NAMD PDB line: names from column 13 as CHARMM writes them, no element columns."""
    return (f"ATOM  {serial:5d} {name:<4} {residue:<4}{number:5d}    {x:8.3f}{0:8.3f}{0:8.3f}"
            f"  1.00  0.00      {segment}")


CHARMM_ATOMS = [  # name, residue, the element the established guessers give
    ("N", "ALA", "N"), ("HT1", "ALA", "H"), ("HT2", "ALA", "H"), ("HN", "ALA", "H"), ("CA", "ALA", "C"),
    ("HB1", "ALA", "H"), ("HG12", "ILE", "H"), ("OT1", "ALA", "O"), ("CB", "ALA", "C"), ("1HB", "LEU", "H"),
    ("SOD", "SOD", "Na"), ("CLA", "CLA", "Cl"), ("CAL", "CAL", "Ca"), ("CA", "CAL", "Ca"), ("POT", "POT", "K"),
    ("MG", "MG", "Mg"), ("ZN", "ZN2", "Zn"), ("FE", "HEME", "Fe"), ("NA", "HEME", "N"), ("SD", "MET", "S"),
    ("OH2", "TIP3", "O"), ("H1", "TIP3", "H"), ("CL1", "LIG", "Cl"), ("P", "POPC", "P"),
]


def test_charmm_names_without_element_columns_get_their_elements_with_one_warning(tmp_path):
    text = "\n".join(charmm_line(k + 1, name, residue, k + 1, 3.0 * k)
                     for k, (name, residue, _) in enumerate(CHARMM_ATOMS)) + "\nEND\n"
    molecule = read(tmp_path, "charmm.pdb", text)
    assert molecule.elements.tolist() == [element for _, _, element in CHARMM_ATOMS]
    assert len(molecule.warnings) == 1
    assert molecule.warnings[0].startswith("no element columns: elements guessed from atom names (N -> N, HT1 -> H")
    assert "np." not in molecule.warnings[0]


def test_an_element_column_when_there_is_one_wins_over_the_name(tmp_path):
    atoms = [Atom("CA", "CA", 1, 0, 0, 0, "CA"), Atom("CA", "ALA", 2, 5, 0, 0, "C")]
    molecule = read(tmp_path, "t.pdb", pdb_text(atoms))
    assert molecule.elements.tolist() == ["Ca", "C"] and molecule.warnings == []


def test_a_name_with_no_element_to_guess_is_one_line_without_numpy_reprs(tmp_path):
    text = charmm_line(1, "N", "ALA", 1, 0.0) + "\n" + charmm_line(2, "1234", "UNK", 2, 2.0) + "\nEND\n"
    path = tmp_path / "odd.pdb"
    path.write_text(text)
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    assert str(caught.value) == (f"{path}: line 2: no element column and no element to guess "
                                 "from the atom name '1234'")


def test_an_unknown_element_column_is_named_plainly(tmp_path):
    path = tmp_path / "x.pdb"
    path.write_text(pdb_text([Atom("XX", "UNK", 1, 0, 0, 0, "XX")]))
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    assert str(caught.value) == f"{path}: unknown element for atom 'XX' (serial 1)"
