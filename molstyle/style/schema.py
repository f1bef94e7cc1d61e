"""The stylesheet's JSON Schema (draft 2020-12), built from the declarations.

The fixed sections come from sections.py, each shader's `properties` from the
registry; nothing here names a property. The same schema ships as
stylesheet.schema.json for editors (regenerate: `molview schema > FILE`, or
`python -m molstyle.style.schema`); a test keeps the file current.
"""
import json
from functools import lru_cache
from pathlib import Path

import jsonschema

from molstyle.shading.registry import registry
from molstyle.style.rules import selection_schema
from molstyle.style.sections import (LIST_SECTIONS, MAX_SHADERS, NAME_LENGTH,
                                     OBJECT_SECTIONS)

DRAFT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_FILE = Path(__file__).with_name("stylesheet.schema.json")
# The schema's identity, and what a stylesheet's "$schema" names: an absolute ID,
# so a copied stylesheet still names it (a relative path breaks when the file
# moves). It is an identifier, not a download: editors map it to the shipped file
# (`molview schema --path`; README "Editors"). Change it here only, with the files.
SCHEMA_ID = "https://molstyle.invalid/schemas/stylesheet-1.json"
HEX_COLOR = "^#([0-9a-fA-F]{3}|[0-9a-fA-F]{6})$"


def _object(properties: dict, **extra) -> dict:
    return {"type": "object", "additionalProperties": False, "properties": properties, **extra}


def _section(section) -> dict:
    props = {name: prop.json_schema() for name, prop in section.properties().items()}
    required = {"required": list(section.required)} if getattr(section, "required", ()) else {}
    return _object(props, description=section.summary, **required)


def _shader_properties(cls) -> dict:
    props = {name: prop.json_schema() for name, prop in cls.properties().items()}
    return _object(props, description=f"properties of {cls.name} ({cls.kind}): {cls.summary}")


def _shader_instance() -> dict:
    names = list(registry())
    # Each instance's properties are checked against the shader it names: one
    # if/then per shader, so an error points into that shader's properties.
    dispatch = [{"if": {"properties": {"shader": {"const": name}}, "required": ["shader"]},
                 "then": {"properties": {"properties": {"$ref": f"#/$defs/shader.{name}"}}}}
                for name in names]
    return _object({
        "name": {"type": "string", "minLength": 1, "maxLength": NAME_LENGTH,
                 "description": "the instance's name, used by the mapping"},
        "shader": {"type": "string", "enum": names,
                   "description": "the shader it uses: " + ", ".join(names)},
        "properties": {"type": "object", "description": "the shader's parameters"},
    }, required=["name"], allOf=dispatch,   # "shader" may be left out to override a parent's by name
        description="a named instance of a registered shader")


def build_schema() -> dict:
    defs = {f"shader.{name}": _shader_properties(cls) for name, cls in registry().items()}
    defs["shaderInstance"] = _shader_instance()
    defs["selection"] = selection_schema()
    defs.update({s.__name__: _section(s) for s in OBJECT_SECTIONS + LIST_SECTIONS})
    top = {
        "$schema": {"type": "string", "description": f"the schema this file follows: {SCHEMA_ID}"},
        "description": {"type": "string", "maxLength": 300, "description": "one line about the style"},
        "extends": {"type": "string", "minLength": 1, "maxLength": 1024,
                    "description": "a built-in style name or a .json path relative to this file, inside its folder; "
                                   "this file's keys merge over it"},
        "shaders": {"type": "array", "maxItems": MAX_SHADERS, "items": {"$ref": "#/$defs/shaderInstance"},
                    "description": "named shader instances"},
    }
    for s in OBJECT_SECTIONS:
        top[s.key] = {"$ref": f"#/$defs/{s.__name__}"}
    for s in LIST_SECTIONS:
        top[s.key] = {"type": "array", "maxItems": s.max_items, "items": {"$ref": f"#/$defs/{s.__name__}"},
                      "description": s.summary}
    return {"$schema": DRAFT, "$id": SCHEMA_ID, "title": "molstyle stylesheet", **_object(top), "$defs": defs}


def editor_schema() -> dict:
    """The schema as published (`molview schema`, the shipped file): every colour
    form the loader accepts, "#rrggbb" and 0-1 floats included. The loader itself
    validates with build_schema(), after coerce.py has read those forms as 0-255
    channels (with a warning), so its messages stay about one form."""
    return _with_colour_forms(build_schema())


def _is_colour(node) -> bool:
    items = node.get("items", {}) if isinstance(node, dict) else {}
    return isinstance(node, dict) and node.get("type") == "array" and node.get("minItems") == 3 \
        and node.get("maxItems") == 3 and items == {"type": "integer", "minimum": 0, "maximum": 255}


def _with_colour_forms(node):
    if isinstance(node, list):
        return [_with_colour_forms(n) for n in node]
    if not isinstance(node, dict):
        return node
    if _is_colour(node):
        channels = {key: node[key] for key in ("type", "items", "minItems", "maxItems")}
        unit = {**channels, "items": {"type": "number", "minimum": 0, "maximum": 1}}
        extra = {key: value for key, value in node.items() if key not in channels}
        return {"anyOf": [channels, {"type": "string", "pattern": HEX_COLOR}, unit], **extra}
    return {key: _with_colour_forms(value) for key, value in node.items()}


def schema_text() -> str:
    return json.dumps(editor_schema(), indent=2) + "\n"


@lru_cache(maxsize=1)
def validator() -> jsonschema.Draft202012Validator:
    schema = build_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


if __name__ == "__main__":
    SCHEMA_FILE.write_text(schema_text(), encoding="utf-8")
    print(f"wrote {SCHEMA_FILE}")
