"""How a stylesheet that `extends` another combines with it (README "extends").

Objects merge key by key, all the way down; lists replace (a child's lights or
post_effects are the whole list); shader instances merge by name: a child's
instance with a parent's name and the same shader (or no `shader`: it keeps the
parent's) overrides just the properties it gives; with another shader it
replaces the parent's instance where it stood. `description` is not inherited.
"""
import copy

_OWN_KEYS = ("extends", "$schema")   # about the file itself, never inherited
_NOT_INHERITED = _OWN_KEYS + ("description",)   # a child says what it is itself


def inherit_shaders(child: dict, parent: dict) -> bool:
    """Give each child instance without `shader` the shader of the parent's instance
    of that name (in place), so it is checked as that shader's; True if any was."""
    shaders = {inst.get("name"): inst.get("shader") for inst in parent.get("shaders", [])
               if isinstance(inst, dict)}
    changed = False
    for inst in child.get("shaders", []):
        if isinstance(inst, dict) and "shader" not in inst and shaders.get(inst.get("name")):
            inst["shader"] = shaders[inst["name"]]
            changed = True
    return changed


def merge_objects(parent: dict, child: dict) -> dict:
    merged = copy.deepcopy(parent)
    for key, value in child.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge_objects(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def merge_instances(parent: list, child: list) -> list:
    merged = copy.deepcopy(parent)
    where = {inst["name"]: i for i, inst in enumerate(merged)}
    for inst in child:
        i = where.get(inst["name"])
        if i is None:
            where[inst["name"]] = len(merged)
            merged.append(copy.deepcopy(inst))
        elif merged[i].get("shader") == inst.get("shader", merged[i].get("shader")):
            merged[i] = merge_objects(merged[i], inst)
        else:
            merged[i] = copy.deepcopy(inst)
    return merged


def merge_stylesheets(parent: dict, child: dict) -> dict:
    """The child stylesheet over its parent; both already valid on their own."""
    own = {key: value for key, value in child.items() if key not in _OWN_KEYS and key != "shaders"}
    merged = merge_objects({k: v for k, v in parent.items() if k not in _NOT_INHERITED}, own)
    if "shaders" in child:
        merged["shaders"] = merge_instances(parent.get("shaders", []), child["shaders"])
    return merged
