"""Attacks on the readers, as a careless or hostile user makes them.

Each class of attack stays covered: non-regular files, size bombs, quadratic
parsing, impossible atom densities, huge integers, random comment lines. The
risky ones run `molview info` in a child process under a timeout and a memory
cap (tests/molecule/sandbox.py), so a regression fails instead of hanging CI or
eating the machine's memory; every refusal is exit 2 and one line.
"""
import gzip
import json
import os
import re

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.molecule.bonds import MAX_ATOMS_PER_CELL
from molstyle.molecule.readers.common import MAX_FILE_BYTES, MAX_TEXT_BYTES
from tests.molecule.sandbox import assert_one_line_error, molview_info

HANG = 60        # seconds: far more than any of these needs, far less than a hang
QUICK = 15       # seconds for a 1 MB parse (hours with a quadratic regex)


# --- Files that are not files ------------------------------------------------

def test_a_fifo_is_refused_at_once_not_waited_on(tmp_path):
    fifo = tmp_path / "molecule.xyz"
    os.mkfifo(fifo)
    assert_one_line_error(molview_info(fifo, HANG), fifo, "is a FIFO (named pipe), not a molecule file")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom", "/dev/null"])
def test_devices_are_refused_before_reading(device):
    assert_one_line_error(molview_info(device, HANG), device, "is a character device, not a molecule file")


def test_a_directory_named_like_a_molecule(tmp_path):
    folder = tmp_path / "x.pdb"
    folder.mkdir()
    assert_one_line_error(molview_info(folder, HANG), folder, "is a directory")


# --- Size bombs -------------------------------------------------------------------

