"""`vignettePost`: the image fades toward a colour at its edges, one test per property."""
import json

import numpy as np

from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style_text
from tests.scenes import sphere_view
from tests.shading.probe import SIZE, SPHERE, stylesheet

CORNER, CENTRE, MIDWAY = (2, 2), (64, 64), (64, 16)   # MIDWAY: d = 0.53 from the centre


def vignetted(gl_ctx, **properties):
    """The small sphere amid background: pinned to the bounding-sphere framing (at
    least 0.5 Å) the positions above were chosen with, not the tight fit."""
    doc = stylesheet("default", post=[("vignettePost", properties)],
                     representation={"atom_scale": 0.2})
    style = load_style_text(json.dumps(doc))
    renderer = Renderer(gl_ctx, SPHERE, style, size=SIZE)
    renderer.set_view(sphere_view(SPHERE, style, SIZE[0] / SIZE[1]))
    image = renderer.render_image()
    renderer.release()
    return image.astype(int)


def test_strength_darkens_the_corners(gl_ctx):
    none = vignetted(gl_ctx, strength=0.0)
    full = vignetted(gl_ctx, strength=1.0, radius=0.5, softness=0.3)
    assert (none[CORNER] == 255).all()
    assert full[CORNER].max() < 10                      # all the way to black
    assert (full[CENTRE] == none[CENTRE]).all()         # the middle is untouched


def test_radius_moves_where_it_starts(gl_ctx):
    small = vignetted(gl_ctx, strength=1.0, radius=0.2, softness=0.5)
    large = vignetted(gl_ctx, strength=1.0, radius=0.6, softness=0.5)
    assert large[MIDWAY].mean() > small[MIDWAY].mean() + 60


def test_softness_spreads_the_fade(gl_ctx):
    hard = vignetted(gl_ctx, strength=1.0, radius=0.4, softness=0.05)
    soft = vignetted(gl_ctx, strength=1.0, radius=0.4, softness=1.5)
    assert hard[MIDWAY].mean() < 30                     # past the radius: already dark
    assert soft[MIDWAY].mean() > 200                    # only starting to fade


def test_vignette_color(gl_ctx):
    red = vignetted(gl_ctx, strength=1.0, radius=0.3, softness=0.3, vignette_color=[255, 0, 0])
    assert red[CORNER][0] > 250 and red[CORNER][1] < 10
    assert np.abs(red[CENTRE] - vignetted(gl_ctx, strength=0.0)[CENTRE]).max() == 0
