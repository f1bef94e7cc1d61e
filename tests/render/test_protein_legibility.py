"""Every built-in style shows haemoglobin (4HHB) and the 9BHH virus assembly legibly
at the gallery's thumbnail size (issue 18, point 4): measured over the molecule's
pixels (those that stand out from the background), not by eye.

- ink: the share of the molecule's pixels that are near black (luminance < 64)
  on a light background. Hatching, hulls and outlines that crowd a 9BHH thumbnail
  turn it into a black scribble (print 0.31, technical 0.27, education-hull 0.23
  before their protein rules); a legible one keeps the ink to lines, under 0.2.
- contrast: the median luminance difference from the background, as a share of
  the most there can be (255 from black, the background's luminance from white).
  A pale cartoon on a pale background (ligand-spotlight: 0.18 on 4HHB, 0.16 on
  9BHH before) hardly shows; every other style gives at least 0.25.
"""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from molstyle.style.sources import builtin_names
from tests.conftest import BUNDLED_MOLECULES

SIZE = (320, 240)             # the gallery's default thumbnail
LUMA = np.array([0.2126, 0.7152, 0.0722])
STANDS_OUT = 24               # a channel this far from the background: the molecule
MAX_INK = 0.2
MIN_CONTRAST = 0.22
MOLECULES = {"4hhb": "4hhb.pdb", "9bhh": "9bhh.cif.gz"}


@pytest.fixture(scope="module")
def molecules():
    return {name: read_molecule(BUNDLED_MOLECULES / file) for name, file in MOLECULES.items()}


def legibility(image: np.ndarray, bgcolor) -> dict:
    """ink (None on a dark background) and contrast of the molecule's pixels."""
    background = np.asarray(bgcolor, float)
    molecule = np.abs(image.astype(float) - background).max(axis=2) > STANDS_OUT
    luminance = image.astype(float)[molecule] @ LUMA
    back = float(background @ LUMA)
    difference = np.abs(luminance - back)
    return {"covered": float(molecule.mean()),
            "ink": float(np.mean(luminance < 64)) if back > 128 else None,
            "contrast": float(np.median(difference) / max(back, 255.0 - back))}


@pytest.mark.parametrize("molecule", sorted(MOLECULES))
@pytest.mark.parametrize("style", builtin_names())
def test_the_protein_is_legible_in_every_builtin_style(gl_ctx, molecules, style, molecule):
    sheet = load_style(style)
    # as `molview gallery` renders each thumbnail (gallery.render_gallery)
    image = render_array(molecules[molecule], sheet, size=SIZE, ctx=gl_ctx, antialias=True)
    found = legibility(image, sheet.camera.bgcolor)
    assert found["covered"] > 0.1, found               # the molecule is there at all
    if found["ink"] is not None:
        assert found["ink"] <= MAX_INK, found
    assert found["contrast"] >= MIN_CONTRAST, found
