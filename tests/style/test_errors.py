"""Every kind of bad stylesheet gets a message a designer can act on."""
import pytest

from molstyle.errors import MolstyleError
from molstyle.style.loader import load_style, load_style_text
from molstyle.style.problems import StylesheetError

from tests.style.style_helpers import at, one_line, only_problem, problems_of


def toon(**properties):
    return {"shaders": [{"name": "t", "shader": "toon", "properties": properties}],
            "mapping": {"atom": "t", "connector": "t"}}


# --- JSON syntax and limits ----------------------------------------------------

def test_syntax_error_has_file_line_and_column():
    message = only_problem('{\n  "camera": {"orthographic": true,}\n}', source="s.json")
    assert message.startswith("s.json:2:35: invalid JSON: Expecting property name")
    assert "trailing commas" in message


def test_missing_comma_is_placed():
    assert only_problem('{"camera": {}\n "lights": []}').startswith("t.json:2:2: invalid JSON: Expecting ',' delimiter")


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_are_not_json(token):
    text = '{"camera": {"note": "NaN", "fov": %s}}' % token
    assert only_problem(text) == at(text, token, last=True) + f": invalid JSON: {token} is not a JSON number"


def test_a_number_too_large_to_be_finite():
    assert only_problem('{"camera": {"fov": 1e999}}') == "t.json:1:20: invalid JSON: the number 1e999 is too large"


def test_duplicate_keys_are_an_error():
    message = only_problem('{"camera": {"fov": 20,\n "fov": 40}}')
    assert message == "t.json:2:2: camera.fov: this key is written twice in the same object, keep one of them"


def test_nesting_is_limited():
    deep = '{"description": "x", "camera": {"a": ' + "[" * 40 + "]" * 40 + "}}"
    assert "nested deeper than 32 levels" in only_problem(deep)


def test_file_size_is_limited(write):
    path = write("big.json", '{"description": "' + "x" * (1 << 20) + '"}')
    with pytest.raises(StylesheetError, match=r"big.json: larger than 1024 KiB"):
        load_style(path)


def test_not_utf8(write, tmp_path):
    path = tmp_path / "latin.json"
    path.write_bytes(b'{"description": "\xe9"}')
    with pytest.raises(StylesheetError, match=r"latin.json:1:18: not UTF-8 text"):
        load_style(path)


def test_top_level_must_be_an_object():
    assert only_problem("[1, 2]") == "t.json:1:1: expected an object {...}, found [1, 2]"


# --- keys and shader names -------------------------------------------------------

def test_misspelt_section_key():
    assert only_problem('{"lihgts": []}') == 't.json:1:2: lihgts: unknown key "lihgts" (did you mean "lights"?)'


def test_misspelt_property_key_points_at_the_key():
    text = one_line(toon(stpes=4))
    assert only_problem(text) == (at(text, '"stpes"') + ': shaders[0].properties.stpes: '
                                  'unknown key "stpes" (did you mean "steps"?)')


def test_unknown_key_without_a_close_match_lists_the_keys():
    message = only_problem({"camera": {"zoom": 2}})
    assert message.endswith('camera.zoom: unknown key "zoom", expected one of orthographic, bgcolor, fov, margin')


def test_misspelt_shader_name():
    message = only_problem({"shaders": [{"name": "a", "shader": "ton"}]})
    assert 'shaders[0].shader: unknown shader "ton" (did you mean "toon"?), the shaders are ' in message
    assert "edgePost" in message


def test_instance_needs_name_and_shader():
    message = only_problem({"shaders": [{"name": "a"}]})
    assert message.startswith('t.json:1:14: shaders[0]: shader instance "a" has no "shader": give one (')
    assert message.endswith("or the name of an instance of the stylesheet it extends")


# --- values --------------------------------------------------------------------

