"""SSAO strong enough to see at its defaults, darker as its radius grows (issue
13, point 4): the mean darkening of space-filling crambin and of a contact."""
import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground, light, molecule, sphere_view, style

LIGHTS = (light((-6, 7, 10)),)


def mean_darkening(gl_ctx, mol, properties, size=(320, 240), mask=None, pinned=True, **representation):
    images = []
    for post in ((), (("ssaoPost", properties),)):
        sty = style("basic", post=post, lights=LIGHTS, **representation)
        renderer = Renderer(gl_ctx, mol, sty, size=size)
        if pinned:
            # pinned to the bounding-sphere framing these bounds were set with: `radius` is a
            # share of the screen, so a tighter fit reaches fewer angstroms and darkens less
            renderer.set_view(sphere_view(mol, sty, size[0] / size[1]))
        images.append(renderer.render_image().astype(int))
        renderer.release()
    where = foreground(images[0].astype(np.uint8)) if mask is None else mask(images[0])
    return float((images[0] - images[1]).mean(axis=2)[where].mean())


def test_default_ssao_darkens_space_filling_crambin_visibly(gl_ctx):
    # under the default (tight) framing: radius 0.03 of the screen reached fewer
    # angstroms there and darkened by 7.5/255; 0.04 gives back the reach (10.4; 9.9
    # since the blur averages a whole noise tile, which spreads the narrow creases'
    # darkness a little onto the lit spheres: test_ssao_tile.py)
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    dark = mean_darkening(gl_ctx, crambin, {}, pinned=False, atom_scale=1.0, bond_radius=0.0)
    assert dark >= 9.5, f"SSAO darkens by {dark:.1f}/255 on average"


def test_a_larger_radius_darkens_more(gl_ctx):
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    darks = [mean_darkening(gl_ctx, crambin, {"radius": r}, atom_scale=1.0, bond_radius=0.0)
             for r in (0.015, 0.03, 0.06, 0.12)]
    assert all(b > a * 1.15 for a, b in zip(darks, darks[1:])), darks


def test_default_ssao_darkens_a_contact(gl_ctx):
    # two touching atoms: their crease (the middle column) darkens by default
    pair = molecule(["C", "C"], [[-1, 0, 0], [1, 0, 0]])

    def crease(image):
        h, w = image.shape[:2]
        mask = np.zeros((h, w), bool)
        mask[h // 2 - 12:h // 2 + 13, w // 2 - 3:w // 2 + 4] = True
        return mask & foreground(image.astype(np.uint8))

    dark = mean_darkening(gl_ctx, pair, {}, mask=crease, atom_scale=1 / 1.7)
    assert dark >= 12.0, f"the contact darkens by {dark:.1f}/255"


def test_advertisement_darkens_the_cartoons_crevices_under_the_default_framing(gl_ctx):
    # 4HHB as cartoon at 1024x768, the style's own view: the darkest tenth of the
    # protein (between and inside the helices) loses 30/255 to SSAO (radius 0.04 of
    # the screen under the tight fit: 21/255)
    import dataclasses
    from molstyle.render.headless import render_array
    from molstyle.style.loader import load_style
    hemoglobin, advertisement = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb"), load_style("advertisement")
    mapping = advertisement.mapping
    plain = dataclasses.replace(advertisement, mapping=dataclasses.replace(
        mapping, post_effects=tuple(p for p in mapping.post_effects if p != "occlusion")))
    lit = render_array(hemoglobin, advertisement, size=(1024, 768), ctx=gl_ctx).astype(int)
    flat = render_array(hemoglobin, plain, size=(1024, 768), ctx=gl_ctx).astype(int)
    protein = np.abs(flat - flat[0, 0]).max(axis=2) > 8
    dark = (flat - lit).mean(axis=2)[protein]
    assert np.percentile(dark, 90) >= 25.0, f"the crevices darken by {np.percentile(dark, 90):.1f}/255"
    assert dark.mean() >= 7.5, f"the cartoon darkens by {dark.mean():.1f}/255 on average"
