"""dofPost's near layer (issue 13, point 1): a blurred near atom is opaque where it
is and soft at its edges, and an atom across a layer border blurs as a whole.

Orthographic scenes, layers over the molecule's own depth (autofocus off), a
fixed view. Sharpness is the mean squared Laplacian of the grey image.
"""
import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from tests.scenes import dilate, erode, foreground, light, molecule, style

DARK = (20, 20, 30)


def render(scene, size, extent, post=(), bgcolor=DARK, atom_scale=0.8):
    sty = style(post=post, lights=[light((2, 3, 10))], bgcolor=bgcolor, atom_scale=atom_scale,
                orthographic=True)
    renderer = Renderer(scene_ctx[0], scene, sty, size=size)
    try:
        renderer.set_view(View(center=(0.0, 0.0, 0.0), extent=extent))
        return renderer.render_image()
    finally:
        renderer.release()


scene_ctx = [None]


def dof(layers, blur_px, size):
    # blur_px pixels at this size: blur_size counts pixels of a 768-pixel-high image
    return [("dofPost", {"layers": layers, "blur_size": blur_px * 768 / size[1], "autofocus": False})]


def energy(image, mask):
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
    # depth: a sharp silhouette or a sharp middle stayed inside the blur (128x and
    # 3.9x the detail of the wholly blurred atom); now it blurs as a whole
    scene_ctx[0] = gl_ctx
    sharp = render(STRADDLE, STRADDLE_SIZE, 5.0)
    y, x = np.mgrid[:STRADDLE_SIZE[1], :STRADDLE_SIZE[0]]
    off_centre = np.hypot(x - (STRADDLE_SIZE[0] - 1) / 2, y - (STRADDLE_SIZE[1] - 1) / 2)
    atom = foreground(sharp, DARK) & (off_centre < 30)
    radius = np.sqrt(atom.sum() / np.pi)
    assert radius > 12, "no hydrogen at the centre"
    disc = off_centre < radius + 4          # the atom and its blurred silhouette
    whole = render(STRADDLE, STRADDLE_SIZE, 5.0, dof([0.6, 0.6, 0.98, 0.99], 5, STRADDLE_SIZE))
    across = render(STRADDLE, STRADDLE_SIZE, 5.0, dof([border, border, 0.98, 0.99], 5, STRADDLE_SIZE))
    assert energy(whole, disc) < 0.2 * energy(sharp, disc), "the near layer is not blurred"
    ratio = energy(across, disc) / energy(whole, disc)
    assert ratio < 1.5, f"the atom keeps {ratio:.2f}x the wholly blurred atom's detail"


# a near oxygen over the right edge of a sulfur in focus
def overlap(element="S", near_x=0.5):
    return molecule(["O", element], [[near_x, 0.2, 6.0], [-0.7, 0.0, 0.0]])


OVERLAP_SIZE = (320, 240)
LAYERS = [0.3, 0.4, 0.95, 0.99]   # the oxygen near, the sulfur in focus


def overlap_render(gl_ctx, post=True, **kw):
    scene_ctx[0] = gl_ctx
    element, near_x = kw.pop("element", "S"), kw.pop("near_x", 0.5)
    return render(overlap(element, near_x), OVERLAP_SIZE, 2.2,
                  dof(LAYERS, 8, OVERLAP_SIZE) if post else (), atom_scale=0.5, **kw)


def near_atom(gl_ctx):
    sharp = overlap_render(gl_ctx, post=False)
    r, g, b = (sharp[..., i].astype(int) for i in range(3))
    red = (r > g + 80) & (b < 120)
    assert red.sum() > 2000, "no near oxygen"
    return red


def test_no_sharp_rim_shows_beside_a_blurred_near_atom(gl_ctx):
    # within its blur of the oxygen's silhouette, the sulfur's sharp edge behind it
    # kept 58% of its detail (the near coverage there was about a half); now the
    # blurred oxygen covers its silhouette
    red = near_atom(gl_ctx)
    ring = dilate(red, 6) & ~red
    blurred = overlap_render(gl_ctx)
    moved_out = overlap_render(gl_ctx, near_x=-40.0)   # same depths, the oxygen off screen
    ratio = energy(blurred, ring) / energy(moved_out, ring)
    assert ratio < 0.4, f"the edge behind the near atom keeps {ratio:.0%} of its detail"


def test_a_blurred_near_atom_is_not_see_through(gl_ctx):
    # another atom and background behind it must not change its inside (they
    # showed through by up to 76 levels near its edge)
    red = erode(near_atom(gl_ctx), 2)
    one = overlap_render(gl_ctx).astype(int)
    other = overlap_render(gl_ctx, element="P", bgcolor=(230, 230, 230)).astype(int)
    change = np.abs(one - other).max(axis=2)[red]
    assert change.max() <= 2, f"what lies behind shows through by up to {change.max()} levels"
