"""View documents: the shipped schema is current, bad files get one line per
problem with file:line:col and the path, and a saved view reads back exactly."""
import json

import jsonschema
import numpy as np
import pytest

from molstyle.cli.main import main
from molstyle.errors import MolstyleError
from molstyle.providers.camera import View, rotation_matrix
from molstyle.views.document import ViewDocument, load_view, parse_view, save_view, view_text
from molstyle.views.schema import KEYS, SCHEMA_FILE, build_schema, schema_text
from tests.conftest import REPO


def test_the_shipped_schema_is_current():
    assert SCHEMA_FILE.read_text() == schema_text(), \
        "regenerate: molview schema --view > molstyle/views/view.schema.json"


def test_molview_schema_view_prints_it(capsys):
    assert main(["schema", "--view"]) == 0
    assert json.loads(capsys.readouterr().out) == build_schema()


def test_docs_describe_every_key():
    text = (REPO / "docs" / "views.md").read_text()
    for key in KEYS:
        if key != "$schema":
            assert f"`{key}`" in text, key


def test_a_saved_view_reads_back_exactly(tmp_path):
    rotation = rotation_matrix(12.5, -40.25, 3.0)
    view = View(rotation=rotation, oriented=False, zoom=1.7, pan=(0.125, -1 / 3),
                center=(1 / 7, -2.5, 1e-9), extent=7.123456789012345, orthographic=True)
    path = tmp_path / "a.view.json"
    save_view(ViewDocument(view, 3, (640, 480)), path)
    back = load_view(path)
    assert back.frame == 3 and back.size == (640, 480)
    assert np.array_equal(back.view.rotation, rotation) and not back.view.oriented
    assert (back.view.zoom, back.view.pan, back.view.center, back.view.extent, back.view.orthographic) == \
        (view.zoom, view.pan, view.center, view.extent, True)
    jsonschema.validate(json.loads(path.read_text()), build_schema())


def test_every_key_is_optional_and_angles_are_a_rotation():
    empty = parse_view("{}")
    assert empty.view.oriented and np.array_equal(empty.view.rotation, np.eye(3)) and empty.frame is None
    assert (empty.view.zoom, empty.view.center, empty.view.extent, empty.view.orthographic) == (1.0, None, None, None)
    turned = parse_view('{"rotation": [90, 0, 0]}').view
    assert np.allclose(turned.rotation, rotation_matrix(90, 0, 0)) and not turned.oriented
    assert parse_view('{"projection": "perspective"}').view.orthographic is False


@pytest.mark.parametrize("text, message", [
    ('{"zom": 2}', 'v.json:1:2: zom: unknown key "zom" (did you mean "zoom"?), expected one of rotation'),
    ('{\n  "zoom": 0\n}', "v.json:2:11: zoom: expected a number above 0, found 0"),
    ('{"frame": 0}', "v.json:1:11: frame: expected a whole number from 1, found 0"),
    ('{"center": [1, 2]}', "v.json:1:12: center: expected three numbers [x, y, z] in ångström, found [1, 2]"),
    ('{"projection": "iso"}', 'v.json:1:16: projection: expected one of "perspective", "orthographic", found "iso"'),
    ('{"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]}', "v.json:1:14: rotation: not a rotation"),
    ('{"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}', "v.json:1:14: rotation: not a rotation"),
    ('{"size": [8, 8]}', "v.json:1:10: size: expected two whole numbers [width, height], each 16 to 8192"),
    ('{"zoom": 1,}', "v.json:1:12: invalid JSON"),
    ("[]", "v.json:1:1: a view is an object {...}, found []"),
    ("  ", "v.json: the file is empty (the smallest view is {})"),
])
def test_bad_views_name_the_file_and_place(tmp_path, text, message):
    path = tmp_path / "v.json"
    path.write_text(text)
    with pytest.raises(MolstyleError) as error:
        load_view(path, "v.json")
    assert str(error.value).startswith(message) and "\n" not in str(error.value)


def test_two_problems_in_one_message():
    with pytest.raises(MolstyleError) as error:
        parse_view('{"zoom": -1, "frame": 0}', "v.json")
    assert str(error.value) == ("v.json:1:10: zoom: expected a number above 0, found -1; "
                                "v.json:1:23: frame: expected a whole number from 1, found 0")


def test_render_with_a_bad_view_file_is_one_line_and_exit_2(tmp_path, capsys):
    path = tmp_path / "bad.view.json"
    path.write_text('{"zoom": "big"}')
    code = main(["render", str(REPO / "molecules" / "caffeine.xyz"),
                 "--view-file", str(path), "-o", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert code == 2 and err == f"molview: error: {path}:1:10: zoom: expected a number above 0, found \"big\"\n"
    assert main(["render", str(REPO / "molecules" / "caffeine.xyz"), "--view-file", str(tmp_path / "none.json"),
                 "-o", str(tmp_path / "x.png")]) == 2
    assert "none.json: no such view file" in capsys.readouterr().err


def test_the_text_is_short_and_exact():
    view = View(rotation=rotation_matrix(0, 30, 0), oriented=False, zoom=2.0)
    text = view_text(ViewDocument(view))
    assert len(text.splitlines()) == 9 and json.loads(text)["zoom"] == 2.0
