"""Hull outlines over the whole hull_size range (issue 13, point 8)."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from tests.scenes import light, molecule, style

OUTLINE = (255, 0, 255)


def render(gl_ctx, mol, hull_size, geometry="impostor", size=(320, 240)):
    properties = {"hull_size": hull_size, "outline_color": OUTLINE, "outline_bias": -1.0}
    renderer = Renderer(gl_ctx, mol, style("toon", properties, lights=[light((0, 0, 10))]), size=size,
                        geometry=geometry)
    image = renderer.render_image()
    renderer.release()
    return image


def outline(image):
    return np.all(image == np.array(OUTLINE, np.uint8), axis=-1)


@pytest.mark.parametrize("geometry", ["impostor", "mesh"])
def test_every_hull_size_widens_the_line(gl_ctx, geometry):
    # a small molecule seen whole: the old cap (0.3 radius) was reached by 0.05
    mol = molecule(["C", "C", "C"], [(-4.0, 0.0, 0.0), (0.0, 0.0, 0.0), (4.0, 0.0, 0.0)])
    areas = [int(outline(render(gl_ctx, mol, s, geometry)).sum()) for s in (0.02, 0.05, 0.1, 0.2)]
    assert all(b > 1.1 * a for a, b in zip(areas, areas[1:])), areas
