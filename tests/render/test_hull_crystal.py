"""No hairlines in the hull outline of a tilted crystal (issue 13, point 8): no
thin ink, and no threads of background between two lines.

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


def render(gl_ctx, name, size):
    renderer = Renderer(gl_ctx, read_molecule(molecules_dir() / name), load_style_data(STYLE), size=size)
    image = renderer.render_image()
    renderer.release()
    return image


def hairlines(image):
    """(ink pixels, hairline pixels) of an image."""
    ink = np.all(image == np.array(INK, np.uint8), axis=-1)
    full = dilate(erode(ink, 1), 1)
    return int(ink.sum()), int((ink & ~full & ~dilate(full, 2)).sum())


@pytest.mark.parametrize("name, most", [("nacl_rocksalt_3x3x3.cif", 110), ("mg_hcp_4x4x3.cif", 110),
                                        ("c60.xyz", 40)])
def test_no_hairlines_in_the_outline(gl_ctx, name, most):
    ink, hair = hairlines(render(gl_ctx, name, (1024, 768)))
    print(f"{name}: {ink} ink pixels, {hair} in hairlines")
    assert ink > 50000, "the outline is drawn"
    # main's hull (d43145f): 225 (NaCl), 388 (Mg), 308 (C60)
    assert hair <= most, hair


def threads(image):
    """(ink pixels, background pixels with ink right beside them on both sides:
    across, down or along a diagonal)."""
    ink = np.all(image == np.array(INK, np.uint8), axis=-1)
    background = np.all(image == 255, axis=-1)
    padded = np.pad(ink, 1)
    h, w = ink.shape

    def shifted(dy, dx):
        return padded[1 + dy: 1 + dy + h, 1 + dx: 1 + dx + w]
    between = np.zeros_like(ink)
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        between |= shifted(dy, dx) & shifted(-dy, -dx)
    return int(ink.sum()), int((background & between).sum())


@pytest.mark.parametrize("size", [(1024, 768), (320, 240)])
@pytest.mark.parametrize("name", ["nacl_rocksalt_3x3x3.cif", "mg_hcp_4x4x3.cif"])
def test_no_threads_of_background_between_lines(gl_ctx, name, size):
    # one layer of the lattice seen through the gaps of the next: where two lines
    # lie almost edge to edge, the background between them is a white hairline
    ink, thread = threads(render(gl_ctx, name, size))
    print(f"{name} {size}: {ink} ink pixels, {thread} background pixels between two lines")
    assert ink > size[0] * size[1] // 20, "the outline is drawn"
    # main (d43145f): 293 and 292 (NaCl, 1024x768 and 320x240), 255 and 192 (Mg)
    assert thread <= 80, thread
