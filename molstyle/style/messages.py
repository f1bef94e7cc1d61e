"""Schema errors, reworded: the path, what was expected, what was found.

jsonschema reports each failed keyword; a designer wants one sentence per
mistake. Where the path is a declared value (a shader property, a camera key)
the sentence comes from the declaration, so a bad colour is one message about
the colour, not three about its channels.
"""
import json
from typing import Dict, List

from jsonschema import ValidationError

from molstyle.shading.properties import Property
from molstyle.style.document import Document
from molstyle.style.problems import Problem, describe, did_you_mean, quoted
from molstyle.style.schema import validator
from molstyle.style.sections import ElementMap, slots

_TYPES = {"integer": "a whole number", "number": "a number", "boolean": "true or false",
          "string": "a text in double quotes", "array": "a list [...]", "object": "an object {...}"}
# Keywords about an object's keys: reported key by key, not as a wrong value.
_STRUCTURAL = {"additionalProperties", "maxProperties", "required"}
_COLOR = 'a colour [r, g, b] of whole numbers 0-255 (or "#rrggbb")'


def _range(low, high, strict_low=None) -> str:
    if strict_low is not None:
        return f" above {strict_low:g}" + (f" and at most {high:g}" if high is not None else "")
    if low is not None and high is not None:
        return f" from {low:g} to {high:g}"
    if low is not None:
        return f" of at least {low:g}"
    return f" of at most {high:g}" if high is not None else ""


def expectation(prop: Property) -> str:
    """What a declared value must be, in words."""
    kind = prop.kind
    if kind == "float":
        return "a number" + _range(prop.min, prop.max)
    if kind == "int":
        return "a whole number" + _range(prop.min, prop.max)
    if kind == "bool":
        return "true or false"
    if kind == "color":
        return _COLOR
    if kind == "float list":
        count = f"{prop.length} numbers" if prop.length else "numbers"
        return f"a list of {count}" + _range(prop.min, prop.max)
    if kind == "choice":
        return "one of " + quoted(prop.choices)
    if kind == "color list":
        return f"a list of {prop.min_items} to {prop.max_items} colours [r, g, b] of whole numbers 0-255"
    if kind == "text":
        return "the name of a shader instance, in double quotes"
    if kind == "text list":
        return f"a list of at most {prop.max_items} shader instance names"
    if kind == "selection":
        return 'a selection object, like {"residue": ["HEM"]}'
    if isinstance(prop, ElementMap):
        return 'an object of element symbols, like {"C": ..., "Cl": ...}'
    return prop.kind


def _schema_expectation(schema: dict) -> str:
    kind = schema.get("type")
    words = _TYPES.get(kind, str(kind))
    if kind in ("integer", "number"):
        words += _range(schema.get("minimum"), schema.get("maximum"), schema.get("exclusiveMinimum"))
    return words


def _declared_message(prop: Property, value) -> str:
    message = f"expected {expectation(prop)}, found {describe(value)}"
    if prop.kind == "choice":
        message += did_you_mean(value, prop.choices)
    return message


def _generic(error: ValidationError, document: Document) -> List[Problem]:
    """A problem that is not about one declared value: structure, keys, lists."""
    path, kind, value, schema = tuple(error.absolute_path), error.validator, error.instance, error.schema
    if kind == "additionalProperties":
        known = list(schema.get("properties", {}))
        return [document.problem(path + (key,), _unknown_key(key, known), at_key=True)
                for key in value if key not in known]
    if kind == "required":
        return [document.problem(path, f"missing {json.dumps(key)}: "
                                 f"{schema['properties'][key].get('description', 'required')}")
                for key in error.validator_value if key not in value]
    if kind == "enum" and path[-1:] == ("shader",):
        names = error.validator_value
        return [document.problem(path, f"unknown shader {describe(value)}{did_you_mean(value, names)}, "
                                 f"the shaders are {', '.join(names)}")]
    if "propertyNames" in error.relative_schema_path:
        return [document.problem(path + (value,), f"{describe(value)} is not an element symbol "
                                 '(written like "C" or "Cl")', at_key=True)]
    return [document.problem(path, _keyword_message(error))]


def _unknown_key(key: str, known: List[str]) -> str:
    hint = did_you_mean(key, known)
    return f"unknown key {json.dumps(key)}{hint}" if hint else \
        f"unknown key {json.dumps(key)}, expected one of {', '.join(known)}"


def _keyword_message(error: ValidationError) -> str:
    kind, value, limit = error.validator, error.instance, error.validator_value
    found = describe(value)
    if kind in ("type", "minimum", "maximum", "exclusiveMinimum", "const"):
        return f"expected {_schema_expectation(error.schema)}, found {found}"
    if kind == "enum":
        return f"expected one of {quoted(limit)}, found {found}{did_you_mean(value, limit)}"
    if kind == "anyOf" and "description" in error.schema:
        return f"expected {error.schema['description']}, found {found}"
    if kind == "maxItems":
        return f"at most {limit} entries are allowed, found {len(value)}"
    if kind == "minItems":
        return f"at least {limit} entries are needed, found {len(value)}"
    if kind == "maxProperties":
        return f"at most {limit} entries are allowed, found {len(value)}"
    if kind == "minLength":
        return "expected a non-empty text, found \"\""
    if kind == "maxLength":
        return f"at most {limit} characters are allowed, found {len(value)}"
    return error.message.replace(";", ",")


def schema_problems(document: Document) -> List[Problem]:
    """Every schema violation in the document, one designer-sized problem each."""
    declared: Dict[tuple, Property] = {slot.path: slot.prop for slot in slots(document.data)}
    problems, done = [], set()
    for error in validator().iter_errors(document.data):
        path = tuple(error.absolute_path)
        # An error inside a declared value (a colour's channel) is about the whole value.
        owner = path if path in declared else path[:-1] if path[:-1] in declared else None
        if owner is not None and owner != path and declared[owner].kind == "selection":
            owner = None   # a mistake inside a selection is about its key, not the whole selection
        structural = error.validator in _STRUCTURAL or "propertyNames" in error.relative_schema_path
        if owner is not None and not structural:
            if owner not in done:
                done.add(owner)
                message = _declared_message(declared[owner], _at(document.data, owner))
                problems.append(document.problem(owner, message))
        else:
            problems.extend(_generic(error, document))
    return problems


def _at(data, path):
    for part in path:
        data = data[part]
    return data
