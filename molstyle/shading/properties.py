"""Shader properties, declared once: type, default, range, one-line help.

The JSON Schema of a shader's `properties`, its defaults, the uniform upload
(`u_<name>`) and the designer's listing are all derived from these objects.
Unit conversions (0-255 colours to linear floats) happen here, never in GLSL.
"""
from typing import Any, Optional, Sequence


def srgb_to_linear(channel_0_255: float) -> float:
    c = channel_0_255 / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


class Property:
    """One declared property. `name` is filled in from the class attribute name."""

    kind = "?"

    def __init__(self, default: Any, *, help: str, min: Optional[float] = None,
                 max: Optional[float] = None, uniform: bool = True):
        self.default = default
        self.help = help
        self.min = min
        self.max = max
        self.uniform = uniform  # False: used in Python only (e.g. a pass count)
        self.name = ""

    def __set_name__(self, owner, name):
        self.name = name

    @property
    def uniform_name(self) -> str:
        return f"u_{self.name}"

    def range_text(self) -> str:
        if self.min is None and self.max is None:
            return ""
        lo = "" if self.min is None else f"{self.min:g}"
        hi = "" if self.max is None else f"{self.max:g}"
        return f"{lo}..{hi}"

    def _bounds(self, schema: dict) -> dict:
        if self.min is not None:
            schema["minimum"] = self.min
        if self.max is not None:
            schema["maximum"] = self.max
        return schema

    def json_schema(self) -> dict:
        raise NotImplementedError

    def to_uniform(self, value):
        """The value as the GL uniform wants it."""
        return value


class Float(Property):
    kind = "float"

    def json_schema(self) -> dict:
        return self._bounds({"type": "number", "default": self.default,
                             "description": self.help})

    def to_uniform(self, value):
        return float(value)


class Int(Property):
    kind = "int"

    def json_schema(self) -> dict:
        return self._bounds({"type": "integer", "default": self.default,
                             "description": self.help})

    def to_uniform(self, value):
        return int(value)


class Bool(Property):
    kind = "bool"

    def json_schema(self) -> dict:
        return {"type": "boolean", "default": self.default, "description": self.help}

    def to_uniform(self, value):
        return bool(value)


class Color(Property):
    """An [r, g, b] colour, 0-255 in the stylesheet, linear 0-1 floats in GLSL."""

    kind = "color"

    def __init__(self, default: Optional[Sequence[int]], *, help: str, uniform: bool = True):
        super().__init__(None if default is None else tuple(default), help=help, min=0, max=255,
                         uniform=uniform)

    def json_schema(self) -> dict:
        return color_schema(self.help, self.default)

    def to_uniform(self, value):
        return tuple(srgb_to_linear(c) for c in value)


class FloatList(Property):
    """A list of floats; `length` fixes how many, `ascending` requires order."""

    kind = "float list"

    def __init__(self, default: Sequence[float], *, help: str, length: Optional[int] = None,
                 min: Optional[float] = None, max: Optional[float] = None,
                 ascending: bool = False, uniform: bool = True):
        super().__init__(tuple(default), help=help, min=min, max=max, uniform=uniform)
        self.length = length
        self.ascending = ascending

    def json_schema(self) -> dict:
        items = self._bounds({"type": "number"})
        schema = {"type": "array", "items": items, "default": list(self.default),
                  "description": self.help}
        if self.length is not None:
            schema["minItems"] = schema["maxItems"] = self.length
        return schema

    def check(self, value) -> Optional[str]:
        """What is wrong with a value that the schema cannot say, or None."""
        if self.ascending and any(b < a for a, b in zip(value, value[1:])):
            return f"must be in ascending order, found {list(value)}"
        return None

    def to_uniform(self, value):
        return tuple(float(v) for v in value)


class Option(Property):
    """One of a fixed set of words; a shader gets the word's index (an int uniform).
    Stylesheet sections use it with uniform=False (style/sections.py: Choice)."""

    kind = "choice"

    def __init__(self, default: str, choices: Sequence[str], *, help: str, uniform: bool = True):
        super().__init__(default, help=help, uniform=uniform)
        self.choices = tuple(choices)

    def range_text(self) -> str:
        return " | ".join(self.choices)

    def json_schema(self) -> dict:
        return {"type": "string", "enum": list(self.choices), "default": self.default,
                "description": self.help}

    def to_uniform(self, value):
        return self.choices.index(value)


class ColorList(Property):
    """A short list of [r, g, b] colours (a ramp's stops), 0-255 in the stylesheet.

    The shader gets `vec4 u_<name>[max_items]`: linear colours with w = 1, then
    unused entries (0, 0, 0, 0), so it can count the stops itself."""

    kind = "color list"

    def __init__(self, default: Sequence[Sequence[int]], *, help: str, min_items: int = 1,
                 max_items: int = 8):
        super().__init__(tuple(tuple(c) for c in default), help=help)
        self.min_items, self.max_items = min_items, max_items

    def range_text(self) -> str:
        return f"{self.min_items}..{self.max_items} colours"

    def json_schema(self) -> dict:
        return {"type": "array", "items": color_schema("a colour stop [r, g, b], 0-255"),
                "minItems": self.min_items, "maxItems": self.max_items,
                "default": [list(c) for c in self.default], "description": self.help}

    def to_uniform(self, value):
        stops = [(*(srgb_to_linear(c) for c in rgb), 1.0) for rgb in value]
        return tuple(stops + [(0.0, 0.0, 0.0, 0.0)] * (self.max_items - len(stops)))


# The stylesheet schema defines the selection language once (molstyle/style/rules.py).
SELECTION_REF = "#/$defs/selection"


class Selection(Property):
    """An atom selection (molstyle.molecule.selection), e.g. {"residue": ["HEM"]}; None: none given."""

    kind = "selection"

    def __init__(self, *, help: str):
        super().__init__(None, help=help, uniform=False)

    def range_text(self) -> str:
        return "see docs/rules.md"

    def json_schema(self) -> dict:
        return {"$ref": SELECTION_REF, "description": self.help}


def color_schema(description: str, default=None) -> dict:
    schema = {"type": "array", "items": {"type": "integer", "minimum": 0, "maximum": 255},
              "minItems": 3, "maxItems": 3, "description": description}
    if default is not None:
        schema["default"] = list(default)
    return schema
