"""dofPost's transitions: between TR0 and TR1 a pixel mixes near and focus, between
TR2 and TR3 focus and far, in proportion to its depth (issue #16).

Three atoms side by side at the molecule's front, middle and back; the middle
one (the probe) is the one measured. How far its pixels move from the sharp
image, with the probe in a transition, is measured against how far they move
with it wholly in that layer: partway, neither nothing nor all of it.
"""
import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SIZE = (240, 120)
DARK = (20, 20, 30)
SCENE = molecule(["O", "C", "N"], [[-8.0, 0.0, 5.0], [0.0, 0.0, 0.0], [8.0, 0.0, -5.0]])
SHARP = [0.02, 0.05, 0.95, 0.98]


def render(ctx, layers, soft_edges=False):
    # layers over the molecule's own depth (autofocus off), as the probe is placed
    post = [("dofPost", {"layers": layers, "blur_size": 7.0, "soft_edges": soft_edges, "autofocus": False})]
    sty = style(post=post, lights=[light((0, 0, 10))], bgcolor=DARK, atom_scale=0.8)
    renderer = Renderer(ctx, SCENE, sty, size=SIZE)
    # centred on the probe: a fitted outline centre sits toward the (larger) front atom
    renderer.set_view(View(center=(0.0, 0.0, 0.0)))
    image = renderer.render_image().astype(float)
    renderer.release()
    return image


def probe_change(ctx, layers, sharp, soft_edges=False):
    """Mean change of the probe's pixels from `sharp` (the background around it is
    far in every case: a blurred glow of the probe there would be the same)."""
    mask = foreground(sharp.astype(np.uint8), DARK)
    columns = mask.any(axis=0)
    left = right = SIZE[0] // 2
    assert columns[left], "no probe atom in the middle"
    while columns[left - 1]:
        left -= 1
    while columns[right + 1]:
        right += 1
    assert right - left < SIZE[0] // 3, "the probe touches its neighbours on screen"
    region = np.zeros_like(mask)
    region[:, left:right + 1] = mask[:, left:right + 1]
    return float(np.abs(render(ctx, layers, soft_edges) - sharp).mean(axis=2)[region].mean())


NEAR = ([0.8, 0.85, 0.9, 0.95], [0.25, 0.75, 0.8, 0.9])     # the probe before TR0; between TR0, TR1
FAR = ([0.02, 0.05, 0.1, 0.15], [0.02, 0.05, 0.25, 0.75])   # the probe after TR3; between TR2, TR3


@pytest.mark.parametrize("whole,partway,soft_edges", [NEAR + (False,), FAR + (False,), FAR + (True,)],
                         ids=["near", "far", "far-soft-edges"])
def test_a_transition_mixes_in_proportion(gl_ctx, whole, partway, soft_edges):
    """The plain method mixes the blurred image in by the pixel's layer weight; soft
    edges mix the far layer the same way (the near layer goes by its blurred coverage)."""
    sharp = render(gl_ctx, SHARP, soft_edges)
    full = probe_change(gl_ctx, whole, sharp, soft_edges)
    half = probe_change(gl_ctx, partway, sharp, soft_edges)
    assert full > 2.5, f"the probe barely changes in the layer ({full:.1f})"
    assert 0.2 < half / full < 0.8, (half, full)
