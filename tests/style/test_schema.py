"""The schema is valid draft 2020-12, derived from the declarations, and shipped current."""
import json

import jsonschema

from molstyle.style.loader import load_style_text
from molstyle.style.problems import StylesheetError
import pytest

from molstyle.resources import stylesheets_dir
from molstyle.shading.registry import registry
from molstyle.style.schema import SCHEMA_FILE, SCHEMA_ID, build_schema, editor_schema, schema_text


def test_schema_is_valid_draft_2020_12():
    schema = build_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)


def test_shipped_schema_file_is_current():
    assert SCHEMA_FILE.read_text(encoding="utf-8") == schema_text(), \
        "regenerate it: molview schema > molstyle/style/stylesheet.schema.json"


def _objects(node):
    if isinstance(node, dict):
        if node.get("type") == "object":
            yield node
        for value in node.values():
            yield from _objects(value)
    elif isinstance(node, list):
        for value in node:
            yield from _objects(value)


def test_every_fixed_object_refuses_unknown_keys():
    for node in _objects(build_schema()):
        if "properties" in node:
            assert node.get("additionalProperties") is False, node.get("description")


@pytest.mark.parametrize("name", sorted(registry()))
def test_shader_properties_come_from_the_declarations(name):
    cls = registry()[name]
    schema = build_schema()["$defs"][f"shader.{name}"]
    assert schema["properties"] == {p: prop.json_schema() for p, prop in cls.properties().items()}


def _validator():
    """What an editor checks with: the published schema."""
    return jsonschema.Draft202012Validator(editor_schema())


def test_properties_are_checked_against_the_named_shader():
    doc = {"shaders": [{"name": "a", "shader": "toon", "properties": {"steps": 4}},
                       {"name": "b", "shader": "basic", "properties": {"steps": 4}}]}
    errors = list(_validator().iter_errors(doc))
    assert [list(e.absolute_path) for e in errors] == [["shaders", 1, "properties"]]


@pytest.mark.parametrize("name", ["default", "education", "education-dot", "education-hull",
                                  "scientific", "advertisement"])
def test_built_in_files_pass_the_plain_schema(name):
    """An editor that only knows the schema file agrees with the loader on the built-ins."""
    doc = json.loads((stylesheets_dir() / f"{name}.json").read_text())
    assert list(_validator().iter_errors(doc)) == []


COLOUR_FORMS = [[255, 136, 0], "#ff8800", "#f80", [1.0, 0.5, 0.0], [255.0, 136.0, 0.0]]


@pytest.mark.parametrize("colour", COLOUR_FORMS)
def test_the_published_schema_accepts_every_colour_form_the_loader_accepts(colour):
    doc = {"camera": {"bgcolor": colour},
           "shaders": [{"name": "t", "shader": "toon", "properties": {"outline_color": colour, "hull_size": 0.02}}],
           "representation": {"element_colors": {"C": colour}},
           "mapping": {"atom": "t", "connector": "t"}}
    assert list(_validator().iter_errors(doc)) == []
    style = load_style_text(json.dumps(doc))   # the loader takes it too (with a warning but the first)
    assert style.camera.bgcolor in ((255, 136, 0), (255, 128, 0))
    assert len(style.warnings) == (0 if json.dumps(colour) == "[255, 136, 0]" else 3)


@pytest.mark.parametrize("colour", ["#ff880", "red", [256, 0, 0], [1.5, 0.2, 0.0], [1, 2]])
def test_the_published_schema_rejects_what_the_loader_rejects(colour):
    doc = {"camera": {"bgcolor": colour}}
    assert list(_validator().iter_errors(doc)) != []
    with pytest.raises(StylesheetError):
        load_style_text(json.dumps(doc))


def test_the_schema_has_an_id_and_stylesheets_may_name_it():
    assert editor_schema()["$id"] == SCHEMA_ID == build_schema()["$id"]
    assert load_style_text(json.dumps({"$schema": SCHEMA_ID})).warnings == ()
