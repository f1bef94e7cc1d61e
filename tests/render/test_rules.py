"""Style rules in the renderer: per-selection shaders, colours, radii, visibility, hulls."""
import numpy as np
import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.providers.shaders import ShaderProvider
from molstyle.render.instances import build_geometry
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.model import (CameraSettings, LightSettings, Representation, Rule,
                                  ShaderInstance, ShaderMapping, Style)
from molstyle.style.rules import freeze
from tests.scenes import dilate, foreground, molecule

SIZE = (256, 192)
WHITE = (255, 255, 255)
MAGENTA = (255, 0, 255)
HEME = freeze({"residue": ["HEM"]})
LIGHT = LightSettings(type="directional", position=(5.0, 5.0, 10.0))   # no shadow: pixels stay local


@pytest.fixture(scope="module")
def hemoglobin():
    return read_molecule(molecules_dir() / "4hhb.pdb")


def make_style(rules=(), heme_shader="basic", heme_props=None, protein_props=None):
    shaders = {"protein": ShaderInstance("protein", "toon", dict(protein_props or {})),
               "heme": ShaderInstance("heme", heme_shader, dict(heme_props or {}))}
    return Style(camera=CameraSettings(bgcolor=WHITE), shaders=shaders,
                 mapping=ShaderMapping("protein", "protein", ()), lights=(LIGHT,),
                 representation=Representation(), rules=tuple(rules))


def render(ctx, mol, style, view=None):
    renderer = Renderer(ctx, mol, style, size=SIZE)
    if view is not None:
        renderer.set_view(view)
    image = renderer.render_image()
    groups = [(g.shader.instance, g.shader.shader.name, g.connector, g.count)
              for g in renderer._drawables.groups]
    renderer.release()
    assert foreground(image).any(), "blank image"
    return image, groups


def heme_footprint(ctx, mol):
    """Pixels the hemes cover when everything else is hidden (in the whole molecule's
    view: the camera frames the visible atoms, here the hemes alone)."""
    whole = Renderer(ctx, mol, make_style(), size=SIZE)
    view = whole.resolved_view()
    whole.release()
    # the proximal histidines' NE2 keep the heme irons' half-bonds (which a heme rule colours) drawn
    heme = mol.residue_names == "HEM"
    linked = [int(i) for pair in mol.bonds if heme[pair[0]] != heme[pair[1]] for i in pair if not heme[i]]
    keep = {"any": [{"residue": ["HEM"]}, {"index": linked}]}
    only = make_style([Rule(select=freeze({"not": keep}), visible=False)])
    image, _ = render(ctx, mol, only, view)
    return foreground(image)


# -- grouping (no GL) -----------------------------------------------------------------------

def test_each_rule_instance_gets_its_own_atoms_and_bonds(hemoglobin):
    rules = (Rule(select=HEME, atom="heme", connector="heme"),)
    geometry = build_geometry(hemoglobin, Representation(), "protein", "protein", rules=rules)
    assert {k: len(v.radii) for k, v in geometry.atoms.items()} == {"protein": 4779 - 172, "heme": 172}
    rows = {k: len(v.radii) for k, v in geometry.bonds.items()}
    heme = np.isin(np.char.strip(hemoglobin.residue_names.astype(str)), ["HEM"])
    a, b = hemoglobin.bonds.T
    across = heme[a] != heme[b]     # the heme-iron bonds to the histidines: a half in each
    assert across.sum() == 4
    assert sum(rows.values()) == hemoglobin.n_bonds + across.sum()
    assert rows["heme"] == (heme[a] & heme[b]).sum() + across.sum()


def test_a_bond_between_two_groups_is_drawn_half_by_each():
    mol = molecule(["C", "O"], [[0, 0, 0], [1.4, 0, 0]], [(0, 1)])
    rules = (Rule(select=freeze({"element": ["O"]}), atom="b", connector="b", color=(255, 0, 0)),)
    geometry = build_geometry(mol, Representation(), "a", "a", rules=rules)
    assert set(geometry.bonds) == {"a", "b"}
    assert np.allclose(geometry.bonds["a"].starts, [[0, 0, 0]])
    assert np.allclose(geometry.bonds["b"].starts, [[1.4, 0, 0]])
    assert np.allclose(geometry.bonds["b"].ends, [[0.7, 0, 0]])
    assert np.allclose(geometry.bonds["b"].colors, [[1, 0, 0]])     # after its atom's new colour
    # each group's hull outlines only its own half (a whole bond would reach into the other group)
    assert np.allclose(geometry.outline("b")[:, :7], [[1.4, 0, 0, 0.7, 0, 0, 0.15]])


