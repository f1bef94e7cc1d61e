"""Generated stylesheets: valid ones load with their values; mutated ones fail cleanly.

The generator is derived from the same declarations as the schema, so a new
shader or property is exercised without touching this file.
"""
import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from molstyle.errors import MolstyleError
from molstyle.shading.registry import OBJECT, POST, registry
from molstyle.style.loader import load_style_text
from molstyle.style.problems import StylesheetError
from molstyle.style.schema import validator
from molstyle.style.sections import CameraSection, LightSection, RepresentationSection

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SYMBOLS = st.sampled_from(["H", "C", "N", "O", "Cl", "Fe", "Uue"])


def value_of(prop):
    low = -1000.0 if prop.min is None else prop.min
    high = 1000.0 if prop.max is None else prop.max
    kind = prop.kind
    if kind == "float":
        return st.floats(low, high, allow_nan=False)
    if kind == "int":
        return st.integers(int(low), int(high))
    if kind == "bool":
        return st.booleans()
    if kind == "color":
        return st.lists(st.integers(0, 255), min_size=3, max_size=3)
    if kind == "color list":
        rgb = st.lists(st.integers(0, 255), min_size=3, max_size=3)
        return st.lists(rgb, min_size=prop.min_items, max_size=prop.max_items)
    if kind == "float list":
        size = prop.length or 3
        values = st.lists(st.floats(low, high, allow_nan=False), min_size=size, max_size=size)
        return values.map(sorted) if prop.ascending else values
    if kind == "choice":
        return st.sampled_from(prop.choices)
    if kind == "color map":
        return st.dictionaries(SYMBOLS, value_of(prop.entry), max_size=3)
    if kind == "number map":
        return st.dictionaries(SYMBOLS, value_of(prop.entry), max_size=3)
    if kind == "selection":  # flags and nesting (a list would load as a tuple, unequal here)
        return st.sampled_from([{}, {"ligand": True}, {"not": {"water": True}},
                                {"hetero": False, "not": {"protein": True}}])
    raise AssertionError(f"no strategy for {kind}")


def some_of(props):
    """An object with any subset of the declared keys, each with a valid value."""
    return st.fixed_dictionaries({}, optional={name: value_of(p) for name, p in props.items()})


@st.composite
def instances(draw):
    shaders = draw(st.lists(st.sampled_from(sorted(registry())), max_size=6))
    result = []
    for i, shader in enumerate(shaders):
        instance = {"name": f"{shader}{i}", "shader": shader}
        if draw(st.booleans()):
            instance["properties"] = draw(some_of(registry()[shader].properties()))
        result.append(instance)
    return result


@st.composite
def stylesheets(draw):
    doc = {}
    if draw(st.booleans()):
        doc["description"] = draw(st.text(max_size=40))
    for section in (CameraSection, RepresentationSection):
        if draw(st.booleans()):
            doc[section.key] = draw(some_of(section.properties()))
    if draw(st.booleans()):
        doc["lights"] = draw(st.lists(some_of(LightSection.properties()), max_size=3))
    shaders = draw(instances())
    if shaders:
        doc["shaders"] = shaders
    objects = [i["name"] for i in shaders if registry()[i["shader"]].kind == OBJECT] + ["default"]
    posts = [i["name"] for i in shaders if registry()[i["shader"]].kind == POST]
    if draw(st.booleans()):
        doc["mapping"] = {"atom": draw(st.sampled_from(objects)), "connector": draw(st.sampled_from(objects)),
                          "post_effects": draw(st.lists(st.sampled_from(posts), max_size=3)) if posts else []}
    return doc


def plain(value):
    """A loaded value as JSON has it: tuples (of tuples) as lists."""
    return [plain(v) for v in value] if isinstance(value, tuple) else value


@SETTINGS
@given(stylesheets())
def test_valid_stylesheets_load_with_their_values(doc):
    assert list(validator().iter_errors(doc)) == []
    style = load_style_text(json.dumps(doc))
    for instance in doc.get("shaders", []):
        loaded = style.shaders[instance["name"]]
        assert set(loaded.properties) == set(registry()[instance["shader"]].properties())
        for key, value in instance.get("properties", {}).items():
            assert plain(loaded.properties[key]) == value
    for key, value in doc.get("camera", {}).items():
        got = getattr(style.camera, key)
        assert (list(got) if isinstance(got, tuple) else got) == value
    assert len(style.lights) == len(doc.get("lights", []))
    assert all("warning: shader instance" in w or ": no effect: " in w for w in style.warnings)


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3),
    max_leaves=8)


def _nodes(doc, path=()):
    yield path
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    for key, child in items:
        yield from _nodes(child, path + (key,))


@st.composite
def mutated(draw):
    doc = draw(stylesheets())
    paths = list(_nodes(doc))[1:]
    if not paths:
        return {"camera": draw(JSON_VALUES)}
    path = draw(st.sampled_from(paths))
    parent = doc
    for part in path[:-1]:
        parent = parent[part]
    action = draw(st.sampled_from(["replace", "delete", "add"]))
    if action == "replace":
        parent[path[-1]] = draw(JSON_VALUES)
    elif action == "delete":
        del parent[path[-1]]
    elif isinstance(parent, dict):
        parent[draw(st.text(max_size=8))] = draw(JSON_VALUES)
    else:
        parent.append(draw(JSON_VALUES))
    return doc


def _loads_or_fails_cleanly(text):
    try:
        load_style_text(text, source="m.json")
    except StylesheetError as error:
        assert error.errors and "\n" not in str(error)
        assert all(line.startswith("m.json") for line in error.errors)
    except MolstyleError:
        pass


@SETTINGS
@given(mutated())
def test_mutated_stylesheets_raise_only_molstyle_errors(doc):
    _loads_or_fails_cleanly(json.dumps(doc))


@SETTINGS
@given(stylesheets(), st.data())
def test_broken_text_raises_only_molstyle_errors(doc, data):
    text = json.dumps(doc, indent=1)
    cut = data.draw(st.integers(0, len(text)))
    junk = data.draw(st.text(max_size=3))
    _loads_or_fails_cleanly(text[:cut] + junk + text[cut + data.draw(st.integers(0, 3)):])
