import json
from pathlib import Path

import numpy as np
import pytest

from molstyle.molecule import elements
from molstyle.molecule.elements import (
    atomic_number, covalent_radii, element_colors, normalize_symbol, symbol, vdw_radii)

ALL = np.arange(1, 119)


def test_every_element_1_to_118_round_trips_through_its_symbol():
    symbols = [symbol(z) for z in ALL]
    assert len(set(symbols)) == 118
    assert [atomic_number(s) for s in symbols] == ALL.tolist()
    assert symbol(1) == "H" and symbol(26) == "Fe" and symbol(118) == "Og"


@pytest.mark.parametrize("text, number", [
    ("Fe", 26), ("FE", 26), ("fe", 26), (" C ", 6), ("cl", 17), ("D", 1), ("Xx", 0), ("", 0), ("Q", 0),
])
def test_atomic_number_ignores_case_and_is_0_for_unknown(text, number):
    assert atomic_number(text) == number


def test_normalize_symbol():
    assert normalize_symbol("FE") == "Fe"
    assert normalize_symbol(" c ") == "C"
    assert normalize_symbol("og") == "Og"


def test_out_of_range_numbers_are_unknown():
    assert symbol(0) == "X" and symbol(120) == "X" and symbol(-3) == "X"
    np.testing.assert_array_equal(element_colors([0, 500]), element_colors([0, 0]))


def test_the_dummy_atom_is_a_small_neutral_grey_row_of_the_tables():
    assert elements.DUMMY == elements.MAX_NUMBER + 1
    assert symbol(elements.DUMMY) == "Du" and atomic_number("du") == elements.DUMMY
    r, g, b = (int(c) for c in element_colors([elements.DUMMY])[0])
    assert r == g == b and 128 <= r <= 224 and (r, g, b) != tuple(element_colors([6])[0])
    assert covalent_radii([elements.DUMMY])[0] < covalent_radii([1])[0]
    assert vdw_radii([elements.DUMMY])[0] < vdw_radii([1])[0]


def test_arrays_have_the_promised_shapes_and_types():
    colors, cov, vdw = element_colors(ALL), covalent_radii(ALL), vdw_radii(ALL)
    assert colors.shape == (118, 3) and colors.dtype == np.uint8
    assert cov.shape == (118,) and cov.dtype == np.float32
    assert vdw.shape == (118,) and vdw.dtype == np.float32
    assert (cov > 0).all() and (vdw > 0).all()
    assert (vdw > cov).all()  # a space-filling sphere always hides the ball


@pytest.mark.parametrize("z, color", [(1, (255, 255, 255)), (6, (144, 144, 144)),
                                      (7, (48, 80, 248)), (8, (255, 13, 13)), (26, (224, 102, 51))])
def test_jmol_colours(z, color):
    assert tuple(element_colors([z])[0]) == color


def test_cordero_and_alvarez_values():
    np.testing.assert_allclose(covalent_radii([1, 6, 7, 8, 16, 26]), [0.31, 0.76, 0.71, 0.66, 1.05, 1.32])
    np.testing.assert_allclose(vdw_radii([1, 6, 8]), [1.20, 1.77, 1.50])


def test_missing_radii_come_from_the_group_above_or_the_series():
    cs, fr, rn, og, cm, bk, nd, pm = 55, 87, 86, 118, 96, 97, 60, 61
    assert vdw_radii([fr])[0] == vdw_radii([cs])[0]
    assert covalent_radii([og])[0] == covalent_radii([rn])[0]
    assert covalent_radii([bk])[0] == covalent_radii([cm])[0]
    assert vdw_radii([pm])[0] == vdw_radii([nd])[0]


def test_data_file_cites_its_sources_and_marks_fallbacks():
    data = json.loads(Path(elements.__file__).with_name("elements.json").read_text())
    assert {"color", "covalent_radius", "vdw_radius"} <= data["sources"].keys()
    assert "Cordero" in data["sources"]["covalent_radius"]
    assert "Alvarez" in data["sources"]["vdw_radius"]
    by_number = {row["number"]: row for row in data["elements"]}
    assert "covalent_radius" in by_number[118]["fallback"]
    assert by_number[6]["fallback"] == []
