"""Stylesheets written to hurt: deep nesting, huge selections, `extends` reaching out,
odd text. Each must end in one clear StylesheetError (or load), quickly, in bounded
memory; the costly ones run in their own process under a timeout and a memory cap."""
import json
import os
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from molstyle.errors import MolstyleError
from molstyle.molecule.selection import _ranges, select
from molstyle.style.document import MAX_DEPTH, MAX_VALUES
from molstyle.style.loader import load_style, load_style_text, style_files
from molstyle.style.problems import StylesheetError
from molstyle.style.rules import MAX_TERMS
from molstyle.window.watcher import FileWatcher
from tests.capped import GiB, molview, one_clean_line, run
from tests.conftest import REPO

SETTINGS = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def refused(text, source="t.json") -> str:
    with pytest.raises(StylesheetError) as caught:
        load_style_text(text, source=source)
    message = str(caught.value)
    assert "\n" not in message
    message.encode("utf-8")   # printable as it is
    return message


# -- nesting (point 16) --------------------------------------------------------------------

@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 330, 999, 1000, 100_000])
@pytest.mark.parametrize("open_, close, inner", [("[", "]", ""), ('{"a":', "}", "1")])
def test_any_depth_is_one_message_at_its_place(depth, open_, close, inner):
    message = refused(open_ * depth + inner + close * depth)
    column = MAX_DEPTH * len(open_) + 1
    assert message == f"t.json:1:{column}: nested deeper than {MAX_DEPTH} levels"


def test_deep_nesting_inside_a_section():
    text = '{"rules": [{"select": ' + '{"not": ' * 500 + "{}" + "}" * 500 + "}]}"
    assert refused(text).endswith(f"nested deeper than {MAX_DEPTH} levels")


def test_validate_and_render_report_deep_nesting_in_a_real_process(tmp_path):
    sheet = tmp_path / "deep.json"
    sheet.write_text("[" * 100_000 + "]" * 100_000)
    water = REPO / "molecules" / "water.xyz"
    for args in (["validate", sheet], ["render", "--style", sheet, "-o", tmp_path / "x.png", water]):
        err = one_clean_line(molview(*args, timeout=60, memory=2 * GiB))
        assert f"nested deeper than {MAX_DEPTH} levels" in err


# -- cost (point 10) -------------------------------------------------------------------------

WORST = textwrap.dedent("""
    import json, sys
    from molstyle.molecule import read_molecule
    from molstyle.molecule.selection import select
    from molstyle.style.loader import load_style_text
    from molstyle.style.problems import StylesheetError

    # the issue's attack: 1 MiB of single index values, about 500k of them
    key = '{"index":[' + ",".join(["1"] * 4096) + "]}"
    rules = ['{"select":{"any":[' + ",".join([key] * 64) + "]}}"] * 2
    text = '{"rules":[' + ",".join(rules) + "]}"
    text = text[:text.rindex('{"index"', 0, 1 << 20) - 1] + "]}}]}"
    assert len(text) <= 1 << 20 and text.count(",") > 500_000, len(text)
    for _ in range(5):   # a window reloads on every save
        try:
            load_style_text(text)
            print("loaded")
        except StylesheetError as error:
            print(error)
    # the costliest stylesheet still legal: every value a selection value, in 64 rules
    per_rule = (MAX - 200) // 64
    rule = {"select": {"any": [{"index": list(range(per_rule // 4))}, {"residue_number": [[1, 9], 5] * (per_rule // 12)},
                               {"residue": ["HOH", "ALA"] * (per_rule // 8)}]}, "visible": True}
    style = load_style_text(json.dumps({"rules": [rule] * 64}))
    molecule = read_molecule(sys.argv[1])
    for _ in range(3):
        masks = [select(molecule, r.select) for r in style.rules]
    print("legal worst case:", len(style.rules), "rules,", int(masks[0].sum()), "atoms selected")
""")


def test_a_megabyte_of_selection_values_is_refused_and_the_legal_worst_is_quick(tmp_path):
    script = WORST.replace("MAX", str(MAX_VALUES))
    result = run(["-c", script, "molecules/9bhh.cif.gz"], timeout=60, memory=4 * GiB)
    out = result.stdout.decode()
    assert result.returncode == 0, result.stderr.decode()[-2000:]
    assert out.count(f"more than {MAX_VALUES} values") == 5 and "loaded" not in out
    assert "legal worst case: 64 rules," in out


def test_the_value_budget_covers_the_whole_extends_chain(write):
    third = MAX_VALUES // 3 + 10
    write("c.json", {"description": "c", "rules": [{"select": {"index": list(range(third))}}]})
    write("b.json", {"extends": "c.json", "rules": [{"select": {"index": list(range(third))}}]})
    top = write("a.json", {"extends": "b.json", "rules": [{"select": {"index": list(range(third))}}]})
    with pytest.raises(StylesheetError, match=f"hold more than {MAX_VALUES} values together"):
        load_style(top)


