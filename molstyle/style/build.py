"""A valid, merged stylesheet -> the immutable, typed, fully defaulted Style.

Every omitted key takes its declared default; every shader instance holds every
property its shader declares. Values become plain immutable Python types:
floats, ints, bools, tuples, read-only mappings.
"""
from typing import Mapping, Sequence

from molstyle.shading.properties import Property
from molstyle.shading.registry import registry
from molstyle.style.checks import DEFAULT_INSTANCE, DEFAULT_SHADER
from molstyle.style.model import ShaderInstance, Style, frozen_map
from molstyle.style.rules import build_rules, freeze, rule_instances
from molstyle.style.sections import (CameraSection, LightSection, MappingSection,
                                     RepresentationSection, Section)

_TYPED = {
    "float": float,
    "int": int,
    "bool": bool,
    "color": lambda v: tuple(int(c) for c in v),
    "float list": lambda v: tuple(float(x) for x in v),
    "color list": lambda v: tuple(tuple(int(c) for c in rgb) for rgb in v),
    "choice": str,
    "text": str,
    "text list": lambda v: tuple(str(x) for x in v),
    "color map": lambda v: frozen_map({k: tuple(int(c) for c in rgb) for k, rgb in v.items()}),
    "number map": lambda v: frozen_map({k: float(x) for k, x in v.items()}),
    "selection": lambda v: None if v is None else freeze(v),
}


def typed(prop: Property, value):
    return _TYPED[prop.kind](value)


def _values(props: Mapping[str, Property], given: Mapping) -> dict:
    return {name: typed(prop, given.get(name, prop.default)) for name, prop in props.items()}


def _section(section: Section, given: Mapping):
    return section.model(**_values(section.properties(), given))


def _instance(given: Mapping) -> ShaderInstance:
    shader = registry()[given["shader"]]
    props = _values(shader.properties(), given.get("properties", {}))
    return ShaderInstance(given["name"], given["shader"], frozen_map(props))


def build_style(data: Mapping, *, name: str, source: str, warnings: Sequence[str] = ()) -> Style:
    mapping = _section(MappingSection, data.get("mapping", {}))
    shaders = {inst["name"]: _instance(inst) for inst in data.get("shaders", [])}
    rules = build_rules(data.get("rules", []))
    used = (mapping.atom, mapping.connector, *rule_instances(rules))
    if DEFAULT_INSTANCE in used and DEFAULT_INSTANCE not in shaders:
        shaders[DEFAULT_INSTANCE] = _instance({"name": DEFAULT_INSTANCE, "shader": DEFAULT_SHADER})
    return Style(
        name=name,
        source=source,
        description=data.get("description", ""),
        camera=_section(CameraSection, data.get("camera", {})),
        shaders=frozen_map(shaders),
        mapping=mapping,
        lights=tuple(_section(LightSection, light) for light in data.get("lights", [])),
        representation=_section(RepresentationSection, data.get("representation", {})),
        rules=rules,
        warnings=tuple(warnings),
    )
