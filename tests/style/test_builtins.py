"""Every built-in style loads cleanly, and each is the look it promises."""
import json
from pathlib import Path

import pytest

from molstyle.resources import stylesheets_dir
from molstyle.style.loader import load_style
from molstyle.style.schema import SCHEMA_FILE, SCHEMA_ID
from molstyle.style.sources import builtin_names

REPO = Path(__file__).resolve().parents[2]
EXPECTED = {"default", "education", "education-dot", "education-hull", "scientific", "advertisement",
            "illustrative", "technical", "print"}


def test_the_built_in_styles_are_there():
    assert EXPECTED <= set(builtin_names())


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_built_in_style_loads_without_warnings(name, tmp_path):
    style = load_style(name)
    assert style.name == name
    assert style.warnings == ()
    assert style.description and "\n" not in style.description
    raw = json.loads((stylesheets_dir() / f"{name}.json").read_text())
    # "$schema" names the schema by its $id, not by a relative path, so a copy
    # (`molview styles --print NAME > mine.json`) anywhere still names it
    assert raw["$schema"] == SCHEMA_ID == json.loads(SCHEMA_FILE.read_text())["$id"]
    copy = tmp_path / "elsewhere" / "mine.json"
    copy.parent.mkdir()
    copy.write_text((stylesheets_dir() / f"{name}.json").read_text())
    assert load_style(str(copy)).warnings == ()


def _object_shaders(style):
    return {style.shaders[style.mapping.atom].shader, style.shaders[style.mapping.connector].shader}


def test_default_is_plain_phong():
    style = load_style("default")
    assert _object_shaders(style) == {"default"} and style.mapping.post_effects == ()


def test_education_is_toon_with_edges():
    style = load_style("education")
    assert style.shaders[style.mapping.atom].properties["steps"] == 4
    assert [style.shaders[n].shader for n in style.mapping.post_effects] == ["edgePost"]


def test_education_dot_outlines_in_the_toon_shader():
    style = load_style("education-dot")
    toon = style.shaders[style.mapping.atom]
    assert toon.shader == "toon" and toon.properties["outline_bias"] == pytest.approx(0.5)
    assert style.mapping.post_effects == ()


def test_education_hull_draws_a_hull():
    style = load_style("education-hull")
    toon = style.shaders[style.mapping.atom]
    assert toon.shader == "toon" and toon.properties["hull_size"] == pytest.approx(0.02)
    assert toon.properties["outline_bias"] == 0.0 and style.mapping.post_effects == ()


def test_scientific_is_orthographic_basic():
    style = load_style("scientific")
    basic = style.shaders[style.mapping.atom]
    assert style.camera.orthographic
    assert (basic.shader, basic.properties["smoothness"], basic.properties["metallic"]) == ("basic", 0.5, 0.2)
    assert style.mapping.post_effects == ()


def test_advertisement_has_ssao_dof_and_a_soft_shadow():
    style = load_style("advertisement")
    basic = style.shaders[style.mapping.atom]
    assert (basic.shader, basic.properties["smoothness"], basic.properties["metallic"]) == ("basic", 0.6, 0.1)
    posts = [style.shaders[n] for n in style.mapping.post_effects]
    assert [p.shader for p in posts] == ["ssaoPost", "dofPost"]
    # tuned for a studio look (issue 13): glossier, wider occlusion, a focus band
    # that keeps the subject at the image centre sharp (autofocus)
    # radius 0.053: the reach of 0.04 under the bounding-sphere fit, kept under the tight one
    assert posts[0].properties["radius"] == 0.053 and posts[0].properties["ssao_factor"] == 1.0
    assert posts[1].properties["layers"] == (0.0, 0.15, 0.5, 0.75) and posts[1].properties["autofocus"]
    assert any(light.shadow == "soft" for light in style.lights)


@pytest.mark.parametrize("name", ["default", "education", "education-dot", "education-hull", "scientific"])
def test_background_is_white(name):
    assert load_style(name).camera.bgcolor == (255, 255, 255)


def test_built_in_name_with_json_suffix(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert load_style("education.json").name == "education"


def test_a_local_file_wins_over_a_built_in_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "education.json").write_text('{"description": "mine"}')
    assert load_style("education.json").description == "mine"


@pytest.mark.parametrize("name", sorted(builtin_names()))
def test_every_built_in_draws_a_protein_as_cartoon_and_hides_its_waters(name):
    from molstyle.molecule import read_molecule
    from molstyle.render.instances import CARTOON, style_atoms
    from molstyle.molecule.selection import select
    hemoglobin = read_molecule(REPO / "molecules" / "4hhb.pdb")
    style = load_style(name)
    styling = style_atoms(hemoglobin, style.representation, style.mapping.atom,
                          style.mapping.connector, style.rules)
    protein = select(hemoglobin, {"protein": True})
    water = select(hemoglobin, {"water": True})
    assert (styling.mode[protein] == CARTOON).all()
    assert not styling.visible[water].any()
    assert styling.spheres()[select(hemoglobin, {"residue": ["HEM"]})].all()


def test_illustrative_is_flat_outlined_and_occluded():
    style = load_style("illustrative")
    flat = style.shaders[style.mapping.atom]
    assert flat.shader == "toon" and flat.properties["steps"] <= 2
    assert [style.shaders[n].shader for n in style.mapping.post_effects] == \
        ["ssaoPost", "edgePost", "depthCuePost"]
    assert style.representation.cartoon_coloring == "chain"