def test_visibility_and_radius_scale():
    mol = molecule(["C", "C", "O"], [[0, 0, 0], [1.5, 0, 0], [3, 0, 0]], [(0, 1), (1, 2)])
    base = build_geometry(mol, Representation(), "a", "a")
    rules = (Rule(select=freeze({"index": [2]}), visible=False),
             Rule(select=freeze({"index": [0]}), radius_scale=2.0))
    geometry = build_geometry(mol, Representation(), "a", "a", rules=rules)
    assert len(geometry.atoms["a"].radii) == 2
    assert geometry.atoms["a"].radii[0] == pytest.approx(2 * base.atoms["a"].radii[0])
    assert len(geometry.bonds["a"].radii) == 1          # one row: the bond to the hidden atom is gone


def test_later_rules_win():
    mol = molecule(["C", "O"], [[0, 0, 0], [3, 0, 0]])
    rules = (Rule(select=freeze({}), color=(0, 0, 255), atom="x"),
             Rule(select=freeze({"element": ["O"]}), color=(255, 0, 0), atom="y"))
    geometry = build_geometry(mol, Representation(), "a", "a", rules=rules)
    assert np.allclose(geometry.atoms["x"].colors, [[0, 0, 1]])
    assert np.allclose(geometry.atoms["y"].colors, [[1, 0, 0]])
    assert "a" not in geometry.atoms


def test_the_provider_resolves_every_instance_the_rules_use():
    resolved = ShaderProvider().resolve(make_style([Rule(select=HEME, atom="heme")]))
    assert {name: r.shader.name for name, r in resolved.objects.items()} == {"protein": "toon", "heme": "basic"}
    with pytest.raises(MolstyleError, match=r"rules\[0\]\.connector names shader instance 'nope'"):
        ShaderProvider().resolve(make_style([Rule(select=HEME, connector="nope")]))


# -- pixels ---------------------------------------------------------------------------------

def test_a_rule_changes_only_its_atoms_pixels(gl_ctx, hemoglobin):
    plain, _ = render(gl_ctx, hemoglobin, make_style())
    ruled, _ = render(gl_ctx, hemoglobin, make_style([Rule(select=HEME, color=MAGENTA)]))
    changed = np.any(plain != ruled, axis=2)
    near_heme = dilate(heme_footprint(gl_ctx, hemoglobin), 1)
    assert changed.sum() > 100, "the rule changed nothing"
    assert not (changed & ~near_heme).any(), f"{(changed & ~near_heme).sum()} pixels changed away from the hemes"
    assert np.array_equal(plain[~near_heme], ruled[~near_heme])


def test_a_ligand_is_drawn_by_its_own_shader(gl_ctx, hemoglobin):
    rules = [Rule(select=HEME, atom="heme", connector="heme")]
    plain, plain_groups = render(gl_ctx, hemoglobin, make_style())
    mixed, groups = render(gl_ctx, hemoglobin, make_style(rules))
    assert [(name, shader) for name, shader, _, _ in plain_groups] == [("protein", "toon")] * 2
    assert ("heme", "basic", False, 172) in groups and ("protein", "toon", False, 4779 - 172) in groups
    changed = np.any(plain != mixed, axis=2)
    near_heme = dilate(heme_footprint(gl_ctx, hemoglobin), 1)
    assert changed.sum() > 100 and not (changed & ~near_heme).any()


def test_the_hull_outlines_the_hemes_and_nothing_else(gl_ctx, hemoglobin):
    hull = {"hull_size": 0.03, "outline_color": list(MAGENTA), "steps": 8}
    style = make_style([Rule(select=HEME, atom="heme", connector="heme")], heme_shader="toon", heme_props=hull)
    image, _ = render(gl_ctx, hemoglobin, style)
    ink = np.all(image == MAGENTA, axis=2)
    near_heme = dilate(heme_footprint(gl_ctx, hemoglobin), 3)
    assert ink.sum() > 50, "no hull outline"
    assert not (ink & ~near_heme).any(), f"{(ink & ~near_heme).sum()} outline pixels away from the hemes"
    # the same hull on everybody's shader would outline the protein too: the test can fail
    everywhere, _ = render(gl_ctx, hemoglobin, make_style(protein_props=hull))
    assert (np.all(everywhere == MAGENTA, axis=2) & ~near_heme).sum() > 1000


def test_set_style_regroups_when_the_rules_change(gl_ctx, hemoglobin):
    ruled = make_style([Rule(select=HEME, atom="heme", connector="heme", color=MAGENTA)])
    fresh, fresh_groups = render(gl_ctx, hemoglobin, ruled)
    renderer = Renderer(gl_ctx, hemoglobin, make_style(), size=SIZE)
    renderer.render_image()
    renderer.set_style(ruled)
    live = renderer.render_image()
    assert len(renderer._drawables.groups) == len(fresh_groups) == 4
    renderer.set_style(make_style())
    back = renderer.render_image()
    assert len(renderer._drawables.groups) == 2
    renderer.release()
    assert np.array_equal(live, fresh)
    assert np.array_equal(back, render(gl_ctx, hemoglobin, make_style())[0])
