"""Style rules in the stylesheet: typed, checked, spelled out like every other key."""
import json

import pytest

from molstyle.molecule.selection import KEYS
from molstyle.style.loader import load_style, load_style_text
from molstyle.style.model import Rule
from molstyle.style.rules import freeze, selection_key, thaw
from molstyle.style.schema import build_schema
from tests.style.style_helpers import only_problem

TOON = {"name": "ink", "shader": "toon", "properties": {"hull_size": 0.02}}
GLOSS = {"name": "gloss", "shader": "basic"}


def sheet(rules, shaders=(TOON, GLOSS), **extra):
    return {"shaders": list(shaders), "mapping": {"atom": "gloss", "connector": "gloss"},
            "rules": rules, **extra}


def load(data):
    return load_style_text(json.dumps(data), source="t.json")


def test_no_rules_is_an_empty_tuple():
    assert load({}).rules == ()


def test_rules_load_typed_and_in_order():
    style = load(sheet([
        {"select": {"element": ["O", "N"]}, "color": [255, 0, 0]},
        {"select": {"residue": ["HEM"]}, "atom": "ink", "connector": "ink", "radius_scale": 2,
         "visible": True},
    ]))
    first, second = style.rules
    assert first == Rule(select=freeze({"element": ["O", "N"]}), color=(255, 0, 0))
    assert (second.atom, second.connector, second.radius_scale, second.visible) == ("ink", "ink", 2.0, True)
    assert isinstance(second.radius_scale, float)
    assert thaw(second.select) == {"residue": ["HEM"]}
    assert style.warnings == ()   # "ink" is used by a rule: no unused-instance warning


def test_a_colour_near_miss_is_read_with_a_warning():
    style = load(sheet([{"select": {}, "color": "#ff8800"}]))
    assert style.rules[0].color == (255, 136, 0)
    assert any("rules[0].color" in w and "read as" in w for w in style.warnings)


def test_a_rule_may_name_the_default_instance():
    style = load({"rules": [{"select": {"ligand": True}, "atom": "default"}]})
    assert style.shaders["default"].shader == "default"


@pytest.mark.parametrize("rule,expected", [
    ({"select": {"residu": ["HEM"]}}, 'rules[0].select.residu: unknown key "residu" (did you mean "residue"?)'),
    ({"select": {"not": {"elemnt": ["O"]}}}, 'rules[0].select.not.elemnt: unknown key "elemnt" (did you mean "element"?)'),
    ({"select": {"any": [{"chian": ["A"]}]}}, 'rules[0].select.any[0].chian: unknown key "chian" (did you mean "chain"?)'),
    ({"select": {"element": "O"}}, "rules[0].select.element: expected a list [...], found \"O\""),
    ({"select": {"water": "yes"}}, "rules[0].select.water: expected true or false, found \"yes\""),
    ({"select": {"index": [1.5]}}, "rules[0].select.index[0]: expected a whole number or an inclusive [first, last] pair, found 1.5"),
    ({"select": "HEM"}, 'rules[0].select: expected a selection object, like {"residue": ["HEM"]}, found "HEM"'),
    ({"atom": "ink"}, 'rules[0]: missing "select"'),
    ({"select": {}, "colour": [1, 2, 3]}, 'rules[0].colour: unknown key "colour" (did you mean "color"?)'),
    ({"select": {}, "radius_scale": 0}, "rules[0].radius_scale: expected a number from 0.01 to 10, found 0"),
], ids=lambda v: json.dumps(v)[:40])
def test_mistakes_in_rules_are_worded_for_the_designer(rule, expected):
    assert expected in only_problem(sheet([rule]))


def test_a_rule_naming_a_missing_instance_says_what_was_meant():
    message = only_problem(sheet([{"select": {}, "atom": "inc"}]))
    assert 'rules[0].atom: atom names shader instance "inc"' in message
    assert 'did you mean "ink"?' in message


def test_a_rule_naming_a_post_effect_is_refused():
    edge = {"name": "edge", "shader": "edgePost"}
    message = only_problem(sheet([{"select": {}, "connector": "edge"}], shaders=(TOON, GLOSS, edge)))
    assert "rules[0].connector: connector needs an object shader instance" in message
    assert "edgePost" in message


def test_a_child_stylesheet_replaces_its_parents_rules(write):
    write("parent.json", sheet([{"select": {"water": True}, "visible": False}]))
    child = write("child.json", {"extends": "parent.json",
                                 "rules": [{"select": {"ligand": True}, "atom": "ink"}]})
    style = load_style(child)
    assert len(style.rules) == 1 and style.rules[0].atom == "ink"
    inherited = load_style(write("plain.json", {"extends": "parent.json"}))
    assert inherited.rules[0].visible is False


def test_dof_focus_is_a_selection():
    data = {"shaders": [{"name": "f", "shader": "dofPost", "properties": {"focus": {"residue": ["HEM"]}}}],
            "mapping": {"post_effects": ["f"]}}
    focus = load(data).shaders["f"].properties["focus"]
    assert thaw(focus) == {"residue": ["HEM"]}
    assert load({"shaders": [{"name": "f", "shader": "dofPost"}], "mapping": {"post_effects": ["f"]}}
                ).shaders["f"].properties["focus"] is None
    data["shaders"][0]["properties"]["focus"] = {"ligant": True}
    assert 'shaders[0].properties.focus.ligant: unknown key "ligant" (did you mean "ligand"?)' in only_problem(data)


def test_the_selection_schema_is_derived_from_the_selection_keys():
    selection = build_schema()["$defs"]["selection"]
    assert set(selection["properties"]) == set(KEYS)
    assert selection["additionalProperties"] is False


def test_selection_keys_ignore_key_order():
    assert selection_key(freeze({"a": [1], "b": {"c": True}})) == selection_key({"b": {"c": True}, "a": [1]})


def test_the_ligand_spotlight_style():
    style = load_style("ligand-spotlight")
    assert style.warnings == () and style.description and "\n" not in style.description
    heme = next(rule for rule in style.rules if thaw(rule.select) == {"residue": ["HEM"]})
    assert style.shaders[heme.atom].properties["hull_size"] > 0
    assert style.shaders[style.mapping.atom].shader == "toon"
    assert style.shaders[style.mapping.atom].properties["hull_size"] == 0
    dof = [style.shaders[n] for n in style.mapping.post_effects if style.shaders[n].shader == "dofPost"]
    assert dof and thaw(dof[0].properties["focus"])["residue"] == ["HEM"]
