"""Bad input ends in one MolstyleError naming the file (and line): never anything else."""
import gzip
import re

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule

CAFFEINE_XYZ_HEAD = "24\ncaffeine\nO 0.47 2.5688 0.0006\n"
SDF_HEADER = "name\n  prog\n\n"

# name: (file name, content, words the message must contain, line number or None)
BAD_FILES = {
    "empty": ("a.xyz", b"", "empty", None),
    "blank": ("a.pdb", b"  \n\n \n", "empty", None),
    "xyz truncated": ("a.xyz", CAFFEINE_XYZ_HEAD.encode(), "ends after 1 of the 24 atoms", None),
    "xyz count too small": ("a.xyz", b"1\nc\nH 0 0 0\nH 0.7 0 0\n", "more atom lines than the 1", 4),
    "xyz count not a number": ("a.xyz", b"three\nc\nH 0 0 0\n", "expected the number of atoms", 1),
    "xyz garbage in the middle": ("a.xyz", b"3\nc\nO 0 0 0\nH 0.9 zz 0\nH 0 0.9 0\n",
                                  "bad coordinate", 4),
    "xyz short atom line": ("a.xyz", b"2\nc\nO 0 0 0\nH 0.9\n", "expected an atom line", 4),
    "xyz unknown element": ("a.xyz", b"2\nc\nO 0 0 0\nQq 0.9 0 0\n", "unknown element 'Qq'", 4),
    "xyz nan": ("a.xyz", b"2\nc\nO 0 0 0\nH nan 0 0\n", "impossible coordinate", 4),
    "xyz huge": ("a.xyz", b"2\nc\nO 0 0 0\nH 1e300 0 0\n", "impossible coordinate", 4),
    "pdb huge": ("a.pdb", b"HETATM    1  O   HOH A   1    1.0e+99   6.134  -6.504  1.00  0.00           O\n",
                 "atom 1: impossible coordinate", None),
    "xyz bad lattice": ("a.extxyz", b'1\nLattice="1 2 3"\nO 0 0 0\n', "Lattice= needs 9 numbers", 2),
    "not utf-8": ("a.xyz", b"1\ncomment\n\xff\xfe 0 0 0\n", "not UTF-8", 3),
    "binary": ("a.sdf", b"\x00\x01\x02binary\x00", "binary", 1),
    "corrupt gzip": ("a.xyz.gz", gzip.compress(b"1\nc\nO 0 0 0\n")[:-12], "gzip", None),
    "sdf truncated": ("a.sdf", (SDF_HEADER + "  3  2  0  0  0  0            999 V2000\n"
                                "    0.0000    0.0000    0.0000 O   0  0\n").encode(),
                      "ends inside the atom or bond block", None),
    "sdf no counts line": ("a.mol", b"only\ntwo lines\n", "no counts line", None),
    "sdf bad bond": ("a.sdf", (SDF_HEADER + "  2  1  0  0  0  0            999 V2000\n"
                               "    0.0000    0.0000    0.0000 O   0  0\n"
                               "    0.9000    0.0000    0.0000 H   0  0\n"
                               "  1  7  1  0\nM  END\n").encode(), "bond between atoms 1 and 7", 7),
    "sdf unknown element": ("a.sdf", (SDF_HEADER + "  1  0  0  0  0  0            999 V2000\n"
                                      "    0.0000    0.0000    0.0000 Zz  0  0\nM  END\n").encode(),
                            "unknown element 'Zz'", 5),
    "v3000 short": ("a.sdf", (SDF_HEADER + "  0  0  0     0  0            999 V3000\n"
                              "M  V30 BEGIN CTAB\nM  V30 COUNTS 2 0 0 0 0\nM  V30 BEGIN ATOM\n"
                              "M  V30 1 O 0 0 0 0\n").encode(), "COUNTS announces 2 atoms", None),
    "pdb without atoms": ("a.pdb", b"HEADER    nothing here\nREMARK   1 none\nEND\n", "no atoms", None),
    "pdb garbage record": ("a.pdb", b"ATOM      1  N   ALA A   1      11.104   6.1\n", "too short", 1),
    "pdb unknown element": ("a.pdb", b"ATOM      1  XX  UNK A   1      11.104   6.134  -6.504  "
                                     b"1.00  0.00          XX\n", "unknown element", None),
    "cif without atoms": ("a.cif", b"data_x\n_cell_length_a 5\n", "no atom coordinates", None),
    "cif syntax": ("a.cif", b"data_x\nloop_\n_atom_site.Cartn_x\n'unterminated\n", "", None),
    "unknown format": ("a.dat", b"hello world\nthis is not a molecule\n", "unknown molecule format", None),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_file_is_one_line_naming_file_and_line(tmp_path, case):
    name, content, words, line = BAD_FILES[case]
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    message = str(caught.value)
    assert "\n" not in message
    assert message.startswith(str(path) + ": ")
    assert words in message
    if line is not None:
        assert re.search(rf": line {line}(, column \d+)?: ", message)


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(MolstyleError, match="no such file"):
        read_molecule(tmp_path / "nothing.xyz")
    with pytest.raises(MolstyleError, match="is a directory"):
        read_molecule(tmp_path)


def test_bad_frame_policy():
    with pytest.raises(MolstyleError, match="frame policy"):
        read_molecule("any.xyz", frame_policy="some")


EXTENSIONS = [".xyz", ".extxyz", ".pdb", ".cif", ".sdf", ".mol", ".xyz.gz", ".dat"]
FUZZ = settings(max_examples=80, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def load_or_molstyle_error(path):
    """Reading may succeed or raise MolstyleError; anything else fails the test."""
    try:
        molecule = read_molecule(path)
    except MolstyleError as error:
        assert "\n" not in str(error) and str(path) in str(error)
        return None
    assert molecule.n_atoms > 0 and molecule.frames.shape[1] == molecule.n_atoms
    return molecule


@FUZZ
@given(data=st.binary(max_size=400), extension=st.sampled_from(EXTENSIONS))
def test_random_bytes_never_raise_anything_else(tmp_path, data, extension):
    path = tmp_path / ("random" + extension)
    path.write_bytes(data)
    load_or_molstyle_error(path)


SEEDS = ["water.xyz", "caffeine.sdf", "anthracene.sdf", "nacl_rocksalt_3x3x3.extxyz", "1crn.pdb"]


@st.composite
def mutations(draw, content: bytes):
    """Real file bytes, cut, spliced, overwritten, or with lines repeated or dropped."""
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, max(len(content) - 1, 0)))
        kind = draw(st.sampled_from(["truncate", "delete", "insert", "replace", "dup line", "drop line"]))
        if kind == "truncate":
            content = content[:at]
        elif kind == "delete":
            content = content[:at] + content[at + draw(st.integers(1, 40)):]
        elif kind == "insert":
            content = content[:at] + draw(st.binary(min_size=1, max_size=12)) + content[at:]
        elif kind == "replace":
            content = content[:at] + draw(st.sampled_from(
                [b"-", b"9", b"\n", b" ", b"e99", b"nan", b"$$$$\n", b"M  END\n", b"MODEL\n", b"Xx"])) + content[at + 1:]
        else:
            lines = content.splitlines(keepends=True)
            if lines:
                k = draw(st.integers(0, len(lines) - 1))
                lines[k:k + 1] = [lines[k]] * (2 if kind == "dup line" else 0)
                content = b"".join(lines)
    return content


@FUZZ
@given(data=st.data(), seed=st.sampled_from(SEEDS), extension=st.sampled_from(EXTENSIONS))
def test_mutated_real_files_never_raise_anything_else(bundled, tmp_path, data, seed, extension):
    content = data.draw(mutations((bundled / seed).read_bytes()))
    path = tmp_path / ("mutated" + extension)
    path.write_bytes(gzip.compress(content) if extension.endswith(".gz") else content)
    load_or_molstyle_error(path)


@FUZZ
@given(data=st.data())
def test_mutated_cif_never_raises_anything_else(shared, tmp_path, data):
    content = data.draw(mutations((shared / "nacl_rocksalt_3x3x3.cif").read_bytes()))
    path = tmp_path / "mutated.cif"
    path.write_bytes(content)
    load_or_molstyle_error(path)
