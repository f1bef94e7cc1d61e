"""Near-misses with one obvious meaning load with a warning; ambiguous ones do not."""
import json

import pytest

from molstyle.style.loader import load_style_text

from tests.style.style_helpers import at, only_problem


def loaded(data):
    text = json.dumps(data)
    return text, load_style_text(text, source="t.json")


def toon(**properties):
    return {"shaders": [{"name": "t", "shader": "toon", "properties": properties}],
            "mapping": {"atom": "t", "connector": "t"}}


def test_boolean_written_as_text():
    text, style = loaded({"camera": {"orthographic": "True"}})
    assert style.camera.orthographic is True
    assert style.warnings == (at(text, '"True"') + ': warning: camera.orthographic: "True" read as true '
                              "(write it without quotes)",)


def test_false_written_as_text():
    _, style = loaded({"lights": [{"movable": "false"}]})
    assert style.lights[0].movable is False and len(style.warnings) == 1


def test_int_written_as_float():
    text, style = loaded(toon(steps=3.0))
    steps = style.shaders["t"].properties["steps"]
    assert steps == 3 and type(steps) is int
    assert style.warnings == (at(text, "3.0") + ": warning: shaders[0].properties.steps: 3.0 read as 3 "
                              "(a whole number is expected)",)


@pytest.mark.parametrize("written, read", [("#ff8800", (255, 136, 0)), ("#F80", (255, 136, 0)),
                                           (" #000000 ", (0, 0, 0))])
def test_hex_colour(written, read):
    _, style = loaded({"camera": {"bgcolor": written}})
    assert style.camera.bgcolor == read
    assert style.warnings[0].endswith(f"camera.bgcolor: {json.dumps(written)} read as {list(read)}")


def test_colour_as_zero_to_one_floats():
    text, style = loaded(toon(outline_color=[1.0, 0.5, 0], hull_size=0.02))
    assert style.shaders["t"].properties["outline_color"] == (255, 128, 0)
    assert style.warnings == (at(text, "[1.0") + ": warning: shaders[0].properties.outline_color: [1.0, 0.5, 0] "
                              "read as 0-1 values, that is [255, 128, 0] (colours are 0-255)",)


def test_colour_with_whole_floats_is_0_255():
    _, style = loaded({"lights": [{"color": [200.0, 100.0, 50.0]}]})
    assert style.lights[0].color == (200, 100, 50)
    assert all(type(c) is int for c in style.lights[0].color)
    assert "read as [200, 100, 50] (colour channels are whole numbers 0-255)" in style.warnings[0]


def test_element_colour_near_miss():
    _, style = loaded({"representation": {"element_colors": {"C": "#505050"}}})
    assert style.representation.element_colors["C"] == (80, 80, 80)
    assert "representation.element_colors.C" in style.warnings[0]


def test_integers_0_and_1_are_taken_as_written():
    """[1, 0, 0] is a valid 0-255 colour (near black), not read as red: it is left as written."""
    _, style = loaded({"camera": {"bgcolor": [1, 0, 0]}})
    assert style.camera.bgcolor == (1, 0, 0) and style.warnings == ()


@pytest.mark.parametrize("value", [[0.5, 128, 0], [127.5, 0, 0], "ff8800", "#ff88", "orange", [1.5, 0.5, 0]])
def test_ambiguous_colours_are_errors(value):
    assert "camera.bgcolor: expected a colour" in only_problem({"camera": {"bgcolor": value}})


@pytest.mark.parametrize("value", ["yes", "1", 1, 0, "on"])
def test_ambiguous_booleans_are_errors(value):
    assert "camera.orthographic: expected true or false" in only_problem({"camera": {"orthographic": value}})


def test_fractional_int_is_not_rounded():
    assert "steps: expected a whole number" in only_problem(toon(steps=3.5))


def test_warnings_are_kept_when_there_are_errors_too():
    from molstyle.style.problems import StylesheetError
    with pytest.raises(StylesheetError) as caught:
        load_style_text(json.dumps({"camera": {"orthographic": "true", "fov": 1}}))
    assert len(caught.value.errors) == 1 and len(caught.value.warnings) == 1


def test_unused_instance_is_a_warning():
    _, style = loaded({"shaders": [{"name": "school", "shader": "toon"}]})
    assert style.mapping.atom == "default" and style.shaders["default"].shader == "default"
    assert style.warnings == ('t.json: warning: shader instance "school" is not used by the mapping '
                              "(name it in mapping.atom, mapping.connector or mapping.post_effects)",)


def test_warnings_do_not_change_equality():
    _, with_warning = loaded({"camera": {"orthographic": "true"}})
    _, clean = loaded({"camera": {"orthographic": True}})
    assert with_warning == clean
