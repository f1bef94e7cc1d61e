"""Style rules and atom selections in the stylesheet: their schema and their typed form.

The selection language itself lives in molstyle.molecule.selection (KEYS lists
every key with the kind of value it takes); the schema here is derived from
KEYS, so a new selection key is valid, documented and spell-checked ("did you
mean") without touching this module. The rule keys are declared in
sections.RuleSection like every other section. References from rules to shader
instances are checked with the mapping's (checks.py).
"""
import json
from types import MappingProxyType
from typing import Iterable, Mapping, Tuple

from molstyle.molecule.selection import KEYS
from molstyle.shading.properties import SELECTION_REF
from molstyle.style.model import Rule, frozen_map

MAX_VALUES = 4096          # names or ranges in one selection key
MAX_INNER = 64             # selections inside one "any" / "all"
MAX_TERMS = 512            # selections and their keys in all the rules: each costs one pass over the atoms
NAME_LENGTH = 16           # element, residue, chain and atom names are short


def _value_schema(kind: str, help: str) -> dict:
    ref = {"$ref": SELECTION_REF}
    if kind == "strings":
        return {"type": "array", "maxItems": MAX_VALUES, "description": help,
                "items": {"type": "string", "minLength": 1, "maxLength": NAME_LENGTH}}
    if kind == "ranges":
        pair = {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2}
        return {"type": "array", "maxItems": MAX_VALUES, "description": help,
                "items": {"anyOf": [{"type": "integer"}, pair],
                          "description": "a whole number or an inclusive [first, last] pair"}}
    if kind == "flag":
        return {"type": "boolean", "description": help}
    if kind == "selection":
        return {**ref, "description": help}
    if kind == "selections":
        return {"type": "array", "maxItems": MAX_INNER, "items": ref, "description": help}
    raise ValueError(f"selection key kind {kind!r} has no schema")


def selection_schema() -> dict:
    """The `$defs/selection` object: every key of the selection language, all optional."""
    return {"type": "object", "additionalProperties": False,
            "properties": {key: _value_schema(kind, help) for key, (kind, help) in KEYS.items()},
            "description": "an atom selection: every key given must hold; {} selects every atom"}


def selection_terms(data) -> int:
    """Selection objects plus their keys, in every rule (nested ones too): what applying
    the rules costs, in passes over the atoms. Any JSON shape is taken; odd parts are skipped."""
    rules = data.get("rules") if isinstance(data, dict) else None
    stack = [rule.get("select") for rule in rules if isinstance(rule, dict)] if isinstance(rules, list) else []
    terms = 0
    while stack:
        selection = stack.pop()
        if not isinstance(selection, dict):
            continue
        terms += 1 + len(selection)
        stack.append(selection.get("not"))
        for key in ("any", "all"):
            inner = selection.get(key)
            stack.extend(inner if isinstance(inner, list) else ())
    return terms


# -- the typed form -------------------------------------------------------------------------

def freeze(value):
    """JSON value -> immutable: objects become read-only mappings, lists tuples."""
    if isinstance(value, (dict, MappingProxyType)):
        return frozen_map({key: freeze(inner) for key, inner in value.items()})
    if isinstance(value, (list, tuple)):
        return tuple(freeze(inner) for inner in value)
    return value


def thaw(value):
    """The inverse of freeze: plain JSON data again."""
    if isinstance(value, Mapping):
        return {key: thaw(inner) for key, inner in value.items()}
    if isinstance(value, tuple):
        return [thaw(inner) for inner in value]
    return value


def selection_key(selection) -> str:
    """A hashable, order-independent identity of a selection (for caching masks)."""
    return json.dumps(thaw(selection), sort_keys=True)


def build_rule(given: Mapping) -> Rule:
    color = given.get("color")
    scale = given.get("radius_scale")
    visible = given.get("visible")
    return Rule(select=freeze(given.get("select", {})),
                atom=given.get("atom"), connector=given.get("connector"),
                color=None if color is None else tuple(int(c) for c in color),
                radius_scale=None if scale is None else float(scale),
                visible=None if visible is None else bool(visible),
                representation=given.get("representation"))


def build_rules(given: Iterable[Mapping]) -> Tuple[Rule, ...]:
    return tuple(build_rule(rule) for rule in given)


def rule_instances(rules: Iterable[Mapping]) -> Tuple[str, ...]:
    """Every shader instance name the rules use (JSON rules or Rule objects)."""
    names = []
    for rule in rules:
        for key in ("atom", "connector"):
            name = rule.get(key) if isinstance(rule, Mapping) else getattr(rule, key)
            if name is not None and name not in names:
                names.append(name)
    return tuple(names)
