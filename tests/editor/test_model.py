"""The panel's model without a window: declarations -> controls -> stylesheet document."""
import json

import numpy as np
import pytest

from molstyle.editor import controls, handles, selection
from molstyle.editor.controls import coerce, panel_model, widget_for
from molstyle.editor.document import StyleDocument
from molstyle.errors import MolstyleError
from molstyle.providers.camera import Bounds, CameraProvider, View, rotation_matrix
from molstyle.shading import registry as registry_module
from molstyle.shading.properties import Bool, Color, Float, FloatList, Int
from molstyle.shading.registry import PostEffect
from molstyle.style.loader import load_style
from molstyle.style.model import CameraSettings, LightSettings
from molstyle.style.schema import validator
from molstyle.style.sections import Choice

SHEET = {
    "camera": {"bgcolor": [255, 255, 255]},
    "shaders": [{"name": "look", "shader": "toon", "properties": {"steps": 4}},
                {"name": "fog", "shader": "dofPost"}],
    "mapping": {"atom": "look", "connector": "look", "post_effects": ["fog"]},
}


@pytest.fixture
def sheet(tmp_path):
    path = tmp_path / "look.json"
    path.write_text(json.dumps(SHEET, indent=2) + "\n")
    return path


def groups_by_id(document):
    return {g.id: g for g in panel_model(document)}


def test_every_declared_property_of_every_instance_has_a_control(sheet):
    document = StyleDocument(str(sheet))
    groups = groups_by_id(document)
    from molstyle.shading.registry import registry
    for name, shader in (("look", "toon"), ("fog", "dofPost")):
        labels = [c.label for c in groups[f"shaders.{name}"].controls]
        assert labels == list(registry()[shader].properties())
    steps = next(c for c in groups["shaders.look"].controls if c.label == "steps")
    assert (steps.widget, steps.value, steps.range, steps.own) == ("slider", 4, (1, 32), True)
    assert "bands" in steps.help or steps.help
    layers = next(c for c in groups["shaders.fog"].controls if c.label == "layers")
    assert layers.widget == "vector" and not layers.own
    atom = next(c for c in groups["mapping"].controls if c.label == "atom")
    assert atom.widget == "combo" and atom.choices == ("look",)
    post = next(c for c in groups["mapping"].controls if c.label == "post_effects")
    assert post.widget == "names" and post.choices == ("fog",)
    assert [c.label for c in groups["camera"].controls] == ["orthographic", "bgcolor", "fov", "margin"]


def test_a_new_shader_appears_with_no_editor_code(tmp_path, monkeypatch, request):
    class Glow(PostEffect):
        glsl = ()
        amount = Float(0.5, min=0.0, max=2.0, help="how much it glows")
        tint = Color((255, 200, 0), help="glow colour")
        on = Bool(True, help="whether it glows")
    monkeypatch.setitem(registry_module._REGISTRY, "glowPost", Glow)
    Glow.name = "glowPost"
    validator.cache_clear()   # the schema is derived from the registry once
    request.addfinalizer(validator.cache_clear)
    path = tmp_path / "glow.json"
    path.write_text(json.dumps({"shaders": [{"name": "g", "shader": "glowPost"}],
                                "mapping": {"post_effects": ["g"]}}))
    document = StyleDocument(str(path))
    group = groups_by_id(document)["shaders.g"]
    assert [(c.label, c.widget, c.value) for c in group.controls] == [
        ("amount", "slider", 0.5), ("tint", "color", (255, 200, 0)), ("on", "checkbox", True)]


def test_widgets_follow_the_declarations():
    assert widget_for(Float(1.0, min=0.0, max=2.0, help="")) == "slider"
    assert widget_for(Float(1.0, min=0.0, help="")) == "drag"
    assert widget_for(Int(1, min=1, max=4, help="")) == "slider"
    assert widget_for(Choice("a", ("a", "b"), help="")) == "combo"
    assert widget_for(Color((0, 0, 0), help="")) == "color"
    assert widget_for(FloatList((0, 1), length=2, help="")) == "vector"


def test_coerce_keeps_values_inside_what_the_loader_accepts():
    assert coerce(Float(1.0, min=0.0, max=2.0, help=""), 5.0) == 2.0
    assert coerce(Float(1.0, min=0.0, max=2.0, help=""), 0.30000001192092896) == 0.3
    assert coerce(Int(1, min=1, max=32, help=""), 40.7) == 32
    assert coerce(Color((0, 0, 0), help=""), [300.2, -4, 127.6]) == [255, 0, 128]
    layers = FloatList((0.1, 0.2, 0.3, 0.4), length=4, min=0.0, max=1.0, ascending=True, help="")
    assert coerce(layers, [0.5, 0.2, 1.5, 0.3]) == [0.2, 0.3, 0.5, 1.0]