def test_wrong_value_names_path_expectation_and_what_was_found():
    text = one_line({"shaders": [{"name": "s", "shader": "default"},
                                 {"name": "t", "shader": "toon", "properties": {"steps": 40}}]})
    assert problems_of(text) == [at(text, '40') + ": shaders[1].properties.steps: "
                                 "expected a whole number from 1 to 32, found 40"]


def test_a_fractional_int_is_an_error():
    assert only_problem(toon(steps=4.5)).endswith("steps: expected a whole number from 1 to 32, found 4.5")


def test_bad_colour_is_one_message_about_the_colour():
    message = only_problem(toon(outline_color=[0.5, 300, 0]))
    assert message.endswith('shaders[0].properties.outline_color: expected a colour [r, g, b] of whole '
                            'numbers 0-255 (or "#rrggbb"), found [0.5, 300, 0]')


def test_colour_with_four_channels():
    assert only_problem({"camera": {"bgcolor": [1, 2, 3, 4]}}).endswith("found [1, 2, 3, 4]")


def test_float_list_length_and_order():
    def dof(layers):
        return {"shaders": [{"name": "d", "shader": "dofPost", "properties": {"layers": layers}}]}
    assert only_problem(dof([0.1, 0.2])).endswith(
        "shaders[0].properties.layers: expected a list of 4 numbers from 0 to 1, found [0.1, 0.2]")
    assert only_problem(dof([0.5, 0.2, 0.3, 0.4])).endswith(
        "shaders[0].properties.layers: must be in ascending order, found [0.5, 0.2, 0.3, 0.4]")


@pytest.mark.parametrize("key, value, expected", [
    ("type", "sun", 'expected one of "point", "directional", found "sun"'),
    ("shadow", "sofft", 'expected one of "none", "hard", "soft", found "sofft" (did you mean "soft"?)'),
    ("strength", 1.5, "expected a number from 0 to 1, found 1.5"),
    ("intensity", -1, "expected a number from 0 to 10, found -1"),
    ("intensity", 1e308, "expected a number from 0 to 10, found 1e+308"),
    ("shadow_map_size", 100, "expected a whole number from 256 to 8192, found 100"),
    ("movable", "yes", 'expected true or false, found "yes"'),
    ("position", [1, 2], "expected a list of 3 numbers from -1000 to 1000, found [1, 2]"),
])
def test_light_values(key, value, expected):
    assert only_problem({"lights": [{key: value}]}).endswith(f"lights[0].{key}: {expected}")


@pytest.mark.parametrize("key, value, expected", [
    ("fov", 200, "expected a number from 5 to 120, found 200"),
    ("margin", 0.5, "expected a number from 1 to 4, found 0.5"),
    ("orthographic", 1, "expected true or false, found 1"),
])
def test_camera_values(key, value, expected):
    assert only_problem({"camera": {key: value}}).endswith(f"camera.{key}: {expected}")


def test_representation_values():
    text = one_line({"representation": {
        "atom_radius": "vdv", "bond_coloring": "rainbow", "element_colors": {"cl": [1, 2, 3]},
        "element_radii": {"C": 0}}})
    assert problems_of(text) == [
        at(text, '"vdv"') + ': representation.atom_radius: '
        'expected one of "covalent", "vdw", found "vdv" (did you mean "vdw"?)',
        at(text, '"rainbow"') + ': representation.bond_coloring: '
        'expected one of "split", "uniform", found "rainbow"',
        at(text, '"cl"') + ': representation.element_colors.cl: '
        '"cl" is not an element symbol (written like "C" or "Cl")',
        at(text, '0}') + ": representation.element_radii.C: expected a number from 0.05 to 5, found 0",
    ]


def test_list_lengths_are_limited():
    assert only_problem({"lights": [{}] * 9}).endswith("lights: at most 8 entries are allowed, found 9")
    shaders = [{"name": f"s{i}", "shader": "default"} for i in range(65)]
    assert only_problem({"shaders": shaders}).endswith("shaders: at most 64 entries are allowed, found 65")
    posts = {"shaders": [{"name": "e", "shader": "edgePost"}], "mapping": {"post_effects": ["e"] * 17}}
    assert "mapping.post_effects: expected a list of at most 16 shader instance names" in only_problem(posts)


