"""Omitted sections and keys take their defaults; the Style is typed and immutable."""
import dataclasses
import json

import pytest

from molstyle.shading.registry import registry
from molstyle.style.loader import load_style_text
from molstyle.style.model import (CameraSettings, LightSettings, Representation, ShaderMapping)
from molstyle.style.sections import (CameraSection, LightSection, MappingSection,
                                     RepresentationSection)


def test_empty_stylesheet_is_all_defaults():
    style = load_style_text("{}")
    assert style.camera == CameraSettings()
    assert style.mapping == ShaderMapping()
    assert style.lights == ()
    assert style.representation == Representation()
    assert list(style.shaders) == ["default"]
    default = style.shaders["default"]
    assert default.shader == "default" and dict(default.properties) == registry()["default"].defaults()


@pytest.mark.parametrize("section", [CameraSection, MappingSection, LightSection, RepresentationSection])
def test_every_model_field_is_declared(section):
    """The sections declare exactly the model's fields, so nothing escapes the schema."""
    assert set(section.properties()) == {f.name for f in dataclasses.fields(section.model)}


def test_partial_sections_keep_other_defaults():
    style = load_style_text(json.dumps({"camera": {"fov": 45}, "lights": [{"shadow": "hard"}],
                                        "representation": {"atom_radius": "vdw", "atom_scale": 1,
                                                           "bond_radius": 0}}))
    assert style.camera == CameraSettings(fov=45.0)
    assert style.lights == (LightSettings(shadow="hard"),)
    assert type(style.camera.fov) is float
    assert (style.representation.atom_scale, style.representation.bond_radius) == (1.0, 0.0)


def test_a_defined_default_instance_is_used():
    style = load_style_text(json.dumps({"shaders": [{"name": "default", "shader": "toon"}]}))
    assert style.shaders["default"].shader == "toon" and style.warnings == ()


def test_mapping_without_atom_uses_the_implicit_default():
    style = load_style_text(json.dumps({
        "shaders": [{"name": "e", "shader": "edgePost"}], "mapping": {"post_effects": ["e"]}}))
    assert (style.mapping.atom, style.mapping.connector) == ("default", "default")
    assert set(style.shaders) == {"e", "default"}


def test_no_implicit_default_when_it_is_not_used():
    style = load_style_text(json.dumps({"shaders": [{"name": "t", "shader": "toon"}],
                                        "mapping": {"atom": "t", "connector": "t"}}))
    assert list(style.shaders) == ["t"]


def test_style_is_immutable():
    style = load_style_text(json.dumps({"representation": {"element_colors": {"C": [1, 2, 3]}},
                                        "shaders": [{"name": "default", "shader": "toon"}]}))
    with pytest.raises(dataclasses.FrozenInstanceError):
        style.camera.fov = 10
    with pytest.raises(TypeError):
        style.shaders["default"].properties["steps"] = 2
    with pytest.raises(TypeError):
        style.representation.element_colors["C"] = (0, 0, 0)
    assert style.representation.element_colors["C"] == (1, 2, 3)
    hash(style.camera), hash(style.lights)


def test_description_and_name():
    style = load_style_text('{"description": "mine", "$schema": "x"}', source="dir/pretty.json")
    assert (style.name, style.source, style.description) == ("pretty", "dir/pretty.json", "mine")