def test_an_edit_changes_the_style_and_the_text_and_undo_redo_step_through(sheet):
    document = StyleDocument(str(sheet))
    original = document.text
    assert document.set(("shaders", "look", "properties", "steps"), 2)
    assert document.style.shaders["look"].properties["steps"] == 2
    assert document.text == original.replace('"steps": 4', '"steps": 2') and document.modified
    assert document.set(("camera", "orthographic"), True)
    assert document.undo() and document.undo()
    assert document.text == original and not document.modified
    assert not document.undo()
    assert document.redo() and document.style.shaders["look"].properties["steps"] == 2


def test_one_drag_is_one_undo_step(sheet):
    document = StyleDocument(str(sheet))
    for steps in (5, 6, 7):
        document.set(("shaders", "look", "properties", "steps"), steps, gesture="steps")
    document.end_gesture()
    document.set(("shaders", "look", "properties", "steps"), 8, gesture="steps")
    assert len(document.undo_stack) == 2
    document.undo()
    assert document.style.shaders["look"].properties["steps"] == 7
    document.undo()
    assert document.style.shaders["look"].properties["steps"] == 4


def test_a_value_the_loader_refuses_is_not_kept_and_says_why(sheet):
    document = StyleDocument(str(sheet))
    before = document.text
    assert not document.set(("shaders", "look", "properties", "steps"), 99)
    assert "steps" in document.error and document.text == before
    assert not document.set(("mapping", "atom"), "missing")
    assert "missing" in document.error
    assert document.set(("mapping", "atom"), "look") and document.error is None


def test_lists_add_remove_and_reorder(sheet):
    document = StyleDocument(str(sheet))
    document.list_edit(("lights",), "insert", 0, controls.new_light())
    document.list_edit(("lights",), "insert", 1, {**controls.new_light(), "type": "point"})
    assert [l.type for l in document.style.lights] == ["directional", "point"]
    document.list_edit(("lights",), "move", 1, to=0)
    assert [l.type for l in document.style.lights] == ["point", "directional"]
    document.set(("lights", 1, "shadow"), "soft")
    document.list_edit(("lights",), "remove", 0)
    assert [(l.type, l.shadow) for l in document.style.lights] == [("directional", "soft")]
    document.list_edit(("rules",), "insert", 0, {"select": {"element": ["O"]}})
    document.set(("rules", 0, "color"), [255, 0, 0])
    assert document.style.rules[0].color == (255, 0, 0)
    document.set(("rules", 0, "color"), None)   # "keep": the key is left out
    assert document.style.rules[0].color is None and "color" not in document.own["rules"][0]
    groups = groups_by_id(document)
    assert groups["rules.0"].list_path == ("rules",) and groups["lights.0"].count == 1


def test_a_stylesheet_that_extends_gets_only_its_own_overrides(tmp_path):
    path = tmp_path / "mine.json"
    path.write_text('{ "extends": "education" }\n')
    document = StyleDocument(str(path))
    assert document.style.shaders["school"].properties["steps"] == 4   # inherited
    document.set(("shaders", "school", "properties", "steps"), 2)
    document.set(("camera", "fov"), 40.0)
    document.save()
    saved = json.loads(path.read_text())
    assert saved == {"extends": "education",
                     "shaders": [{"name": "school", "shader": "toon", "properties": {"steps": 2}}],
                     "camera": {"fov": 40.0}}
    style = load_style(path)
    assert style == document.style
    assert style.lights == load_style("education").lights


def test_reset_returns_to_the_inherited_value(tmp_path):
    path = tmp_path / "mine.json"
    path.write_text('{ "extends": "education", "camera": { "fov": 50 } }\n')
    document = StyleDocument(str(path))
    fov = next(c for c in groups_by_id(document)["camera"].controls if c.label == "fov")
    assert fov.own and fov.value == 50
    document.reset(fov.path)
    assert document.style.camera.fov == CameraSettings().fov
    assert not next(c for c in groups_by_id(document)["camera"].controls if c.label == "fov").own


def test_a_built_in_style_is_read_only_and_saved_as_a_new_file(tmp_path):
    document = StyleDocument("education-dot")
    assert document.builtin
    document.set(("shaders", "school", "properties", "steps"), 6)
    with pytest.raises(MolstyleError, match="read-only"):
        document.save()
    target = tmp_path / "dot.json"
    document.save_as(target)
    assert not document.builtin and document.path == target
    saved = json.loads(target.read_text())
    assert saved["extends"] == "education" and "$schema" not in saved
    assert load_style(target).shaders == document.style.shaders
    with pytest.raises(MolstyleError, match=".json"):
        document.save_as(tmp_path / "dot.txt")


def test_a_change_on_disk_reloads_and_the_panel_edits_are_one_undo_away(sheet):
    document = StyleDocument(str(sheet))
    document.set(("shaders", "look", "properties", "steps"), 3)
    assert not document.poll_file()
    document.save()
    assert not document.poll_file(), "our own save is not a change from outside"
    sheet.write_text(json.dumps({**SHEET, "camera": {"bgcolor": [0, 0, 0]}}))
    import os
    os.utime(sheet, ns=(1, 1))
    assert document.poll_file()
    assert document.style.camera.bgcolor == (0, 0, 0)
    assert document.undo() and document.style.shaders["look"].properties["steps"] == 3
    sheet.write_text("{ broken")
    os.utime(sheet, ns=(2, 2))
    assert not document.poll_file() and "does not load" in document.error


