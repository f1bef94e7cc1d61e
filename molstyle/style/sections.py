"""The fixed stylesheet sections, declared once like shader properties.

Each section lists its keys as Property objects (type, range, one-line help);
the defaults come from the Style dataclasses in model.py, so the two cannot
drift apart. The schema, the near-miss repair, the error messages and the typed
Style are all derived from these declarations and the shader registry.
"""
from dataclasses import MISSING, fields
from typing import Dict, Iterator, NamedTuple

from molstyle.shading.properties import (Bool, Color, Float, FloatList, Int, Option, Property,
                                        Selection)
from molstyle.shading.registry import registry
from molstyle.style.model import (MODES, CameraSettings, LightSettings, Representation, Rule,
                                  ShaderMapping)

NAME_LENGTH = 64
MAX_SHADERS = 64
MAX_LIGHTS = 8
MAX_POST_EFFECTS = 16
MAX_ELEMENTS = 128
MAX_RULES = 64
ELEMENT_SYMBOL = "^[A-Z][a-z]{0,2}$"


def _defaults(model) -> Dict[str, object]:
    return {f.name: f.default if f.default is not MISSING else f.default_factory()
            for f in fields(model)}


def Choice(default, choices, *, help: str) -> Option:
    """One of a fixed set of words, read in Python only (no uniform)."""
    return Option(default, choices, help=help, uniform=False)


class Text(Property):
    """The name of a shader instance."""

    kind = "text"

    def __init__(self, default: str, *, help: str):
        super().__init__(default, help=help, uniform=False)

    def json_schema(self) -> dict:
        return {"type": "string", "minLength": 1, "maxLength": NAME_LENGTH,
                "default": self.default, "description": self.help}


class Names(Property):
    """An ordered list of shader instance names."""

    kind = "text list"

    def __init__(self, default, *, help: str, max_items: int):
        super().__init__(tuple(default), help=help, uniform=False)
        self.max_items = max_items

    def range_text(self) -> str:
        return f"at most {self.max_items}"

    def json_schema(self) -> dict:
        return {"type": "array", "maxItems": self.max_items, "default": list(self.default),
                "items": {"type": "string", "minLength": 1, "maxLength": NAME_LENGTH},
                "description": self.help}


class ElementMap(Property):
    """Element symbol -> value; `entry` is the declared property of each value."""

    def __init__(self, entry: Property, *, help: str):
        super().__init__({}, help=help, uniform=False)
        self.entry = entry

    def range_text(self) -> str:
        return self.entry.range_text()

    def json_schema(self) -> dict:
        value = self.entry.json_schema()
        value.pop("default", None)
        return {"type": "object", "propertyNames": {"pattern": ELEMENT_SYMBOL},
                "maxProperties": MAX_ELEMENTS, "additionalProperties": value,
                "default": {}, "description": self.help}


class ColorMap(ElementMap):
    kind = "color map"

    def __init__(self, *, help: str):
        super().__init__(Color((0, 0, 0), help="element colour [r, g, b], 0-255"), help=help)


class NumberMap(ElementMap):
    kind = "number map"

    def __init__(self, *, help: str, min: float, max: float):
        super().__init__(Float(1.0, min=min, max=max, help="element radius in angstrom"), help=help)


class Section:
    """A fixed object section of the stylesheet; subclasses declare its keys."""

    key = ""        # the stylesheet key
    model = None    # the Style dataclass it becomes
    summary = ""

    @classmethod
    def properties(cls) -> Dict[str, Property]:
        return {name: value for name, value in vars(cls).items() if isinstance(value, Property)}


_CAMERA = _defaults(CameraSettings)
_MAPPING = _defaults(ShaderMapping)
_LIGHT = _defaults(LightSettings)
_REPR = _defaults(Representation)


