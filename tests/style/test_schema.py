"""The schema is valid draft 2020-12, derived from the declarations, and shipped current."""
import json

import jsonschema
import pytest

from molstyle.resources import stylesheets_dir
from molstyle.shading.registry import registry
from molstyle.style.schema import SCHEMA_FILE, build_schema, schema_text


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
    return jsonschema.Draft202012Validator(build_schema())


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
