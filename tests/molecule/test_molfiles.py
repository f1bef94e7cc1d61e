"""Molfile pseudo-atoms read as dummy atoms; 'M  CHG' lines must hold what they announce."""
import json

import numpy as np
import pytest

from molstyle.cli.main import main
from molstyle.errors import MolstyleError
from molstyle.molecule import elements, read_molecule
from molstyle.render.instances import atom_colors, atom_radii
from molstyle.style.model import Representation

HEAD = "pseudo\n  test\n\n"
PSEUDO = ["R", "R#", "A", "Q", "*", "Du", "X", "Lp", "R1"]


def v2000(symbols, properties=""):
    atoms = "".join(f"{1.5 * k:10.4f}{0:10.4f}{0:10.4f} {s:<3} 0  0  0  0  0  0  0  0  0  0  0  0\n"
                    for k, s in enumerate(symbols))
    bonds = "".join(f"{k + 1:3d}{k + 2:3d}  1  0\n" for k in range(len(symbols) - 1))
    return (HEAD + f"{len(symbols):3d}{len(symbols) - 1:3d}  0  0  0  0  0  0  0  0999 V2000\n"
            + atoms + bonds + properties + "M  END\n")


def v3000(symbols):
    atoms = "".join(f"M  V30 {k + 1} {s} {1.5 * k:.4f} 0 0 0\n" for k, s in enumerate(symbols))
    bonds = "".join(f"M  V30 {k + 1} 1 {k + 1} {k + 2}\n" for k in range(len(symbols) - 1))
    return (HEAD + "  0  0  0     0  0            999 V3000\nM  V30 BEGIN CTAB\n"
            f"M  V30 COUNTS {len(symbols)} {len(symbols) - 1} 0 0 0\nM  V30 BEGIN ATOM\n{atoms}"
            f"M  V30 END ATOM\nM  V30 BEGIN BOND\n{bonds}M  V30 END BOND\nM  V30 END CTAB\nM  END\n")


@pytest.mark.parametrize("write", [v2000, v3000])
def test_pseudo_atoms_are_dummy_atoms_with_their_bonds(tmp_path, write):
    path = tmp_path / "p.mol"
    path.write_text(write(["C"] + PSEUDO))
    molecule = read_molecule(path)
    assert molecule.elements.tolist() == ["C"] + ["Du"] * len(PSEUDO)
    assert molecule.numbers.tolist() == [6] + [elements.DUMMY] * len(PSEUDO)
    assert molecule.n_bonds == len(PSEUDO) and molecule.bond_source == "file"
    assert molecule.warnings == ["9 pseudo-atoms (*, A, Du, Lp, Q, R, R#, R1, X) read as dummy atoms (Du)"]


def test_dummy_atoms_are_drawn_small_and_grey_from_the_element_tables(tmp_path):
    path = tmp_path / "p.mol"
    path.write_text(v2000(["C", "R#"]))
    molecule = read_molecule(path)
    radii = atom_radii(molecule, Representation())
    colors = atom_colors(molecule, Representation())
    assert radii[1] < radii[0]
    assert colors[1][0] == colors[1][1] == colors[1][2] and not np.allclose(colors[1], colors[0])


def test_info_lists_the_dummy_atoms(tmp_path, capsys):
    path = tmp_path / "p.sdf"
    path.write_text(v3000(["C", "*", "R#"]))
    assert main(["info", "--json", str(path)]) == 0
    out, err = capsys.readouterr()
    assert json.loads(out)["elements"] == {"C": 1, "Du": 2}
    assert err == "molview: warning: 2 pseudo-atoms (*, R#) read as dummy atoms (Du)\n"


def test_an_unknown_symbol_that_is_no_pseudo_atom_is_still_refused(tmp_path):
    path = tmp_path / "p.mol"
    path.write_text(v2000(["C", "Zz"]))
    with pytest.raises(MolstyleError, match=r"line 6: unknown element 'Zz'"):
        read_molecule(path)


@pytest.mark.parametrize("line, words", [
    ("M  CHG  2   1   1   2", "found 1.5 pairs"),          # the second pair lacks its charge
    ("M  CHG  2   1   1", "found 1 pairs"),                # announces 2, holds 1
    ("M  CHG  1   1", "found 0.5 pairs"),
    ("M  CHG  1   1  x1", "found 1 pairs"),
    ("M  CHG  0", "found 0 pairs"),
    ("M  CHG  1   9   1", "an atom outside 1-2"),
])
def test_a_charge_line_with_a_missing_or_bad_pair_is_refused_at_its_line(tmp_path, line, words):
    path = tmp_path / "c.mol"
    path.write_text(v2000(["N", "O"], line + "\n"))
    with pytest.raises(MolstyleError) as caught:
        read_molecule(path)
    assert str(caught.value).startswith(f"{path}: line 8: bad charge line {line.strip()!r}")
    assert words in str(caught.value)


def test_a_complete_charge_line_sets_the_charges(tmp_path):
    path = tmp_path / "c.mol"
    path.write_text(v2000(["N", "O"], "M  CHG  2   1   1   2  -1\n"))
    assert read_molecule(path).charges.tolist() == [1, -1]
