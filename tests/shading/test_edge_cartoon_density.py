"""edgePost's line density on proteins drawn as cartoon (issue 13, point 6, after
the cartoon merge): the fade follows what is drawn (ribbons and tubes), not the
atoms under the cartoon, so `education` keeps soft outlines on 4HHB at gallery
size and drops them on 9BHH, and no case turns into a mat of ink."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

GALLERY, FULL = (320, 240), (1024, 768)   # `molview gallery`'s default size; a still


def without_lines(style):
    return dataclasses.replace(style, mapping=dataclasses.replace(style.mapping, post_effects=()))


@pytest.fixture(scope="module")
def measured():
    """{(molecule, size): (ink, lines)} over the protein's pixels: ink is near-black,
    lines are pixels the edge pass darkened by 30 levels or more."""
    from molstyle.render.context import headless_context
    gl_ctx, education, result = headless_context(), load_style("education"), {}
    for name in ("4hhb.pdb", "9bhh.cif.gz"):
        mol = read_molecule(BUNDLED_MOLECULES / name)
        for size in (GALLERY, FULL):
            image = render_array(mol, education, size=size, ctx=gl_ctx).astype(int)
            plain = render_array(mol, without_lines(education), size=size, ctx=gl_ctx).astype(int)
            inside = foreground(image.astype(np.uint8))
            ink = (image.max(axis=2) < 60)[inside].mean()
            lines = ((plain - image).mean(axis=2) >= 30)[inside].mean()
            result[name, size] = float(ink), float(lines)
    return result


@pytest.mark.parametrize("name", ["4hhb.pdb", "9bhh.cif.gz"])
@pytest.mark.parametrize("size", [GALLERY, FULL])
def test_education_on_a_cartoon_is_never_a_mat_of_ink(measured, name, size):
    # full lines: 4HHB 53 % ink at 320x240, 9BHH 76 % (thumbnail) and 55 % (1024x768)
    ink, _ = measured[name, size]
    assert ink < 0.30, f"{name} at {size}: {ink:.0%} of the protein is ink"


@pytest.mark.parametrize("size", [GALLERY, FULL])
def test_4hhb_cartoon_keeps_its_outlines_at_gallery_and_full_size(measured, size):
    # the fade by atom radius (0.44 A under a 1.2 A ribbon) dropped every line at 320x240
    _, lines = measured["4hhb.pdb", size]
    assert lines > 0.05, f"4HHB at {size}: only {lines:.1%} of the protein is outlined"


def test_9bhh_thumbnail_drops_lines_too_dense_to_read(measured):
    # ribbons about 1 px across at 320x240: any line there is noise
    _, lines = measured["9bhh.cif.gz", GALLERY]
    assert lines < 0.02, f"9BHH thumbnail: {lines:.1%} of the protein is lines"
