"""edgePost along a cartoon's ribbons (issue 13, point 5): where a ribbon turns
edge-on its outline is a line, not a row of dashes. The Sobel window sampled a
stride apart read the ribbon's thin edge on and off along its length; lines now
start where neighbouring pixels step and spread evenly (render/effects/edge.py)."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

EDGE = (255, 0, 255)


def components(mask):
    """Sizes of the 8-connected components of a boolean mask (min-label propagation
    with pointer jumping)."""
    h, w = mask.shape
    none = h * w
    label = np.where(mask, np.arange(none).reshape(h, w), none)
    while True:
        padded = np.pad(label, 1, constant_values=none)
        least = label
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                least = np.minimum(least, padded[1 + dy:h + 1 + dy, 1 + dx:w + 1 + dx])
        least = np.where(mask, least, none)
        flat = np.append(least.ravel(), none)
        least = np.where(mask, flat[flat[least]], none)    # jump to the label's label
        if np.array_equal(least, label):
            return np.unique(label[mask], return_counts=True)[1]
        label = least


def full_lines(style):
    """The style with its lines magenta and never faded, so each ink pixel is known."""
    edge = style.shaders["edge"]
    properties = {**edge.properties, "edge_color": EDGE, "fade_below": 0.0}
    return dataclasses.replace(style, shaders={**style.shaders, "edge": dataclasses.replace(
        edge, properties=properties)})


@pytest.mark.parametrize("size", [(1024, 768), (320, 240)])
def test_ribbon_outlines_are_lines_not_dashes(gl_ctx, size):
    protein = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb")
    image = render_array(protein, full_lines(load_style("education")), size=size, ctx=gl_ctx, antialias=False)
    sizes = components(np.all(image == np.array(EDGE, np.uint8), axis=-1))
    # ink in pieces of 6 pixels or fewer: dashes (and the odd speck where a ribbon peeks
    # out between others). The Sobel window: 0.9 % at 1024x768 (280 of 330 pieces),
    # 0.45 % at 320x240 (37 of 43); now 0.02 % (6 of 9, 2 of 3)
    dashed = sizes[sizes <= 6].sum() / sizes.sum()
    assert dashed < 0.002, f"{dashed:.1%} of the ink is dashes ({int((sizes <= 6).sum())} of {len(sizes)} pieces)"