def gzip_bomb(path, decompressed: int):
    """A gzip file holding `decompressed` bytes of zeros: one 16 MiB member, repeated (gzip reads them all)."""
    member = 16 << 20
    one = gzip.compress(b"\0" * member, compresslevel=9)
    path.write_bytes(one * -(-decompressed // member))
    return path


def test_a_gzip_bomb_stops_at_the_decompressed_cap(tmp_path):
    bomb = gzip_bomb(tmp_path / "bomb.xyz.gz", 3 << 30)   # 3 GiB in about 3 MB
    assert bomb.stat().st_size < 8 << 20
    result = molview_info(bomb, HANG)
    assert_one_line_error(result, bomb, f"holds more than {MAX_TEXT_BYTES >> 20} MiB once gunzipped")


def test_a_gzip_file_just_under_a_lowered_cap_reads_and_just_over_is_refused(tmp_path):
    text = b"1\n" + b"c" * 4000 + b"\nO 0 0 0\n"
    path = tmp_path / "small.xyz.gz"
    path.write_bytes(gzip.compress(text))
    lower = f"import molstyle.molecule.readers.common as c; c.MAX_TEXT_BYTES = {len(text)}"
    assert molview_info(path, HANG, setup=lower).returncode == 0
    lower = f"import molstyle.molecule.readers.common as c; c.MAX_TEXT_BYTES = {len(text) - 1}"
    assert_one_line_error(molview_info(path, HANG, setup=lower), path, "once gunzipped")


def test_a_file_over_the_raw_cap_is_refused_without_reading_it(tmp_path):
    huge = tmp_path / "huge.xyz"
    with open(huge, "wb") as stream:      # sparse: no disk used
        stream.truncate(MAX_FILE_BYTES + 1)
    # 768 MiB of address space: the interpreter fits, the file's 512 MiB would not.
    result = molview_info(huge, HANG, memory=768 << 20)
    assert_one_line_error(result, huge, f"larger than {MAX_FILE_BYTES >> 20} MiB")


# --- Quadratic parsing ------------------------------------------------------------

@pytest.mark.parametrize("comment", [
    "a" * (1 << 20),                      # one 1 MB word: the old regex backtracked over it
    "k" * 500 + " " * (1 << 20) + "x",    # a key, a megabyte of spaces
    'a="x ' * 200_000,                    # 200,000 unclosed quotes
])
def test_a_megabyte_comment_line_parses_in_linear_time(tmp_path, comment):
    path = tmp_path / "long.extxyz"
    path.write_text(f"1\n{comment}\nO 0 0 0\n")
    result = molview_info(path, QUICK)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["atoms"] == 1


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(comment=st.text(alphabet="ab_1=\"' \t:", max_size=300))
def test_any_comment_line_reads_or_is_one_clear_error(tmp_path, comment):
    path = tmp_path / "c.extxyz"
    path.write_text(f"2\n{comment}\nO 0 0 0\nH 0.96 0 0\n", encoding="utf-8")
    try:
        molecule = read_molecule(path)
    except MolstyleError as error:
        assert "\n" not in str(error) and str(error).startswith(f"{path}: line 2: ")
    else:
        assert molecule.n_atoms == 2


# --- Impossible densities ---------------------------------------------------------

def crowd(path, atoms: int, spread: float):
    """An XYZ file of `atoms` carbons within a cube of side `spread` Å (0: all at one point)."""
    lines = [f"C {spread * (k % 97) / 97:.4f} {spread * (k % 89) / 89:.4f} {spread * (k % 83) / 83:.4f}"
             for k in range(atoms)]
    path.write_text(f"{atoms}\ncrowd\n" + "\n".join(lines) + "\n")
    return path


@pytest.mark.parametrize("atoms, spread", [(20_000, 0.5), (50_000, 0.0)])
def test_atoms_packed_denser_than_matter_read_in_bounded_time_and_memory(tmp_path, atoms, spread):
    # Today's bonds of 20,000 atoms in 0.5 Å took 6 GB and 78 s; 50,000 at a point raised MemoryError.
    path = crowd(tmp_path / "crowd.xyz", atoms, spread)
    result = molview_info(path, HANG)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads(result.stdout)
    assert (summary["atoms"], summary["bonds"]) == (atoms, 0)
    assert summary["warnings"] == [f"{atoms} atoms sit more than {MAX_ATOMS_PER_CELL} to a 2 Å cube, "
                                   "denser than any matter: no bonds perceived for them"]


# --- Huge integers (int() refuses more than 4300 digits) -----------------------------

HUGE = "9" * 5000
SDF_HEAD = "name\n  prog\n\n"
V3000 = (SDF_HEAD + "  0  0  0     0  0            999 V3000\nM  V30 BEGIN CTAB\n"
         "M  V30 COUNTS {atoms} {bonds} 0 0 0\nM  V30 BEGIN ATOM\nM  V30 1 O 0 0 0 0\nM  V30 2 H 0.96 0 0 0\n"
         "M  V30 END ATOM\nM  V30 BEGIN BOND\nM  V30 1 {kind} 1 2\nM  V30 END BOND\nM  V30 END CTAB\nM  END\n")

HUGE_INTEGERS = {
    "xyz atom count": ("a.xyz", f"{HUGE}\nc\nO 0 0 0\n", 1, "atoms: 99999999999999999999... (5000 digits) is too large"),
    "xyz Properties width": ("a.extxyz", f"1\nProperties=species:S:{HUGE}:pos:R:3\nO 0 0 0\n", 2,
                             "bad Properties= entry species:S:99999"),
    "v3000 COUNTS": ("a.sdf", V3000.format(atoms=HUGE, bonds=1, kind=1), 6, "(5000 digits) is too large"),
    "v3000 bond": ("a.sdf", V3000.format(atoms=2, bonds=1, kind=HUGE), 12, "(5000 digits) is too large"),
    "xyz element number": ("a.xyz", f"1\nc\n{HUGE} 0 0 0\n", 3, "unknown element '99999999999"),
    "xyz count with 5000 leading zeros": ("a.xyz", "0" * 5000 + "1\nc\nO 0 0 0\n", None, "O"),
    "v3000 atom index": ("a.sdf", V3000.format(atoms=2, bonds=1, kind=1).replace("V30 1 O", f"V30 {HUGE} O"),
                         8, "bad V3000 atom line"),
}


@pytest.mark.parametrize("case", sorted(HUGE_INTEGERS))
def test_integers_longer_than_python_converts_are_one_line_errors(tmp_path, case):
    name, text, line, words = HUGE_INTEGERS[case]
    path = tmp_path / name
    path.write_text(text)
    if line is None:   # a number int() would refuse, that is in fact small: it reads
        assert read_molecule(path).elements.tolist() == [words]
        return
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: line {line}: ") and words in message
    assert len(message) < 300   # the number is not echoed whole


def test_a_huge_charge_code_in_a_space_separated_v2000_atom_line_is_no_charge(tmp_path):
    path = tmp_path / "a.sdf"
    path.write_text(SDF_HEAD + "  1  0  0  0  0  0            999 V2000\n"
                    f"0.0 0.0 0.0 O 0 {HUGE}\nM  END\n")
    molecule = read_molecule(path)
    assert molecule.elements.tolist() == ["O"] and molecule.charges.tolist() == [0]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(digits=st.integers(1, 12_000), where=st.sampled_from(["atoms", "bonds", "kind"]))
def test_any_length_of_number_in_a_v3000_record_reads_or_is_one_clear_error(tmp_path, digits, where):
    values = {"atoms": 2, "bonds": 1, "kind": 1, where: "7" * digits}
    path = tmp_path / "n.sdf"
    path.write_text(V3000.format(**values))
    try:
        read_molecule(path)
    except MolstyleError as error:
        assert "\n" not in str(error) and str(error).startswith(f"{path}: line ")


# --- PDB coordinates: a number, or refused at its column (never silently misread) ----------

PDB_LINE = "ATOM      1  N   ALA A   1      11.104   6.134  -6.504  1.00  0.00           N\n"


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(field=st.text(alphabet="0123456789.-+eE x_", min_size=8, max_size=8)
       | st.sampled_from(["     nan", "     inf", "     1_0", " -1.5e+2", "1.0e+99 ", " 1.5    "]))
def test_a_pdb_coordinate_field_is_its_number_or_an_error_at_its_column(tmp_path, field):
    path = tmp_path / "f.pdb"
    path.write_text(PDB_LINE[:38] + field + PDB_LINE[46:])
    try:   # a decimal number; float() alone would also take '1_0', 'nan' and 'inf'
        expected = float(field) if re.fullmatch(r" *[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)? *", field) else None
    except ValueError:
        expected = None
    try:
        molecule = read_molecule(path)
    except MolstyleError as error:
        assert "\n" not in str(error)
        if expected is not None:   # a number, but beyond any molecule
            assert not abs(expected) <= 1e5 and "impossible coordinate" in str(error), str(error)
        else:
            assert str(error).startswith(f"{path}: line 1, column 39: y coordinate (columns 39-46) is ")
    else:
        assert expected is not None
        assert float(molecule.frames[0][0][1]) == pytest.approx(expected, rel=1e-6, abs=1e-6)
