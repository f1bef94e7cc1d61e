"""SSAO strong enough to see at its defaults, darker as its radius grows (issue
13, point 4): the mean darkening of space-filling crambin and of a contact."""
import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground, light, molecule, sphere_view, style

LIGHTS = (light((-6, 7, 10)),)


def mean_darkening(gl_ctx, mol, properties, size=(320, 240), mask=None, **representation):
    images = []
    for post in ((), (("ssaoPost", properties),)):
        sty = style("basic", post=post, lights=LIGHTS, **representation)
        renderer = Renderer(gl_ctx, mol, sty, size=size)
        # pinned to the bounding-sphere framing these bounds were set with: `radius` is a
        # share of the screen, so a tighter fit reaches fewer angstroms and darkens less
        renderer.set_view(sphere_view(mol, sty, size[0] / size[1]))
        images.append(renderer.render_image().astype(int))
        renderer.release()
    where = foreground(images[0].astype(np.uint8)) if mask is None else mask(images[0])
    return float((images[0] - images[1]).mean(axis=2)[where].mean())


def test_default_ssao_darkens_space_filling_crambin_visibly(gl_ctx):
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    dark = mean_darkening(gl_ctx, crambin, {}, atom_scale=1.0, bond_radius=0.0)
    assert dark >= 10.0, f"SSAO darkens by {dark:.1f}/255 on average"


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
