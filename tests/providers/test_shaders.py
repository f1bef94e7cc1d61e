"""ShaderProvider: mapping resolved to registered shaders with full properties."""
import pytest

from molstyle.errors import MolstyleError
from molstyle.providers.shaders import ShaderProvider
from molstyle.style.model import ShaderInstance, ShaderMapping, Style


def make(shaders, mapping):
    return Style(shaders={s.name: s for s in shaders}, mapping=mapping, source="s.json")


def test_resolves_with_defaults_and_overrides():
    style = make([ShaderInstance("school", "toon", {"steps": 3}), ShaderInstance("edge", "edgePost", {})],
                 ShaderMapping("school", "school", ("edge",)))
    resolved = ShaderProvider().resolve(style)
    assert resolved.atom.shader.name == "toon"
    assert resolved.atom.properties["steps"] == 3
    assert resolved.atom.properties["scale"] == 0.5
    assert [p.shader.name for p in resolved.post_effects] == ["edgePost"]
    assert resolved.atom.uniforms["u_steps"] == 3


def test_missing_instance_names_both():
    style = make([ShaderInstance("a", "basic", {})], ShaderMapping("a", "nope", ()))
    with pytest.raises(MolstyleError, match=r"mapping\.connector.*'nope'"):
        ShaderProvider().resolve(style)


def test_post_shader_on_atoms_is_refused():
    style = make([ShaderInstance("e", "edgePost", {})], ShaderMapping("e", "e", ()))
    with pytest.raises(MolstyleError, match=r"mapping\.atom needs an object shader"):
        ShaderProvider().resolve(style)
