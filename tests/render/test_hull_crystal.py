"""No hairlines in the hull outline of a tilted crystal (issue 13, point 8).

education-hull at 1024x768 on the crystals in their default (clinographic) view,
and on C60: the outline is about 6 px wide there. A hairline is ink thinner than
3 px (what an opening with a 3x3 cross removes) lying more than 2 px from any
ink of full width: not the ragged end of a line but a line of its own. The old
hull's depth ran from its atom's centre at the line's outer edge to most of a
radius behind it at the inner edge, so a bond or atom a little behind cut the
line down to its outer pixels: 1 px arcs across bonds where they enter their
atoms, and thin lines along atoms with a sliver of what lies behind inside.
"""
import numpy as np
import pytest

from molstyle.molecule.readers import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style_data
from tests.scenes import dilate, erode

INK = (255, 0, 255)
STYLE = {"extends": "education-hull",
         "shaders": [{"name": "school", "shader": "toon", "properties": {"outline_color": list(INK)}}]}


def hairlines(image):
    """(ink pixels, hairline pixels) of an image."""
    ink = np.all(image == np.array(INK, np.uint8), axis=-1)
    full = dilate(erode(ink, 1), 1)
    return int(ink.sum()), int((ink & ~full & ~dilate(full, 2)).sum())


@pytest.mark.parametrize("name, most", [("nacl_rocksalt_3x3x3.cif", 110), ("mg_hcp_4x4x3.cif", 110),
                                        ("c60.xyz", 40)])
def test_no_hairlines_in_the_outline(gl_ctx, name, most):
    renderer = Renderer(gl_ctx, read_molecule(molecules_dir() / name), load_style_data(STYLE),
                        size=(1024, 768))
    image = renderer.render_image()
    renderer.release()
    ink, hair = hairlines(image)
    print(f"{name}: {ink} ink pixels, {hair} in hairlines")
    assert ink > 50000, "the outline is drawn"
    # main's hull (d43145f): 225 (NaCl), 388 (Mg), 308 (C60)
    assert hair <= most, hair


def render(gl_ctx, name, size, **properties):
    style = {"extends": "education-hull", "shaders": [
        {"name": "school", "shader": "toon", "properties": {"outline_color": list(INK), **properties}}]}
    renderer = Renderer(gl_ctx, read_molecule(molecules_dir() / name), load_style_data(style), size=size)
    image = renderer.render_image()
    renderer.release()
    return image


def threads(image, widest=2):
    """(ink pixels, background pixels in runs of at most `widest` along a row or a
    column with outline ink right at both ends): white threads between two lines."""
    ink = np.all(image == np.array(INK, np.uint8), axis=-1)
    background = np.all(image == 255, axis=-1)
    thread = np.zeros_like(ink)
    for flip in (False, True):   # rows, then columns
        a, b, out = (ink.T, background.T, thread.T) if flip else (ink, background, thread)
        n = a.shape[1]
        for width in range(1, widest + 1):
            run = a[:, :n - width - 1] & a[:, width + 1:]
            for k in range(width):
                run = run & b[:, 1 + k:n - width + k]
            for k in range(width):
                out[:, 1 + k:n - width + k] |= run
    return int(ink.sum()), int(thread.sum())


def test_threads_counts_background_between_two_lines_only():
    image = np.full((5, 12, 3), 255, np.uint8)
    image[:, [0, 2, 3, 6, 7]] = INK          # gaps of 1 (col 1) and 2 (cols 4-5) between lines
    image[:, 8:11] = 255                      # a gap of 3 (cols 8-10) up to col 11
    image[:, 11] = INK
    assert threads(image) == (30, 15)
    assert threads(np.zeros_like(image)) == (0, 0)   # a black image: no ink, no threads


@pytest.mark.parametrize("size, most", [((1024, 768), 200), ((320, 240), 150)])
@pytest.mark.parametrize("name", ["nacl_rocksalt_3x3x3.cif", "mg_hcp_4x4x3.cif"])
def test_no_threads_of_background_between_lines(gl_ctx, name, size, most):
    # one layer of the lattice seen through the gaps of the next: where two lines
    # lie almost edge to edge, the background between them is a white hairline
    ink, thread = threads(render(gl_ctx, name, size))
    print(f"{name} {size}: {ink} ink pixels, {thread} background pixels in threads")
    assert ink > size[0] * size[1] // 10, "the outline is drawn"
    # main (d43145f): 468 and 333 (NaCl 1024x768, 320x240), 333 and 233 (Mg);
    # bridged: 139, 64, 177, 113 (what is left: the ends of wider gaps, lines of one layer)
    assert thread <= most, thread


def test_hull_bridge_zero_leaves_the_threads(gl_ctx):
    name, size = "nacl_rocksalt_3x3x3.cif", (1024, 768)
    open_ink, open_threads = threads(render(gl_ctx, name, size, hull_bridge=0))
    ink, bridged = threads(render(gl_ctx, name, size))
    assert open_threads > 2 * bridged, (open_threads, bridged)
    # what the bridges add is the threads and a rounded corner here and there, not wider lines
    assert 0 < ink - open_ink < 0.02 * open_ink, (ink, open_ink)
