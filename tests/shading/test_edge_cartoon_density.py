"""edgePost's line density on proteins drawn as cartoon (issue 13, point 6, after
the cartoon merge): the fade follows what is drawn (ribbons and tubes), not the
atoms under the cartoon, so `education` keeps soft outlines on 4HHB at gallery
size and drops them on 9BHH, and no case turns into a mat of ink (`illustrative`
too, which kept its lines at any size while the fade measured atoms)."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

GALLERY, FULL = (320, 240), (1024, 768)   # `molview gallery`'s default size; a still


def without_lines(style):
    """The style without its edgePost instances (its other effects kept)."""
    kept = tuple(name for name in style.mapping.post_effects if style.shaders[name].shader != "edgePost")
    return dataclasses.replace(style, mapping=dataclasses.replace(style.mapping, post_effects=kept))


@pytest.fixture(scope="module")
def measured():
    """{(molecule, size): (ink, lines)} over the protein's pixels: ink is near-black,
    lines are pixels the edge pass darkened by 30 levels or more."""
    from molstyle.render.context import headless_context
    gl_ctx, result = headless_context(), {}
    for style_name in ("education", "illustrative"):
        sty = load_style(style_name)
        for name in ("4hhb.pdb", "9bhh.cif.gz"):
            mol = read_molecule(BUNDLED_MOLECULES / name)
            for size in (GALLERY, FULL):
                image = render_array(mol, sty, size=size, ctx=gl_ctx).astype(int)
                plain = render_array(mol, without_lines(sty), size=size, ctx=gl_ctx).astype(int)
                inside = np.abs(plain - plain[0, 0]).max(axis=2) > 8
                ink = (image.max(axis=2) < 60)[inside].mean()
                lines = ((plain - image).mean(axis=2) >= 30)[inside].mean()
                result[style_name, name, size] = float(ink), float(lines)
    return result


@pytest.mark.parametrize("style_name", ["education", "illustrative"])
@pytest.mark.parametrize("name", ["4hhb.pdb", "9bhh.cif.gz"])
@pytest.mark.parametrize("size", [GALLERY, FULL])
def test_a_cartoon_is_never_a_mat_of_ink(measured, style_name, name, size):
    # education with full lines: 4HHB 53 % ink at 320x240, 9BHH 76 % (thumbnail) and 55 %
    # (1024x768); illustrative with fade_below 0 (its lines kept at any size): 9BHH 42 %
    ink, _ = measured[style_name, name, size]
    assert ink < 0.30, f"{style_name}, {name} at {size}: {ink:.0%} of the protein is ink"


@pytest.mark.parametrize("size", [GALLERY, FULL])
def test_4hhb_cartoon_keeps_its_outlines_at_gallery_and_full_size(measured, size):
    # the fade by atom radius (0.44 A under a 1.2 A ribbon) dropped every line at 320x240
    _, lines = measured["education", "4hhb.pdb", size]
    assert lines > 0.05, f"4HHB at {size}: only {lines:.1%} of the protein is outlined"


@pytest.mark.parametrize("style_name", ["education", "illustrative"])
def test_9bhh_thumbnail_drops_lines_too_dense_to_read(measured, style_name):
    # ribbons about 1 px in radius at 320x240: any line there is noise
    _, lines = measured[style_name, "9bhh.cif.gz", GALLERY]
    assert lines < 0.02, f"9BHH thumbnail: {lines:.1%} of the protein is lines"
