"""The view document's JSON Schema (draft 2020-12), from one table of keys.

Each key is declared once: its schema, what it must be in words (for messages)
and its help (for the schema's descriptions and docs/views.md). The same schema
ships as view.schema.json (regenerate: `molview schema --view > FILE`, or
`python -m molstyle.views.schema`); a test keeps the file current.
"""
import json
from functools import lru_cache
from pathlib import Path

import jsonschema

DRAFT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_ID = "https://molstyle.invalid/schemas/view.schema.json"
SCHEMA_FILE = Path(__file__).with_name("view.schema.json")
from molstyle.render.limits import MAX_SIDE, MIN_SIDE  # noqa: E402  (one limit for every front end)

_NUMBER = {"type": "number"}
_VECTOR = {"type": "array", "items": _NUMBER, "minItems": 3, "maxItems": 3}
_MATRIX = {"type": "array", "items": _VECTOR, "minItems": 3, "maxItems": 3}

# key -> (schema, expectation in words, help)
KEYS = {
    "$schema": ({"type": "string"}, "a text (the schema's address, for editors)",
                "the address of this schema, for editors; ignored"),
    "rotation": ({"oneOf": [_MATRIX, _VECTOR]},
                 "a 3x3 rotation matrix [[...], [...], [...]] or three angles [x, y, z] in degrees",
                 "the molecule's turn from the file's axes: a 3x3 matrix (rows: the screen's x, y and z "
                 "axes in molecule coordinates) or angles in degrees about the screen's x, then y, then z "
                 "axis; absent: the default orientation (file axes; the clinographic view for crystals)"),
    "zoom": ({"type": "number", "exclusiveMinimum": 0}, "a number above 0",
             "magnification over the extent: 2 shows half as much"),
    "center": (_VECTOR, "three numbers [x, y, z] in ångström",
               "the point at the image centre that the view turns about, in the molecule's coordinates "
               "(ångström); absent: the middle of the visible atoms' outline"),
    "pan": ({"type": "array", "items": _NUMBER, "minItems": 2, "maxItems": 2}, "two numbers [x, y]",
            "moves the picture right and up, in units of half the smaller image side at the current zoom "
            "(the window's right drag); the view still turns about `center`"),
    "extent": ({"type": "number", "exclusiveMinimum": 0}, "a number of ångström above 0",
               "half the smaller image side at the centre's depth at zoom 1, in ångström; absent: fitted "
               "so the visible atoms fill 1/camera.margin of the image"),
    "projection": ({"enum": ["perspective", "orthographic"]}, 'one of "perspective", "orthographic"',
                   "absent: as the stylesheet's camera.orthographic says"),
    "frame": ({"type": "integer", "minimum": 1}, "a whole number from 1",
              "the frame (model) shown, counted from 1 as in the window's title"),
    "size": ({"type": "array", "items": {"type": "integer", "minimum": 16, "maximum": MAX_SIDE},
              "minItems": 2, "maxItems": 2},
             f"two whole numbers [width, height], each 16 to {MAX_SIDE}",
             "the picture's size in pixels when the view was saved; `molview render --view-file` "
             "uses it unless --size is given"),
}


def build_schema() -> dict:
    properties = {name: {**schema, "description": help} for name, (schema, _, help) in KEYS.items()}
    return {"$schema": DRAFT, "$id": SCHEMA_ID, "title": "molstyle view",
            "description": "A view of a molecule: rotation, zoom, centre, extent, projection, frame, size. "
                           "Every key is optional.",
            "type": "object", "additionalProperties": False, "properties": properties}


def schema_text() -> str:
    return json.dumps(build_schema(), indent=2) + "\n"


@lru_cache(maxsize=1)
def validator() -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(build_schema())


if __name__ == "__main__":
    print(schema_text(), end="")