@SETTINGS
@given(st.lists(st.one_of(st.integers(-5, 60), st.tuples(st.integers(-5, 60), st.integers(-5, 60)).map(list)),
                max_size=30),
       st.lists(st.integers(-10, 70), min_size=1, max_size=50))
def test_ranges_select_what_one_pass_per_value_selects(spec, values):
    values = np.array(values)
    naive = np.zeros(len(values), bool)
    for item in spec:
        first, last = (item, item) if isinstance(item, int) else item
        naive |= (values >= first) & (values <= last)
    np.testing.assert_array_equal(_ranges(values, spec), naive)


def test_selections_in_all_the_rules_are_bounded():
    rules = [{"select": {"any": [{"water": True}] * 40}} for _ in range(7)]
    message = refused(json.dumps({"rules": rules}))
    assert message.endswith(f"rules: the rules' selections hold 574 selections and keys, at most {MAX_TERMS} "
                            "are allowed (each is one pass over every atom)")


@pytest.fixture(scope="module")
def numbered():
    from tests.scenes import molecule
    n = 40
    mol = molecule(["C"] * n, [[i, 0, 0] for i in range(n)], [])
    mol.residue_numbers = np.array([i // 3 - 2 for i in range(n)], np.int32)
    return mol


@SETTINGS
@given(st.sampled_from(["index", "residue_number"]),
       st.lists(st.one_of(st.integers(-5, 50), st.tuples(st.integers(-5, 50), st.integers(-5, 50)).map(list)),
                max_size=12))
def test_index_and_residue_ranges_select_what_the_plain_definition_does(numbered, key, spec):
    values = np.arange(numbered.n_atoms) if key == "index" else numbered.residue_numbers
    expected = np.zeros(numbered.n_atoms, bool)
    for item in spec:
        first, last = (item, item) if isinstance(item, int) else item
        expected |= (values >= first) & (values <= last)
    np.testing.assert_array_equal(select(numbered, {key: spec}), expected)


def test_ranges_take_json_sized_integers():
    assert _ranges(np.arange(5), [[10 ** 400, 10 ** 500], -10 ** 300]).sum() == 0
    assert _ranges(np.arange(5), [[-10 ** 400, 10 ** 500]]).all()


# -- where extends may reach (point 13) --------------------------------------------------------

@pytest.mark.parametrize("value", ["/etc/x.json", "../outside.json", "sub/../../outside.json", "~/x.json"])
def test_extends_stays_in_the_stylesheets_folder(tmp_path, value):
    (tmp_path / "outside.json").write_text('{"description": "outside"}')
    home = tmp_path / "home"
    home.mkdir()
    child = home / "child.json"
    child.write_text(json.dumps({"extends": value}))
    with pytest.raises(StylesheetError) as caught:
        load_style(child)
    assert "extends takes a path relative to this stylesheet that stays inside its folder" in str(caught.value)


def test_a_link_named_json_to_a_file_outside_is_refused_without_echo(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text('{"root:x:0:0": "hunter2"}')
    home = tmp_path / "home"
    home.mkdir()
    (home / "x.json").symlink_to(secret)
    (home / "child.json").write_text('{"extends": "x.json"}')
    with pytest.raises(StylesheetError) as caught:
        load_style(home / "child.json")
    message = str(caught.value)
    assert "leads outside" in message and "root:x" not in message and "hunter2" not in message


def test_a_link_inside_the_folder_must_reach_a_json_file(write, tmp_path):
    (tmp_path / "notes.txt").write_text('{"camera": {"fov": 30}}')
    (tmp_path / "x.json").symlink_to(tmp_path / "notes.txt")
    with pytest.raises(StylesheetError, match="is a link to notes.txt, not to a .json file"):
        load_style(write("child.json", {"extends": "x.json"}))
    write("real/base.json", {"camera": {"fov": 30}})
    (tmp_path / "base.json").symlink_to(tmp_path / "real" / "base.json")
    assert load_style(write("ok.json", {"extends": "base.json"})).camera.fov == 30


def test_a_json_file_that_is_no_stylesheet_is_not_echoed(write):
    write("package.json", {"name": "secret-name", "dependencies": {"leftpad": "1.0"}})
    with pytest.raises(StylesheetError) as caught:
        load_style(write("child.json", {"extends": "package.json"}))
    message = str(caught.value)
    assert "package.json is not a stylesheet" in message
    assert "secret-name" not in message and "dependencies" not in message and "leftpad" not in message


def test_a_parent_that_is_a_stylesheet_still_shows_its_mistakes(write):
    write("parent.json", {"camera": {"fov": 500}})
    with pytest.raises(StylesheetError, match="parent.json:.*camera.fov: expected a number from 5 to 120"):
        load_style(write("child.json", {"extends": "parent.json"}))


def test_fifos_are_refused_without_hanging(tmp_path):
    os.mkfifo(tmp_path / "pipe.json")
    (tmp_path / "child.json").write_text('{"extends": "pipe.json"}')
    script = ("import sys\nfrom molstyle.style.loader import load_style\n"
              "for name in sys.argv[1:]:\n"
              "    try: load_style(name)\n"
              "    except Exception as error: print(type(error).__name__, error)\n")
    result = run(["-c", script, str(tmp_path / "child.json"), str(tmp_path / "pipe.json")],
                 timeout=30, memory=2 * GiB)
    lines = result.stdout.decode().splitlines()
    assert len(lines) == 2 and all(line.startswith("StylesheetError") for line in lines), lines
    assert "not a regular file" in lines[0]


# -- what the window watches (point 15) ----------------------------------------------------------

@pytest.mark.parametrize("value", ["\0.json", "a\0b", "x" * 300 + ".json", "\udcff.json", "sub/" * 200 + "x.json"])
def test_odd_extends_values_are_one_message(write, value):
    child = write("child.json", json.dumps({"extends": value}))
    with pytest.raises(StylesheetError) as caught:
        load_style(child)
    assert "\n" not in str(caught.value) and str(caught.value).startswith(f"{child}:")
    files = style_files(child)
    assert files[0] == child
    FileWatcher(files, interval=0.0).poll()   # every watched path can be looked at


@pytest.mark.parametrize("value", ["parnet.json", "eduction", "/abs.json", "../up.json"])
def test_style_files_of_an_unresolved_extends_is_the_file(write, value):
    child = write("child.json", {"extends": value})
    files = style_files(child)
    assert files[0] == child


def test_style_files_watches_where_a_missing_parent_would_be(write, tmp_path):
    child = write("child.json", {"extends": "parent.json"})
    assert style_files(child) == [child, tmp_path / "parent.json"]


# -- text that is not plain (point 17) and near misses (points 21, 22) -------------------------------

def test_lone_surrogates_load_and_print():
    style = load_style_text('{"description": "bad \\ud800 text"}')
    assert "\ud800" in style.description
    message = refused('{"lights": [{"shadow": "\\udfff"}]}')
    assert "\\udfff" in message


@pytest.mark.parametrize("key, written, read", [("shadow", "Soft", "soft"), ("type", "Point", "point"),
                                                ("shadow", "HARD", "hard"), ("type", " Directional ", "directional")])
def test_enum_values_in_another_case_load_with_a_warning(key, written, read):
    style = load_style_text(json.dumps({"lights": [{key: written}]}), source="t.json")
    assert getattr(style.lights[0], key) == read
    assert len(style.warnings) == 1
    assert f'warning: lights[0].{key}: {json.dumps(written)} read as "{read}"' in style.warnings[0]


def test_shader_names_in_another_case_load_with_a_warning():
    style = load_style_text(json.dumps({
        "shaders": [{"name": "t", "shader": "Toon", "properties": {"steps": 3}},
                    {"name": "e", "shader": "edgepost"}],
        "mapping": {"atom": "t", "connector": "t", "post_effects": ["e"]}}))
    assert style.shaders["t"].shader == "toon" and style.shaders["e"].shader == "edgePost"
    assert style.shaders["t"].properties["steps"] == 3
    assert len(style.warnings) == 2


def test_intensity_has_a_maximum():
    assert refused('{"lights": [{"intensity": 1e308}]}').endswith(
        "lights[0].intensity: expected a number from 0 to 10, found 1e+308")


JSON_TEXT = st.text(st.characters(codec=None, exclude_categories=()), max_size=12)
SCALARS = st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False, allow_infinity=False) | JSON_TEXT


def _containers(inner):
    return st.one_of(st.lists(inner, max_size=4), st.dictionaries(JSON_TEXT, inner, max_size=4))


JSON_VALUES = st.recursive(SCALARS, _containers, max_leaves=30)
SECTIONS = st.sampled_from(["camera", "lights", "shaders", "mapping", "rules", "representation", "extends",
                            "description"])


@SETTINGS
@given(st.dictionaries(SECTIONS, JSON_VALUES, max_size=4))
def test_any_json_with_any_text_fails_only_cleanly(data):
    try:
        load_style_text(json.dumps(data), source="t.json")
    except MolstyleError as error:
        message = str(error)
        assert "\n" not in message
        message.encode("utf-8")