class CameraSection(Section):
    key, model = "camera", CameraSettings
    summary = "how the molecule is viewed"
    orthographic = Bool(_CAMERA["orthographic"], help="true: parallel projection (equal atoms look equal at any depth)")
    bgcolor = Color(_CAMERA["bgcolor"], help="background colour [r, g, b], 0-255")
    fov = Float(_CAMERA["fov"], min=5.0, max=120.0, help="vertical field of view in degrees (perspective only)")
    margin = Float(_CAMERA["margin"], min=1.0, max=4.0, help="framing margin: the visible atoms' outline fills 1/margin of the image height or width, whichever is tighter")


class MappingSection(Section):
    key, model = "mapping", ShaderMapping
    summary = "which shader instance draws what"
    atom = Text(_MAPPING["atom"], help="shader instance (an object shader) that draws the atoms")
    connector = Text(_MAPPING["connector"], help="shader instance (an object shader) that draws the bonds")
    post_effects = Names(_MAPPING["post_effects"], max_items=MAX_POST_EFFECTS,
                         help="post effect instances, applied first to last")


class LightSection(Section):
    key, model = "lights", LightSettings
    max_items = MAX_LIGHTS
    summary = "one light; a stylesheet with lights replaces the default lights"
    type = Choice(_LIGHT["type"], ("point", "directional"), help="point: shines from position; directional: from position toward the centre")
    position = FloatList(_LIGHT["position"], length=3, min=-1000.0, max=1000.0,
                         help="[x, y, z] in angstrom: x right, y up, z toward the viewer")
    color = Color(_LIGHT["color"], help="light colour [r, g, b], 0-255")
    intensity = Float(_LIGHT["intensity"], min=0.0, max=10.0, help="brightness multiplier")
    shadow = Choice(_LIGHT["shadow"], ("none", "hard", "soft"), help="whether the light casts shadows, and their edge")
    strength = Float(_LIGHT["strength"], min=0.0, max=1.0, help="shadow darkness: 0 invisible, 1 black")
    movable = Bool(_LIGHT["movable"], help="true: moves with the camera; false: fixed to the molecule")
    shadow_map_size = Int(_LIGHT["shadow_map_size"], min=256, max=8192, help="shadow map texels per side")


class RepresentationSection(Section):
    key, model = "representation", Representation
    summary = "how atoms and bonds become spheres and cylinders, and polymers a cartoon"
    atom_radius = Choice(_REPR["atom_radius"], ("covalent", "vdw"), help="which radius table sizes the atoms")
    atom_scale = Float(_REPR["atom_scale"], min=0.01, max=4.0, help="sphere radius = table radius * atom_scale (1 with vdw: space-filling)")
    bond_radius = Float(_REPR["bond_radius"], min=0.0, max=2.0, help="cylinder radius in angstrom (0 hides the bonds)")
    bond_coloring = Choice(_REPR["bond_coloring"], ("split", "uniform"), help="split: each half after its atom; uniform: bond_color")
    bond_color = Color(_REPR["bond_color"], help="bond colour [r, g, b] when bond_coloring is uniform")
    element_colors = ColorMap(help='colours by element symbol, e.g. {"C": [80, 80, 80]}, over the CPK palette')
    element_radii = NumberMap(min=0.05, max=5.0, help='radii in angstrom by element symbol, before atom_scale')
    geometry = Choice(_REPR["geometry"], ("auto", "mesh", "impostor"),
                      help="impostor: ray-cast spheres and cylinders, exact and the fastest on "
                           "every size measured; mesh: triangle meshes; auto: impostors")
    mode = Choice(_REPR["mode"], MODES,
                  help="how atoms are drawn: ball-and-stick; spacefill (van der Waals spheres, no "
                       "bonds); licorice (sticks, atoms the bond radius); cartoon (polymer chains as "
                       "tube, helix ribbons and strand arrows; other atoms not drawn); hidden")
    cartoon_coloring = Choice(_REPR["cartoon_coloring"], ("chain", "secondary", "rainbow", "uniform"),
                              help="cartoon colour: by chain, by secondary structure (helix_color, "
                                   "strand_color, coil_color), rainbow N to C in each chain, or cartoon_color")
    cartoon_color = Color(_REPR["cartoon_color"], help="cartoon colour [r, g, b] when cartoon_coloring is uniform")
    helix_color = Color(_REPR["helix_color"], help="helices' colour when cartoon_coloring is secondary")
    strand_color = Color(_REPR["strand_color"], help="strands' colour when cartoon_coloring is secondary")
    coil_color = Color(_REPR["coil_color"], help="coil's colour when cartoon_coloring is secondary")
    tube_radius = Float(_REPR["tube_radius"], min=0.05, max=2.0, help="cartoon tube (coil) radius in angstrom")
    helix_width = Float(_REPR["helix_width"], min=0.2, max=6.0, help="helix ribbon width in angstrom")
    helix_thickness = Float(_REPR["helix_thickness"], min=0.05, max=2.0, help="helix ribbon thickness in angstrom")
    strand_width = Float(_REPR["strand_width"], min=0.2, max=6.0,
                         help="strand width in angstrom (the arrow head is 1.5 times wider)")
    strand_thickness = Float(_REPR["strand_thickness"], min=0.05, max=2.0, help="strand thickness in angstrom")


