"""`--fit` (views/resolve.py) frames what is drawn: the cartoon's ribbons and arrows,
not the atoms under it. Fitting the atoms let wide ribbons cross the image edge
and left a plain cartoon a loose frame."""
import dataclasses

import numpy as np

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from molstyle.views import resolve
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

SIZE = (320, 240)


def margins(image, bgcolor):
    """Background pixels between the drawing and the left, right, top and bottom edges."""
    ys, xs = np.nonzero(foreground(image, bgcolor))
    return xs.min(), SIZE[0] - 1 - xs.max(), ys.min(), SIZE[1] - 1 - ys.max()


def fitted_image(molecule, style, angles):
    view = resolve.fitted(View(rotation=rotation_matrix(*angles)), molecule, style, SIZE[0] / SIZE[1])
    return render_array(molecule, style, size=SIZE, view=view)


def test_wide_ribbons_stay_inside_the_fitted_frame(gl_ctx):
    style = load_style("default")
    style = dataclasses.replace(style, representation=dataclasses.replace(
        style.representation, helix_width=6.0, strand_width=6.0, tube_radius=1.5, helix_thickness=2.0))
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    for angles in [(0, 30, 0), (0, 90, 0), (90, 0, 0)]:   # fitting the atoms: 1 px right at (0, 30, 0)
        found = margins(fitted_image(crambin, style, angles), style.camera.bgcolor)
        assert min(found) >= 2, (angles, found)


def test_the_fitted_cartoon_fills_the_frame(gl_ctx):
    # FIT_MARGIN 1.05: the outline fills 95 % of the tighter side; fitting the side
    # chains instead left some 85 % (18 px of 240 above and below)
    style = load_style("default")
    image = fitted_image(read_molecule(BUNDLED_MOLECULES / "4hhb.pdb"), style, (0, 30, 0))
    left, right, top, bottom = margins(image, style.camera.bgcolor)
    fill = max((SIZE[0] - left - right) / SIZE[0], (SIZE[1] - top - bottom) / SIZE[1])
    assert 0.92 <= fill <= 0.97, (left, right, top, bottom)
