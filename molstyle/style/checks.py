"""What the schema cannot say: order within a list, unique names, references.

`file_problems` runs on each file after its schema check, with that file's
paths. `mapping_problems` runs on the merged stylesheet (after "extends"),
because a mapping may name an instance that a parent file defines.
"""
import json
from typing import Callable, Dict, List

from molstyle.shading.registry import OBJECT, POST, registry
from molstyle.style.document import Document
from molstyle.style.problems import Problem, did_you_mean
from molstyle.style.rules import rule_instances
from molstyle.style.sections import slots

DEFAULT_INSTANCE = "default"   # an instance of DEFAULT_SHADER unless the stylesheet defines it
DEFAULT_SHADER = "default"


def file_problems(document: Document) -> List[Problem]:
    problems = []
    for slot in slots(document.data):
        check = getattr(slot.prop, "check", None)
        message = check(slot.container[slot.key]) if check else None
        if message:
            problems.append(document.problem(slot.path, message))
    first: Dict[str, int] = {}
    for i, instance in enumerate(document.data.get("shaders", [])):
        name = instance["name"]
        if name in first:
            problems.append(document.problem(("shaders", i, "name"),
                            f"{json.dumps(name)} is already the name of shaders[{first[name]}], "
                            "instance names must be unique"))
        first.setdefault(name, i)
    return problems


def shaderless_problems(documents) -> List[Problem]:
    """Instances without `shader` that no extended stylesheet gives one (see merge.py)."""
    shaders = ", ".join(registry())
    problems = []
    for depth, doc in enumerate(documents):   # child first: the later ones are its parents
        inherited = [inst.get("name") for parent in documents[depth + 1:]
                     for inst in parent.data.get("shaders", []) if isinstance(inst, dict)]
        for i, inst in enumerate(doc.data.get("shaders", [])):
            if isinstance(inst, dict) and "shader" not in inst:
                name = inst.get("name")
                problems.append(doc.problem(("shaders", i), f"shader instance {json.dumps(name)} has no "
                                f"\"shader\": give one ({shaders}), or the name of an instance of the "
                                f"stylesheet it extends{did_you_mean(name, inherited)}"))
    return problems


def _shaders_of(kind: str) -> str:
    names = [name for name, cls in registry().items() if cls.kind == kind]
    return ", ".join(names[:-1]) + " or " + names[-1]


_WANTS = {OBJECT: "an object shader instance ({})", POST: "a post effect instance ({})"}
_IS = {OBJECT: "an object shader instance", POST: "a post effect instance"}


def mapping_problems(data: dict, problem: Callable[[tuple, str], Problem]) -> List[Problem]:
    """Every mapping entry that names no instance, or one of the wrong kind."""
    instances = {inst["name"]: inst["shader"] for inst in data.get("shaders", [])}
    mapping = data.get("mapping", {})
    wanted = [(("mapping", key), mapping.get(key, DEFAULT_INSTANCE), OBJECT) for key in ("atom", "connector")]
    wanted += [(("mapping", "post_effects", i), name, POST)
               for i, name in enumerate(mapping.get("post_effects", []))]
    wanted += [(("rules", i, key), rule[key], OBJECT)
               for i, rule in enumerate(data.get("rules", [])) for key in ("atom", "connector") if key in rule]
    problems = []
    for path, name, kind in wanted:
        message = _reference_message(path, name, kind, instances)
        if message:
            problems.append(problem(path, message))
    return problems


def _reference_message(path, name, kind, instances: Dict[str, str]):
    slot = next(part for part in reversed(path) if isinstance(part, str))   # "atom", "post_effects"
    if name not in instances:
        if name == DEFAULT_INSTANCE and kind == OBJECT:
            return None
        defined = ", ".join(json.dumps(n) for n in instances) or "none"
        return (f"{slot} names shader instance {json.dumps(name)}, which the stylesheet does not define"
                f"{did_you_mean(name, instances)} (its instances: {defined})")
    shader = instances[name]
    found = registry()[shader].kind
    if found == kind:
        return None
    return (f"{slot} needs {_WANTS[kind].format(_shaders_of(kind))}, but {json.dumps(name)} is "
            f"{_IS[found]} (shader {shader})")


def unused_instances(data: dict) -> List[str]:
    mapping = data.get("mapping", {})
    used = {mapping.get("atom", DEFAULT_INSTANCE), mapping.get("connector", DEFAULT_INSTANCE),
            *mapping.get("post_effects", []), *rule_instances(data.get("rules", []))}
    return [inst["name"] for inst in data.get("shaders", []) if inst["name"] not in used]


def unseen_warnings(data: dict, documents) -> List[str]:
    """A warning for each property a stylesheet sets that its instance cannot show
    (the shader's `unseen`), naming where visible lines come from if anywhere."""
    instances = {inst["name"]: inst for inst in data.get("shaders", [])}
    edges = [json.dumps(name) for name in data.get("mapping", {}).get("post_effects", [])
             if instances.get(name, {}).get("shader") == "edgePost"]
    source = (f"; the lines you see come from the edgePost instance {', '.join(edges)} in "
              f"mapping.post_effects (its edge_color is their colour)") if edges else ""
    warnings = []
    for inst in data.get("shaders", []):
        cls, given = registry()[inst["shader"]], inst.get("properties", {})
        if cls.kind != OBJECT:
            continue
        for prop, why in cls.unseen({**cls.defaults(), **given}).items():
            if prop in given:
                doc, path = _owner(documents, inst["name"], prop)
                warnings.append(str(doc.problem(path, f"no effect: {why}{source}",
                                                at_key=True).as_warning()))
    return warnings


def _owner(documents, name: str, prop: str):
    """The nearest file (child first) that sets `prop` on instance `name`, and its path there."""
    for doc in documents:
        for i, inst in enumerate(doc.data.get("shaders", [])):
            if inst.get("name") == name and prop in inst.get("properties", {}):
                return doc, ("shaders", i, "properties", prop)
    return documents[0], ("shaders",)
