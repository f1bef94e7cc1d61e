"""A property the instance cannot show is set: a warning that says why, and where the
lines on screen come from instead (an edgePost in the mapping)."""
import json

import pytest

from molstyle.cli.main import main
from molstyle.style.loader import load_style_text


def load(shaders, post=(), extends=None):
    data = {"shaders": shaders, "mapping": {"atom": shaders[0]["name"], "connector": shaders[0]["name"],
                                            "post_effects": list(post)}}
    if extends:
        data = {"extends": extends, "shaders": shaders}
    return load_style_text(json.dumps(data, indent=2), source="mine.json")


def toon(**properties):
    return {"name": "ink", "shader": "toon", "properties": properties}


def test_outline_colour_on_a_toon_without_outline_warns_and_names_the_edge_pass():
    style = load([toon(outline_color=[200, 0, 0]), {"name": "lines", "shader": "edgePost"}], post=["lines"])
    [warning] = style.warnings
    assert warning.startswith("mine.json:7:9: warning: shaders[0].properties.outline_color: no effect: ")
    assert "hull_size is 0 and its outline_bias is 0" in warning
    assert 'the lines you see come from the edgePost instance "lines" in mapping.post_effects' in warning


def test_without_an_edge_pass_it_says_how_to_get_an_outline():
    [warning] = load([toon(outline_color=[200, 0, 0])]).warnings
    assert "set hull_size to about 0.02 or outline_bias to about 0.5" in warning and "edgePost" not in warning


@pytest.mark.parametrize("outline", [{"outline_bias": 0.5}, {"hull_size": 0.02}])
def test_an_instance_with_an_outline_shows_its_colour(outline):
    assert load([toon(outline_color=[200, 0, 0], **outline)]).warnings == ()


def test_other_object_shaders_need_a_hull_for_their_outline_colour():
    [warning] = load([{"name": "gloss", "shader": "basic", "properties": {"outline_color": [1, 2, 3]}}]).warnings
    assert "its hull_size is 0" in warning
    assert load([{"name": "gloss", "shader": "basic",
                  "properties": {"outline_color": [1, 2, 3], "hull_size": 0.01}}]).warnings == ()


def test_an_override_of_a_built_in_is_reported_in_the_file_that_sets_it():
    style = load([{"name": "school", "properties": {"outline_color": [200, 0, 0]}}], extends="education")
    [warning] = style.warnings
    assert warning.startswith("mine.json:") and 'edgePost instance "edge"' in warning


def test_validate_shows_the_warning_and_passes(tmp_path, capsys):
    path = tmp_path / "mine.json"
    path.write_text(json.dumps({"extends": "education",
                                "shaders": [{"name": "school", "properties": {"outline_color": [9, 9, 9]}}]}))
    assert main(["validate", str(path)]) == 0
    captured = capsys.readouterr()
    assert "outline_color: no effect" in captured.err and "1 warning(s)" in captured.out


def test_validate_quiet_prints_errors_only(tmp_path, capsys):
    warned, broken = tmp_path / "warned.json", tmp_path / "broken.json"
    warned.write_text(json.dumps({"extends": "education",
                                  "shaders": [{"name": "school", "properties": {"outline_color": [9, 9, 9]}}]}))
    broken.write_text('{"camera": {"bgcolor": "red"}}')
    assert main(["validate", "--quiet", str(warned)]) == 0
    assert capsys.readouterr() == ("", "")
    assert main(["validate", "-q", str(warned), str(broken)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1 and "broken.json" in captured.err
