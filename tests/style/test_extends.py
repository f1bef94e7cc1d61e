"""`extends`: objects merge deeply, lists replace, instances merge by name; cycles fail."""
import pytest

from molstyle.style.loader import load_style, style_files
from molstyle.style.problems import StylesheetError

PARENT = {
    "description": "parent",
    "camera": {"orthographic": True, "bgcolor": [10, 20, 30]},
    "shaders": [{"name": "main", "shader": "toon", "properties": {"steps": 3, "scale": 0.8}},
                {"name": "edge", "shader": "edgePost"}],
    "mapping": {"atom": "main", "connector": "main", "post_effects": ["edge"]},
    "lights": [{"type": "point"}, {"type": "directional"}],
    "representation": {"element_colors": {"C": [1, 1, 1], "O": [2, 2, 2]}},
}


def test_child_merges_over_parent(write):
    write("base/parent.json", PARENT)
    child = write("child.json", {
        "extends": "base/parent.json",
        "camera": {"bgcolor": [0, 0, 0]},
        "shaders": [{"name": "main", "shader": "toon", "properties": {"steps": 5}},
                    {"name": "dof", "shader": "dofPost"}],
        "mapping": {"post_effects": ["dof"]},
        "lights": [{"type": "point", "intensity": 2}],
        "representation": {"element_colors": {"O": [9, 9, 9]}},
    })
    style = load_style(child)
    assert style.name == "child" and style.description == ""                       # not inherited
    assert style.camera.orthographic and style.camera.bgcolor == (0, 0, 0)          # deep merge
    main = style.shaders["main"].properties
    assert (main["steps"], main["scale"]) == (5, 0.8)                               # merged by name
    assert list(style.shaders) == ["main", "edge", "dof"]
    assert style.mapping.atom == "main" and style.mapping.post_effects == ("dof",)   # list replaced
    assert [light.intensity for light in style.lights] == [2.0]                      # list replaced
    assert dict(style.representation.element_colors) == {"C": (1, 1, 1), "O": (9, 9, 9)}


def test_same_name_other_shader_replaces(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json",
                                 "shaders": [{"name": "main", "shader": "basic"}]})
    main = load_style(child).shaders["main"]
    assert main.shader == "basic" and "steps" not in main.properties


def test_extends_a_built_in_style(write):
    child = write("mine.json", {"extends": "education",
                                "shaders": [{"name": "school", "shader": "toon", "properties": {"steps": 2}}]})
    style = load_style(child)
    assert style.shaders["school"].properties["steps"] == 2
    assert style.mapping.post_effects == ("edge",) and style.lights[0].shadow == "soft"
    assert [p.name for p in style_files(child)] == ["mine.json", "education.json"]


def test_style_files_lists_the_chain(write):
    write("a.json", {"extends": "b.json"})
    write("b.json", {"extends": "c/d.json"})
    write("c/d.json", {})
    files = style_files(write("top.json", {"extends": "a.json"}))
    assert [p.name for p in files] == ["top.json", "a.json", "b.json", "d.json"]


def test_style_files_of_a_broken_file_is_the_file(write):
    broken = write("broken.json", '{"extends": ')
    assert style_files(broken) == [broken]


def test_cycle_is_an_error_naming_the_files(write, tmp_path):
    write("a.json", {"extends": "b.json"})
    write("b.json", {"extends": "a.json"})
    with pytest.raises(StylesheetError) as caught:
        load_style(tmp_path / "a.json")
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert str(caught.value) == f'{b}:2:14: extends: these stylesheets extend each other in a cycle: {a} -> {b} -> {a}'
    assert len(style_files(a)) == 2


def test_self_extension_is_a_cycle(write):
    path = write("self.json", {"extends": "self.json"})
    with pytest.raises(StylesheetError, match="in a cycle"):
        load_style(path)


def test_errors_in_a_parent_name_the_parent(write, tmp_path):
    write("parent.json", {"camera": {"fov": 1}})
    with pytest.raises(StylesheetError) as caught:
        load_style(write("child.json", {"extends": "parent.json"}))
    assert str(caught.value) == f"{tmp_path / 'parent.json'}:3:12: camera.fov: expected a number from 5 to 120, found 1"


def test_mapping_may_name_an_inherited_instance(write):
    write("parent.json", {"shaders": [{"name": "main", "shader": "toon"}]})
    style = load_style(write("child.json", {"extends": "parent.json", "mapping": {"atom": "main"}}))
    assert style.shaders[style.mapping.atom].shader == "toon"


def test_inherited_mapping_problem_points_at_the_parent(write, tmp_path):
    write("parent.json", {"mapping": {"atom": "main"}})
    with pytest.raises(StylesheetError) as caught:
        load_style(write("child.json", {"extends": "parent.json", "shaders": [{"name": "mian", "shader": "toon"}]}))
    assert str(caught.value).startswith(f'{tmp_path / "parent.json"}:3:13: mapping.atom: atom names shader '
                                        'instance "main", which the stylesheet does not define (did you mean "mian"?)')


