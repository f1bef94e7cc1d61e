"""Text encodings, unit cells and atom counts: read what is sound, name what is wrong."""
import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.molecule.readers.common import MAX_ATOMS

WATER = "3\nwater\nO 0 0 0\nH 0.96 0 0\nH -0.24 0.93 0\n"


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-le", "utf-16-be", "utf-8-sig"])
def test_utf16_and_utf8_with_a_byte_order_mark_are_read(tmp_path, encoding):
    path = tmp_path / "w.xyz"
    path.write_bytes(WATER.encode(encoding))
    molecule = read_molecule(path)
    assert molecule.elements.tolist() == ["O", "H", "H"] and molecule.n_bonds == 2


def test_a_utf16_pdb_without_extension_hints_is_sniffed(tmp_path, shared):
    path = tmp_path / "crambin.txt"
    path.write_bytes((shared / "1crn.pdb").read_text().encode("utf-16"))
    assert read_molecule(path).n_atoms == 327


def test_broken_utf16_is_named_as_utf16(tmp_path):
    path = tmp_path / "w.xyz"
    path.write_bytes(WATER.encode("utf-16") + b"\x00\xd8")   # a lone surrogate at the end
    with pytest.raises(MolstyleError, match=r"w\.xyz: not valid UTF-16 text"):
        read_molecule(path)


def test_binary_data_is_still_binary(tmp_path):
    path = tmp_path / "b.xyz"
    path.write_bytes(b"3\n\x00\x01\x02\x03garbage\x00")
    with pytest.raises(MolstyleError, match="binary data"):
        read_molecule(path)


CELL = """data_x
_cell_length_a 5.64
_cell_length_b 5.64
_cell_length_c 5.64
_cell_angle_alpha 90
_cell_angle_beta 90
_cell_angle_gamma 90
loop_
_atom_site_label
_atom_site_type_symbol
_atom_site_fract_x
_atom_site_fract_y
_atom_site_fract_z
Na1 Na 0 0 0
Cl1 Cl 0.5 0.5 0.5
"""


@pytest.mark.parametrize("tag, value, line, words", [
    ("_cell_length_a", "0", 2, "_cell_length_a is 0: a cell length must be a number of at least 0.5 Å"),
    ("_cell_length_b", "-5.64", 3, "_cell_length_b is -5.64: a cell length must be a number of at least 0.5 Å"),
    ("_cell_length_c", "1e-300", 4, "_cell_length_c is 1e-300: a cell length must be"),
    ("_cell_angle_beta", "0", 6, "_cell_angle_beta is 0: a cell angle must lie between 0 and 180 degrees"),
    ("_cell_angle_gamma", "180", 7, "_cell_angle_gamma is 180: a cell angle must lie between 0 and 180"),
])
def test_impossible_cell_lengths_and_angles_are_refused_at_their_line(tmp_path, tag, value, line, words):
    path = tmp_path / "c.cif"
    text = CELL.replace(f"{tag} {'90' if 'angle' in tag else '5.64'}", f"{tag} {value}", 1)
    path.write_text(text)
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    message = str(caught.value)
    assert words in message
    if line:
        assert message.startswith(f"{path}: line {line}: ")


def test_angles_that_close_no_cell_say_so(tmp_path):
    path = tmp_path / "c.cif"
    path.write_text(CELL.replace("alpha 90", "alpha 120").replace("beta 90", "beta 120")
                    .replace("gamma 90", "gamma 120"))
    with pytest.raises(MolstyleError, match=r"cell angles 120, 120, 120 form no cell"):
        read_molecule(path)


def test_a_sound_cell_still_reads(tmp_path):
    path = tmp_path / "c.cif"
    path.write_text(CELL)
    molecule = read_molecule(path)
    assert molecule.format == "cif" and molecule.cell[0][0] == pytest.approx(5.64)


def test_more_atoms_than_the_limit_are_refused_before_reading_them(tmp_path):
    path = tmp_path / "many.xyz"
    path.write_text(f"{MAX_ATOMS + 1}\nc\nO 0 0 0\n")
    with pytest.raises(MolstyleError, match=rf"line 1: {MAX_ATOMS + 1} atoms: more than {MAX_ATOMS}"):
        read_molecule(path)