def test_selection_fields_and_raw_json():
    assert selection.with_names({"protein": True}, "residue", "HEM, NAG") == {"protein": True, "residue": ["HEM", "NAG"]}
    assert selection.with_names({"residue": ["HEM"]}, "residue", " ") == {}
    assert selection.with_flag({}, "ligand", "true") == {"ligand": True}
    assert selection.with_flag({"ligand": True}, "ligand", selection.ANY) == {}
    assert selection.parse_raw('{"not": {"protein": true}}') == ({"not": {"protein": True}}, None)
    assert "unknown selection key 'residu'" in selection.parse_raw('{"residu": []}')[1]
    assert "not JSON" in selection.parse_raw("{")[1]


@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("movable", [True, False])
def test_a_light_handle_goes_where_it_is_dragged(orthographic, movable):
    settings = CameraSettings(orthographic=orthographic)
    view = View(rotation=rotation_matrix(20, 30, 0))
    camera = CameraProvider(settings).camera(Bounds(np.zeros(3), 5.0), 4 / 3, view)
    size = (800, 600)
    for kind in ("point", "directional"):
        light = LightSettings(type=kind, position=(3.0, 4.0, 12.0), movable=movable)
        start = handles.to_screen(handles.handle_view_point(light, camera), camera, size)
        target = (start[0] - 50, start[1] + 30)
        moved = LightSettings(type=kind, position=tuple(handles.dragged_position(light, camera, target, size)),
                              movable=movable)
        end = handles.to_screen(handles.handle_view_point(moved, camera), camera, size)
        assert np.allclose(end, target, atol=0.5), (kind, end, target)
        if kind == "directional":
            assert np.isclose(np.linalg.norm(moved.position), 13.0, atol=0.01)


def test_adding_and_removing_shader_instances_keeps_the_mapping_whole(sheet):
    from molstyle.editor.sections import _add_instance, _remove_instance
    document = StyleDocument(str(sheet))
    assert document.apply(_add_instance("edgePost", controls.new_instance_name(document.style, "edgePost")))
    assert document.style.mapping.post_effects == ("fog", "edge1")
    assert document.apply(_add_instance("basic", "shiny"))
    assert document.set(("mapping", "atom"), "shiny")
    assert document.set(("mapping", "post_effects"), ["edge1", "fog"])   # reordered
    assert document.style.mapping.post_effects == ("edge1", "fog")
    assert document.apply(_remove_instance("shiny")) and document.apply(_remove_instance("fog"))
    assert document.style.mapping.atom == "default" and document.style.mapping.post_effects == ("edge1",)
    assert "shiny" not in document.style.shaders
    assert document.set(("shaders", "look", "shader"), "basic")   # another shader: its properties go
    assert document.style.shaders["look"].shader == "basic"
    assert "properties" not in next(i for i in document.own["shaders"] if i["name"] == "look")
    assert load_style_text_of(document) == document.style


def load_style_text_of(document):
    from molstyle.style.loader import load_style_text
    return load_style_text(document.text, document.display)


def test_description_and_extends_are_edited_as_the_file_s_own_keys(sheet):
    from molstyle.editor.sections import _set_or_drop
    document = StyleDocument(str(sheet))
    assert document.apply(_set_or_drop("extends", "scientific"))
    assert document.inherited and document.style.camera.orthographic   # scientific's camera
    assert document.style.shaders["look"].properties["steps"] == 4     # its own instances stay
    assert document.apply(_set_or_drop("description", "mine"))
    assert document.style.description == "mine"
    assert document.apply(_set_or_drop("extends", ""))
    assert "extends" not in document.own and not document.inherited


def test_the_representation_controls_come_from_the_declarations(sheet):
    """mode and the cartoon's keys in the representation group; a rule's representation
    a combo of the same modes; editing either changes the style."""
    from molstyle.style.model import MODES
    document = StyleDocument(str(sheet))
    labels = {c.label: c for c in groups_by_id(document)["representation"].controls}
    assert {"mode", "cartoon_coloring", "tube_radius", "helix_width", "strand_width"} <= set(labels)
    assert labels["mode"].choices == MODES
    document.set(("representation", "mode"), "cartoon")
    assert document.style.representation.mode == "cartoon"
    document.list_edit(("rules",), "insert", 0, {"select": {"water": True}})
    rule = {c.label: c for c in groups_by_id(document)["rules.0"].controls}
    assert rule["representation"].choices == MODES and rule["representation"].optional
    document.set(("rules", 0, "representation"), "hidden")
    assert document.style.rules[0].representation == "hidden"
