"""Near-misses with one obvious meaning, repaired before validation, with a warning.

A designer writes "true" for true, 4.0 for 4, "Soft" for "soft" (or "Toon"
for the shader "toon"), a colour as "#ff8800" or as 0-1 floats. Each has
exactly one sensible reading, so it is accepted and the warning says how it
was read. Anything that could mean two things (a colour
[1, 0, 0]: 0-255 near-black or 0-1 red?) is left alone for the schema to reject,
or, being valid as written, taken as written.
"""
import json
import re
from typing import Callable, Dict, List, Optional, Tuple

from molstyle.shading.registry import registry
from molstyle.style.document import Document
from molstyle.style.problems import describe
from molstyle.style.sections import slots

_HEX = re.compile(r"^#([0-9a-fA-F]{3}|[0-9a-fA-F]{6})$")

Repair = Optional[Tuple[object, str]]    # (new value, how it was read) or None


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _bool(value) -> Repair:
    if isinstance(value, str) and value.strip().lower() in ("true", "false"):
        read = value.strip().lower() == "true"
        return read, f"read as {str(read).lower()} (write it without quotes)"
    return None


def _int(value) -> Repair:
    if isinstance(value, float) and value.is_integer():
        return int(value), f"read as {int(value)} (a whole number is expected)"
    return None


def _color(value) -> Repair:
    if isinstance(value, str) and _HEX.match(value.strip()):
        digits = _HEX.match(value.strip()).group(1)
        if len(digits) == 3:
            digits = "".join(d * 2 for d in digits)
        rgb = [int(digits[i:i + 2], 16) for i in (0, 2, 4)]
        return rgb, f"read as {rgb}"
    if not (isinstance(value, list) and len(value) == 3 and all(_number(c) for c in value)):
        return None
    if all(0 <= c <= 1 for c in value) and any(isinstance(c, float) for c in value) \
            and not all(c == 0 for c in value):
        rgb = [round(c * 255) for c in value]
        return rgb, f"read as 0-1 values, that is {rgb} (colours are 0-255)"
    if all(isinstance(c, int) or c.is_integer() for c in value) and any(isinstance(c, float) for c in value):
        rgb = [int(c) for c in value]
        return rgb, f"read as {rgb} (colour channels are whole numbers 0-255)"
    return None


def _word(value, choices) -> Repair:
    """A word from a fixed set written in another case: "Soft" for "soft"."""
    if not isinstance(value, str) or value in choices:
        return None
    same = [choice for choice in choices if choice.lower() == value.strip().lower()]
    return (same[0], f"read as {json.dumps(same[0])} (these names are case-sensitive)") if len(same) == 1 else None


_REPAIRS: Dict[str, Callable[[object], Repair]] = {"bool": _bool, "int": _int, "color": _color}


def repair(document: Document) -> List[str]:
    """Repair near-misses in document.data in place; one warning line for each."""
    warnings = []

    def fixed(path, container, key, found) -> None:
        value = container[key]
        container[key] = found[0]
        warnings.append(str(document.problem(path, f"{describe(value)} {found[1]}").as_warning()))

    shaders = document.data.get("shaders") if isinstance(document.data, dict) else None
    for i, instance in enumerate(shaders if isinstance(shaders, list) else ()):
        found = _word(instance.get("shader"), list(registry())) if isinstance(instance, dict) else None
        if found is not None:   # before the slots: the properties are then those of the shader meant
            fixed(("shaders", i, "shader"), instance, "shader", found)
    for slot in list(slots(document.data)):
        value = slot.container[slot.key]
        if slot.prop.kind == "choice":
            found = _word(value, slot.prop.choices)
        else:
            fix = _REPAIRS.get(slot.prop.kind)
            found = fix(value) if fix else None
        if found is not None:
            fixed(slot.path, slot.container, slot.key, found)
    return warnings
