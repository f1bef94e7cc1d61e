"""Declarations -> controls: what the panel shows for a stylesheet, as plain data.

Every control comes from a declared Property (molstyle/shading for shader
properties, molstyle/style/sections.py for the fixed sections), so a new shader
or a new key appears in the panel with no editor code. The widget follows the
declaration: a slider within a declared range, a drag box where one end is
open, a colour picker, a combo of the declared choices, and so on. `coerce`
brings what a widget gives back inside what the loader accepts.
"""
import json
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

from molstyle.shading.properties import Property
from molstyle.shading.registry import OBJECT, POST, registry
from molstyle.style.rules import thaw
from molstyle.style.sections import (CameraSection, LightSection, MappingSection,
                                     RepresentationSection, RuleSection)

DIGITS = 6                   # significant digits a float keeps (a slider gives float32 noise)
UNBOUNDED_DRAG = 100.0       # drag boxes with an open end still stop somewhere sane


@dataclass
class Control:
    id: str                   # unique and stable: the ImGui id and the undo gesture
    path: tuple               # where StyleDocument.set writes it
    label: str
    prop: Property
    widget: str               # slider, drag, checkbox, color, combo, vector, names, map, selection
    value: object             # the effective value (typed, defaults filled in)
    choices: Tuple[str, ...] = ()
    own: bool = False         # the file itself sets it (so "reset" can remove it)
    optional: bool = False    # None is a value: the key is left out (a rule's "keep")

    @property
    def help(self) -> str:
        return self.prop.help

    @property
    def range(self) -> Tuple[Optional[float], Optional[float]]:
        return self.prop.min, self.prop.max


@dataclass
class Group:
    id: str
    title: str
    controls: List[Control] = field(default_factory=list)
    list_path: Optional[tuple] = None   # an item of this list: remove and reorder buttons
    index: int = 0
    count: int = 0
    shader: Optional[str] = None        # a shader instance: its registry name
    removable: bool = True


def widget_for(prop: Property) -> str:
    kind = prop.kind
    if kind in ("float", "int"):
        return "slider" if prop.min is not None and prop.max is not None else "drag"
    return {"bool": "checkbox", "color": "color", "choice": "combo", "text": "combo",
            "float list": "vector", "text list": "names", "color map": "map",
            "number map": "map", "selection": "selection"}[kind]


def coerce(prop: Property, value):
    """A widget's value as the loader accepts it: in range, the declared type, ascending."""
    if value is None:
        return None
    kind = prop.kind
    if kind == "float":
        return _round(_clamp(float(value), prop))
    if kind == "int":
        return int(round(_clamp(float(value), prop)))
    if kind == "bool":
        return bool(value)
    if kind == "color":
        return [int(round(min(255.0, max(0.0, float(c))))) for c in value][:3]
    if kind == "float list":
        items = [_round(_clamp(float(v), prop)) for v in value]
        return sorted(items) if getattr(prop, "ascending", False) else items
    return thaw(value)


def _clamp(value: float, prop: Property) -> float:
    if prop.min is not None:
        value = max(prop.min, value)
    if prop.max is not None:
        value = min(prop.max, value)
    return value


def _round(value: float) -> float:
    return float(f"{value:.{DIGITS}g}")


def drag_range(prop: Property, value) -> Tuple[float, float]:
    """The bounds a drag box uses: the declared ones, an open end far from the value."""
    lo = prop.min if prop.min is not None else -max(UNBOUNDED_DRAG, abs(float(value or 0)) * 10)
    hi = prop.max if prop.max is not None else max(UNBOUNDED_DRAG, abs(float(value or 0)) * 10)
    return lo, hi


# -- the panel's model ------------------------------------------------------------------

def instance_names(style, kind: str) -> Tuple[str, ...]:
    shaders = registry()
    return tuple(name for name, inst in style.shaders.items()
                 if inst.shader in shaders and shaders[inst.shader].kind == kind)