def test_section_of_the_wrong_type():
    assert problems_of({"shaders": {"name": "x"}, "mapping": []}) == [
        "t.json:1:13: shaders: expected a list [...], found an object {...}",
        "t.json:1:39: mapping: expected an object {...}, found []"]


def test_duplicate_instance_names():
    text = one_line({"shaders": [{"name": "a", "shader": "toon"}, {"name": "a", "shader": "basic"}]})
    assert only_problem(text) == (at(text, '"a"', last=True) + ': shaders[1].name: '
                                  '"a" is already the name of shaders[0], instance names must be unique')


# --- mapping references ------------------------------------------------------------

def test_mapping_names_a_missing_instance():
    data = toon()
    data["mapping"]["connector"] = "tt"
    text = one_line(data)
    assert only_problem(text) == (at(text, '"tt"') + ': mapping.connector: connector names shader '
                                  'instance "tt", which the stylesheet does not define (did you mean "t"?) '
                                  '(its instances: "t")')


def test_post_shader_mapped_to_atoms_names_both():
    text = one_line({"shaders": [{"name": "outline", "shader": "edgePost"}], "mapping": {"atom": "outline"}})
    assert only_problem(text) == (at(text, '"outline"', last=True) + ": mapping.atom: atom needs an "
                                  "object shader instance (basic, gooch, hatch, default, toon or xtoon), "
                                  'but "outline" is a post effect instance (shader edgePost)')


def test_object_shader_in_post_effects_names_both():
    data = toon()
    data["mapping"]["post_effects"] = ["t"]
    assert only_problem(data).endswith('mapping.post_effects[0]: post_effects needs a post effect instance '
                                       '(depthCuePost, dofPost, edgePost, outlinePost, ssaoPost or vignettePost), but "t" is an object shader instance (shader toon)')


def test_an_explicit_default_instance_of_the_wrong_kind():
    data = {"shaders": [{"name": "default", "shader": "ssaoPost"}]}
    assert [m.split(": ", 2)[1] for m in problems_of(data)] == ["mapping.atom", "mapping.connector"]


# --- several problems together -----------------------------------------------------

def test_several_problems_are_one_line_and_a_list():
    text = '{"camera": {"fov": 1, "bgcolor": "white"},\n "lights": [{"type": "spot"}]}'
    with pytest.raises(StylesheetError) as caught:
        load_style_text(text, source="many.json")
    error = caught.value
    assert isinstance(error, MolstyleError)
    assert len(error.errors) == 3
    assert str(error) == "; ".join(error.errors) and "\n" not in str(error)
    assert [line.split(": ")[0] for line in error.errors] == ["many.json:1:20", "many.json:1:34", "many.json:2:22"]


def test_very_many_problems_are_capped():
    data = {"shaders": [{"name": f"s{i}", "shader": "toon", "properties": {"steps": 0}} for i in range(30)]}
    with pytest.raises(StylesheetError) as caught:
        load_style_text(__import__("json").dumps(data), source="t.json")
    assert len(caught.value.problems) == 30
    assert caught.value.errors[-1] == "t.json: ... and 10 more problems"


# --- finding stylesheets ---------------------------------------------------------

def test_unknown_style_name_suggests_a_built_in():
    with pytest.raises(StylesheetError) as caught:
        load_style("eduction")
    assert str(caught.value).startswith('eduction: no such file, and no built-in style of that name '
                                        '(did you mean "education"?) (built-in styles: ')


def test_a_folder_is_not_a_stylesheet(tmp_path):
    with pytest.raises(StylesheetError, match="is a folder, not a stylesheet"):
        load_style(tmp_path)


def test_empty_file():
    assert only_problem("  \n") == "t.json: the file is empty (the smallest stylesheet is {})"
