"""The molecule's screen rectangle is computed in the positions' float32 (numpy's
float32-by-float64 product is several times slower at 1M atoms): the rectangle is
the one float64 arithmetic gives, over views, zooms and both projections."""

import numpy as np

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.region import molecule_rect
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES


def test_float32_positions_give_the_float64_rectangle(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    renderer = Renderer(gl_ctx, molecule, load_style("default"), size=(320, 240))
    try:
        positions = molecule.positions(0)
        assert positions.dtype == np.float32
        rects = 0
        for i in range(12):
            for zoom in (0.6, 1.0, 2.0):
                for orthographic in (False, True):
                    view = View(rotation=rotation_matrix(17 * i, 31 * i, 0), zoom=zoom, orthographic=orthographic)
                    camera = renderer.camera_provider.camera(renderer._drawables_bounds, 320 / 240, view)
                    ours = molecule_rect(positions, 1.3, camera, (320, 240))
                    assert ours == molecule_rect(positions.astype(float), 1.3, camera, (320, 240))
                    rects += ours is not None
        assert rects > 10, "most views have a rectangle to compare"
    finally:
        renderer.release()
