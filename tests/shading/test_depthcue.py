"""`depthCuePost`: far parts fade toward the fog colour (the background by default),
by the molecule's normalised depth, in orthographic and perspective views."""
import numpy as np
import pytest

from molstyle.render.headless import render_array
from tests.scenes import molecule, style

SIZE = (160, 120)
BG = (20, 40, 90)
# two equal atoms side by side, one 6 Å nearer the viewer
PAIR = molecule(["C", "C"], [[-2.5, 0.0, 3.0], [2.5, 0.0, -3.0]])


def centres(image):
    """(near, far) atom centre pixels as ints: the near atom on the left."""
    row = SIZE[1] // 2
    columns = np.flatnonzero(np.any(image[row] != BG, axis=1))
    left, right = columns[0], columns[-1]
    width = (right - left) // 4
    return image[row, left + width].astype(int), image[row, right - width].astype(int)


def shot(ctx, orthographic, **properties):
    post = [("depthCuePost", properties)] if properties is not None else []
    return render_array(PAIR, style("default", post=post, orthographic=orthographic, bgcolor=BG,
                                    atom_scale=1.0, bond_radius=0.0), size=SIZE, ctx=ctx)


@pytest.mark.parametrize("orthographic", [True, False])
def test_the_far_atom_fades_toward_the_background(gl_ctx, orthographic):
    plain = render_array(PAIR, style("default", orthographic=orthographic, bgcolor=BG, atom_scale=1.0,
                                     bond_radius=0.0), size=SIZE, ctx=gl_ctx)
    # the far atom's front is at t ~ 0.64 of the pair's depth: past `end`, fully fogged
    fogged = shot(gl_ctx, orthographic, start=0.0, end=0.5, strength=0.8)
    (near0, far0), (near1, far1) = centres(plain), centres(fogged)
    # the far atom moves most of the way to the background; the near one barely
    far_before, far_after = np.abs(far0 - BG).sum(), np.abs(far1 - BG).sum()
    assert far_after < 0.6 * far_before
    assert np.abs(near1 - near0).sum() < np.abs(far1 - far0).sum() / 3
    # the background stays as it is
    assert (fogged[0, 0] == BG).all() and (fogged[-1, -1] == BG).all()


def test_strength_zero_or_a_late_start_changes_nothing_in_front(gl_ctx):
    plain = render_array(PAIR, style("default", orthographic=True, bgcolor=BG, atom_scale=1.0,
                                     bond_radius=0.0), size=SIZE, ctx=gl_ctx)
    assert np.abs(shot(gl_ctx, True, strength=0.0).astype(int) - plain).max() <= 1
    late = shot(gl_ctx, True, start=0.9, end=1.0, strength=1.0)
    assert np.abs(centres(late)[0] - centres(plain)[0]).sum() <= 3


def test_fog_colour_instead_of_the_background(gl_ctx):
    red = shot(gl_ctx, True, start=0.0, end=0.5, strength=1.0, use_background=False,
               fog_color=(255, 0, 0))
    near, far = centres(red)
    assert far[0] > 250 and far[1] < 5 and far[2] < 5
    assert near[0] < far[0]
