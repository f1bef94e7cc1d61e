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