@pytest.mark.parametrize("value, expected", [
    ("/etc/passwd", '"/etc/passwd" is neither a built-in style nor a .json file, and extends names a built-in style'),
    ("style.py", '"style.py" is neither a built-in style nor a .json file'),
    ("eduction", '"eduction" is neither a built-in style (did you mean "education"?) nor a .json file'),
    ("missing.json", 'no file "missing.json" next to this stylesheet'),
])
def test_extends_refuses_anything_but_a_style_or_json_file(write, value, expected):
    path = write("child.json", {"extends": value})
    with pytest.raises(StylesheetError) as caught:
        load_style(path)
    assert f"{path}:2:14: extends: {expected}" in str(caught.value)


def test_extends_to_a_folder_named_json_is_refused(write, tmp_path):
    (tmp_path / "dir.json").mkdir()
    with pytest.raises(StylesheetError, match='no file "dir.json"'):
        load_style(write("child.json", {"extends": "dir.json"}))


def test_extends_must_be_text(write):
    with pytest.raises(StylesheetError, match="extends: expected a text in double quotes, found 3"):
        load_style(write("child.json", {"extends": 3}))


def test_text_extends_relative_to_its_source(write, tmp_path):
    from molstyle.style.loader import load_style_text
    write("base.json", {"camera": {"fov": 50}})
    style = load_style_text('{"extends": "base.json"}', source=str(tmp_path / "live.json"))
    assert style.camera.fov == 50.0


def test_extends_chain_is_limited(write, tmp_path):
    for i in range(20):
        write(f"s{i}.json", {"extends": f"s{i + 1}.json"})
    write("s20.json", {})
    with pytest.raises(StylesheetError, match="more than 16 stylesheets extend one another"):
        load_style(tmp_path / "s0.json")


def test_style_files_of_an_unknown_name_fails():
    with pytest.raises(StylesheetError, match="no such file"):
        style_files("no-such-style")


# -- each rule of README "extends", one by one ------------------------------------------

def test_objects_merge_key_by_key_at_every_depth(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json", "camera": {"bgcolor": [1, 2, 3]},
                                 "representation": {"element_colors": {"N": [5, 5, 5]}}})
    style = load_style(child)
    assert style.camera.orthographic is True and style.camera.bgcolor == (1, 2, 3)
    assert dict(style.representation.element_colors) == {"C": (1, 1, 1), "O": (2, 2, 2), "N": (5, 5, 5)}


def test_lists_replace(write):
    write("parent.json", {**PARENT, "rules": [{"select": {"element": ["O"]}, "visible": False},
                                              {"select": {"element": ["C"]}, "color": [1, 2, 3]}]})
    child = write("child.json", {"extends": "parent.json", "lights": [],
                                 "rules": [{"select": {"element": ["N"]}, "radius_scale": 2.0}],
                                 "mapping": {"post_effects": []}})
    style = load_style(child)
    assert style.lights == () and style.mapping.post_effects == ()
    assert len(style.rules) == 1 and style.rules[0].radius_scale == 2.0


def test_shaders_merge_by_instance_name_in_the_parents_order(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json",
                                 "shaders": [{"name": "new", "shader": "ssaoPost"},
                                             {"name": "edge", "shader": "edgePost",
                                              "properties": {"sample_distance": 2}}]})
    style = load_style(child)
    assert list(style.shaders) == ["main", "edge", "new"]
    assert style.shaders["edge"].properties["sample_distance"] == 2
    assert style.shaders["main"].properties["steps"] == 3


def test_shader_may_be_left_out_when_overriding_by_name(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json",
                                 "shaders": [{"name": "main", "properties": {"steps": 6, "outline_color": "#ff0000"}}]})
    style = load_style(child)
    main = style.shaders["main"]
    assert main.shader == "toon" and main.properties["steps"] == 6 and main.properties["scale"] == 0.8
    assert main.properties["outline_color"] == (255, 0, 0)   # read as the parent's shader's colour
    assert any("outline_color" in w and "#ff0000" in w for w in style.warnings)


def test_a_shaderless_override_is_checked_as_the_parents_shader(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json", "shaders": [{"name": "main", "properties": {"steps": 99}}]})
    with pytest.raises(StylesheetError, match=r"child.json:\d+:\d+: shaders\[0\].properties.steps: expected a whole"):
        load_style(child)


def test_a_new_instance_without_shader_is_an_error_in_its_file(write):
    write("parent.json", PARENT)
    child = write("child.json", {"extends": "parent.json", "shaders": [{"name": "mian"}]})
    with pytest.raises(StylesheetError, match=r'child.json:\d+:\d+: shaders\[0\]: shader instance "mian" has no "shader".*extends \(did you mean "main"\?\)'):
        load_style(child)


def test_description_is_not_inherited(write):
    write("parent.json", PARENT)
    assert load_style(write("a.json", {"extends": "parent.json"})).description == ""
    assert load_style(write("b.json", {"extends": "parent.json", "description": "mine"})).description == "mine"
    assert load_style("education-dot").description != load_style("education").description