class RuleSection(Section):
    """Style rules (docs/rules.md); built by molstyle.style.rules, not by defaults."""
    key, model = "rules", Rule
    max_items = MAX_RULES
    required = ("select",)
    summary = ("one style rule: the atoms `select` picks get what the rule gives; "
               "rules apply in order, later ones win")
    select = Selection(help='which atoms, e.g. {"residue": ["HEM"]} or {"not": {"protein": true}}')
    atom = Text(None, help="object-shader instance that draws the selected atoms")
    connector = Text(None, help="object-shader instance that draws the half-bonds at the selected atoms")
    color = Color(None, help="colour [r, g, b], 0-255, of the selected atoms (and their bond halves)")
    radius_scale = Float(None, min=0.01, max=10.0, help="multiplies the selected atoms' radii")
    visible = Bool(None, help="false hides the selected atoms and every bond that touches them")
    representation = Choice(None, MODES, help="how the selected atoms are drawn (representation.mode's choices)")


OBJECT_SECTIONS = (CameraSection, MappingSection, RepresentationSection)   # a single object each
LIST_SECTIONS = (LightSection, RuleSection)                   # a list of objects each


class Slot(NamedTuple):
    """A declared value present in a document: where it is and what it must be."""

    path: tuple
    prop: Property
    container: object   # the dict holding it, so a repair can replace it
    key: str


def slots(data) -> Iterator[Slot]:
    """Every declared value present in a parsed stylesheet, wherever the structure allows."""
    if not isinstance(data, dict):
        return
    for section in OBJECT_SECTIONS:
        yield from _object_slots((section.key,), section.properties(), data.get(section.key))
    for section in LIST_SECTIONS:
        items = data.get(section.key)
        for i, item in enumerate(items if isinstance(items, list) else ()):
            yield from _object_slots((section.key, i), section.properties(), item)
    shaders = data.get("shaders")
    for i, instance in enumerate(shaders if isinstance(shaders, list) else ()):
        shader = instance.get("shader") if isinstance(instance, dict) else None
        if isinstance(shader, str) and shader in registry():
            yield from _object_slots(("shaders", i, "properties"),
                                     registry()[shader].properties(), instance.get("properties"))


def _object_slots(path, props, obj) -> Iterator[Slot]:
    if not isinstance(obj, dict):
        return
    for key, value in obj.items():
        prop = props.get(key)
        if prop is None:
            continue
        yield Slot(path + (key,), prop, obj, key)
        if isinstance(prop, ElementMap) and isinstance(value, dict):
            for symbol in value:
                yield Slot(path + (key, symbol), prop.entry, value, symbol)
