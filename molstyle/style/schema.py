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
    }, required=["name", "shader"], allOf=dispatch,
        description="a named instance of a registered shader")


def build_schema() -> dict:
    defs = {f"shader.{name}": _shader_properties(cls) for name, cls in registry().items()}
    defs["shaderInstance"] = _shader_instance()
    defs["selection"] = selection_schema()
    defs.update({s.__name__: _section(s) for s in OBJECT_SECTIONS + LIST_SECTIONS})
    top = {
        "$schema": {"type": "string", "description": "where editors find this schema"},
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
    return {"$schema": DRAFT, "title": "molstyle stylesheet", **_object(top), "$defs": defs}


def schema_text() -> str:
    return json.dumps(build_schema(), indent=2) + "\n"


@lru_cache(maxsize=1)
def validator() -> jsonschema.Draft202012Validator:
    schema = build_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


if __name__ == "__main__":
    SCHEMA_FILE.write_text(schema_text(), encoding="utf-8")
    print(f"wrote {SCHEMA_FILE}")