def _has(data, path) -> bool:
    for key in path:
        if isinstance(data, dict) and key in data:
            data = data[key]
        elif isinstance(data, list) and isinstance(key, int) and key < len(data):
            data = data[key]
        else:
            return False
    return True


def _section_controls(section, prefix: tuple, values, own, style, optional=False) -> List[Control]:
    controls = []
    objects, posts = instance_names(style, OBJECT), instance_names(style, POST)
    for key, prop in section.properties().items():
        path = prefix + (key,)
        value = getattr(values, key) if not isinstance(values, dict) else values.get(key)
        widget = widget_for(prop)
        choices = getattr(prop, "choices", ())
        if prop.kind == "text":
            choices = objects
        elif prop.kind == "text list":
            choices = posts
        controls.append(Control(".".join(map(str, path)), path, key, prop, widget, value,
                                tuple(choices), own=_has(own, path), optional=optional))
    return controls


def shader_group(document, name: str) -> Group:
    style = document.style
    instance = style.shaders[name]
    shader = registry()[instance.shader]
    own = document.own
    group = Group(f"shaders.{name}", name, shader=instance.shader,
                  removable=not _has_instance(document.inherited, name))
    for key, prop in shader.properties().items():
        path = ("shaders", name, "properties", key)
        own_instance = next((i for i in own.get("shaders", []) if i.get("name") == name), {})
        group.controls.append(Control(".".join(path), path, key, prop, widget_for(prop),
                                      instance.properties[key],
                                      own="properties" in own_instance and key in own_instance["properties"]))
    return group


def _has_instance(data, name) -> bool:
    return any(i.get("name") == name for i in data.get("shaders", []))


def panel_model(document) -> List[Group]:
    """Every group of controls the panel shows, in the stylesheet's own order."""
    style, own = document.style, document.own
    groups = [Group("camera", "Camera", _section_controls(CameraSection, ("camera",), style.camera, own, style)),
              Group("representation", "Representation",
                    _section_controls(RepresentationSection, ("representation",), style.representation, own, style)),
              Group("mapping", "Mapping", _section_controls(MappingSection, ("mapping",), style.mapping, own, style))]
    groups += [shader_group(document, name) for name in style.shaders]
    for i, light in enumerate(style.lights):
        groups.append(Group(f"lights.{i}", f"Light {i + 1}: {light.type}, shadow {light.shadow}",
                            _section_controls(LightSection, ("lights", i), light, own, style),
                            list_path=("lights",), index=i, count=len(style.lights)))
    effective_rules = document.effective.get("rules", [])
    for i, rule in enumerate(effective_rules):
        group = Group(f"rules.{i}", f"Rule {i + 1}: {rule_summary(rule)}", list_path=("rules",), index=i,
                      count=len(effective_rules))
        group.controls = _section_controls(RuleSection, ("rules", i), rule, own, style, optional=True)
        for control in group.controls:
            if control.label == "select":
                control.optional = False
                control.value = rule.get("select", {})
        groups.append(group)
    return groups


def rule_summary(rule: dict, limit: int = 26) -> str:
    """A rule in a few words for its header: what it selects and what it gives."""
    select = json.dumps(thaw(rule.get("select", {})), separators=(",", ":"))
    gives = ", ".join(k for k in rule if k != "select")
    text = f"{select} -> {gives or 'nothing yet'}"
    return text if len(text) <= limit else text[:limit - 3] + "..."


def new_light() -> dict:
    """A light added with the + button: the declared defaults, written out."""
    return {key: thaw(prop.default) for key, prop in LightSection.properties().items()
            if key in ("type", "position", "color", "intensity", "shadow", "strength", "movable")}


def new_instance_name(style, shader: str) -> str:
    base = shader.replace("Post", "").lower() or "shader"
    n = 1
    while f"{base}{n}" in style.shaders:
        n += 1
    return f"{base}{n}"
