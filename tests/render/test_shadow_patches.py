"""Banded (toon) shadows on thin cartoon ribbons: whole shadows, not mottled patches.

4HHB in `education` at 1024x768 showed small islands of shadow band on the lit
side of the helices: the soft shadow's fractional visibility cut the penumbra into
extra bands along the PCF taps' stepped sum, and the taps reached far enough
across a sloped 0.5 Å ribbon to find its own back face in the map. The test
counts the small connected patches where the shadow changes the picture, and the
small lit holes inside shadow."""
import dataclasses

import numpy as np
from scipy import ndimage

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.scenes import foreground

SIZE = (1024, 768)
SMALL = 40            # pixels: a patch this small is a speck, not a shadow
CHANGED = 6           # per 255 in some channel: the shadow changed the pixel
EIGHT = np.ones((3, 3), bool)


def education(shadow):
    style = load_style("education")
    return dataclasses.replace(style, lights=tuple(dataclasses.replace(light, shadow=shadow)
                                                   for light in style.lights))


def render(gl_ctx, molecule, style):
    renderer = Renderer(gl_ctx, molecule, style, size=SIZE)
    try:
        return renderer.render_image().astype(int)
    finally:
        renderer.release()


def small_patches(mask):
    labels, count = ndimage.label(mask, structure=EIGHT)
    sizes = ndimage.sum(mask, labels, range(1, count + 1))
    return int((np.asarray(sizes) < SMALL).sum())


def test_4hhb_education_shadows_have_few_small_patches(gl_ctx):
    molecule = read_molecule("molecules/4hhb.pdb")
    plain = render(gl_ctx, molecule, education("none"))
    shadowed = render(gl_ctx, molecule, education("soft"))
    inside = foreground(plain.astype(np.uint8)) & (plain.max(axis=2) > 60)   # not the ink lines
    shadow = inside & ((plain - shadowed).max(axis=2) > CHANGED)
    assert 0.1 < shadow.sum() / inside.sum() < 0.4, "the shadow went missing or swallowed the picture"
    specks = small_patches(shadow) + small_patches(inside & ~shadow)
    # main (d43145f): 1130 specks; whole banded shadows leave about 400
    assert specks < 600, f"{specks} small shadow patches and lit holes"
