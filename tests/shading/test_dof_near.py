"""dofPost's near layer (issue 13, point 1): a blurred near atom is opaque where it
is and soft at its edges, no sharp rim shows beside it, and an atom across a
layer border blurs as a whole.

Orthographic scenes, layers over the molecule's own depth (autofocus off), a
fixed view. Detail is the mean squared Laplacian of the grey image over a mask.
The values in the comments are main's before the fix (d43145f).
"""
import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from tests.scenes import dilate, erode, foreground, light, molecule, style

DARK = (20, 20, 30)


def render(ctx, scene, size, extent, post=(), bgcolor=DARK, atom_scale=0.8):
    sty = style(post=post, lights=[light((2, 3, 10))], bgcolor=bgcolor, atom_scale=atom_scale,
                orthographic=True)
    renderer = Renderer(ctx, scene, sty, size=size)
    try:
        renderer.set_view(View(center=(0.0, 0.0, 0.0), extent=extent))
        return renderer.render_image()
    finally:
        renderer.release()


def dof(layers, blur_px, size):
    # blur_px pixels at this size: blur_size counts pixels of a 768-pixel-high image
    return [("dofPost", {"layers": layers, "blur_size": blur_px * 768 / size[1], "autofocus": False})]


def detail(image, mask):
    grey = image.astype(float).mean(axis=2)
    lap = -4 * grey[1:-1, 1:-1] + grey[:-2, 1:-1] + grey[2:, 1:-1] + grey[1:-1, :-2] + grey[1:-1, 2:]
    return float((lap[mask[1:-1, 1:-1]] ** 2).mean())


# a small hydrogen in front of three large sulfurs (the median radius): counted at
# the median radius, the hydrogen's middle lies deeper than its centre and its rim
STRADDLE = molecule(["H", "S", "S", "S"], [[0, 0, 4.0], [-3.5, 2.0, -2.0], [3.5, 2.0, -2.0], [0.0, -3.5, -2.0]])
STRADDLE_SIZE = (240, 180)


@pytest.mark.parametrize("border", [0.19, 0.21])
def test_an_atom_across_the_near_border_blurs_as_a_whole(gl_ctx, border):
    # the border between the hydrogen's centre and its middle's median-radius
    # depth: a sharp silhouette (0.19) or a sharp middle (0.21) stayed inside the
    # blur, 128x and 3.9x the detail of the wholly blurred atom; now 1.0x
    sharp = render(gl_ctx, STRADDLE, STRADDLE_SIZE, 5.0)
    y, x = np.mgrid[:STRADDLE_SIZE[1], :STRADDLE_SIZE[0]]
    off_centre = np.hypot(x - (STRADDLE_SIZE[0] - 1) / 2, y - (STRADDLE_SIZE[1] - 1) / 2)
    radius = np.sqrt((foreground(sharp, DARK) & (off_centre < 30)).sum() / np.pi)
    assert radius > 12, "no hydrogen at the centre"
    disc = off_centre < radius + 4          # the atom and its blurred silhouette
    whole = render(gl_ctx, STRADDLE, STRADDLE_SIZE, 5.0, dof([0.6, 0.6, 0.98, 0.99], 5, STRADDLE_SIZE))
    across = render(gl_ctx, STRADDLE, STRADDLE_SIZE, 5.0, dof([border, border, 0.98, 0.99], 5, STRADDLE_SIZE))
    assert detail(whole, disc) < 0.2 * detail(sharp, disc), "the near layer is not blurred"
    ratio = detail(across, disc) / detail(whole, disc)
    assert ratio < 1.5, f"the atom keeps {ratio:.2f}x the detail of the wholly blurred atom"


OVERLAP_SIZE = (320, 240)
LAYERS = [0.3, 0.4, 0.95, 0.99]   # the oxygen near, the sulfur in focus


def overlap(ctx, post=True, behind="S", near_x=0.5, bgcolor=DARK):
    """A near oxygen over the right edge of an atom in focus (sulfur; phosphorus
    is the same size in another colour)."""
    scene = molecule(["O", behind], [[near_x, 0.2, 6.0], [-0.7, 0.0, 0.0]])
    return render(ctx, scene, OVERLAP_SIZE, 2.2, dof(LAYERS, 8, OVERLAP_SIZE) if post else (),
                  bgcolor=bgcolor, atom_scale=0.5)


def near_atom(ctx):
    r, g, b = (overlap(ctx, post=False)[..., i].astype(int) for i in range(3))
    red = (r > g + 80) & (b < 120)
    assert red.sum() > 2000, "no near oxygen"
    return red


def test_no_sharp_rim_shows_beside_a_blurred_near_atom(gl_ctx):
    # within the blur of the oxygen's silhouette the sulfur's sharp edge behind it
    # kept 56% of its detail (the near coverage there is about a half); now 27%
    red = near_atom(gl_ctx)
    ring = dilate(red, 6) & ~red
    moved_out = overlap(gl_ctx, near_x=-40.0)   # the same depths, the oxygen off screen
    ratio = detail(overlap(gl_ctx), ring) / detail(moved_out, ring)
    assert ratio < 0.4, f"the edge behind the near atom keeps {ratio:.0%} of its detail"


def test_a_blurred_near_atom_is_not_see_through(gl_ctx):
    # another atom and background behind it must not change its inside: they
    # showed through by up to 76 levels (8 on average) near its edge; now 0
    inside = erode(near_atom(gl_ctx), 2)
    one = overlap(gl_ctx).astype(int)
    other = overlap(gl_ctx, behind="P", bgcolor=(230, 230, 230)).astype(int)
    change = np.abs(one - other).max(axis=2)[inside]
    assert change.max() <= 2, f"what lies behind shows through by up to {change.max()} levels"
