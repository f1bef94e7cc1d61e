"""ssaoPost while the view moves (issue #15): a cheaper occlusion, never none.

A frame whose `interacting` is true (render/frame.py: Frame.interacting; a frame
object that has it until then) runs the occlusion with fewer kernel taps
(moving_samples) and the same passes; the picture still darkens the crevice
between two touching spheres and leaves their open faces alone.
"""

import numpy as np
import pytest

from molstyle.render.effects.ssao import moving_samples
from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style, watch_post_draws

SIZE = (192, 144)
PAIR = molecule(["C", "C"], [[-1, 0, 0], [1, 0, 0]])   # touching at the image centre
SSAO = [("ssaoPost", {"radius": 0.08, "ssao_factor": 2.0, "samples": 12})]


def render(gl_ctx, post, interacting, monkeypatch):
    """The image, and (fragment shader, u_samples) of every post draw it took."""
    draws = []

    def recorded(fragment, uniforms, run):
        draws.append((fragment, dict(uniforms or {}).get("u_samples")))
        run()
    watch_post_draws(monkeypatch, recorded)
    renderer = Renderer(gl_ctx, PAIR, style(post=post, lights=[light((0, 0, 10))], atom_scale=1 / 1.7), size=SIZE)
    renderer.set_interacting(interacting)
    try:
        image = renderer.render_image().astype(int)
    finally:
        renderer.release()
        monkeypatch.undo()
    assert foreground(image.astype(np.uint8)).any(), "blank image"
    return image, draws


def crevice_and_faces(dark, plain):
    """Mean darkening at the contact and on the two spheres' open faces (their centres)."""
    h, w = dark.shape
    cy, cx = h // 2, w // 2
    cols = np.nonzero(foreground(plain.astype(np.uint8)).any(axis=0))[0]
    quarter = (cols.max() - cols.min()) // 4
    faces = (dark[cy - 2:cy + 3, cx - quarter - 2:cx - quarter + 3].mean()
             + dark[cy - 2:cy + 3, cx + quarter - 2:cx + quarter + 3].mean()) / 2
    return dark[cy - 6:cy + 7, cx - 3:cx + 4].mean(), faces


@pytest.mark.parametrize("declared, expected", [(8, 4), (12, 6), (32, 16), (5, 4), (3, 3), (1, 1)])
def test_moving_samples_halve_but_keep_four(declared, expected):
    assert moving_samples(declared) == expected


def test_a_moving_frame_takes_fewer_taps_and_still_darkens_the_crevice(gl_ctx, monkeypatch):
    plain, _ = render(gl_ctx, [], False, monkeypatch)
    still, still_draws = render(gl_ctx, SSAO, False, monkeypatch)
    moved, moved_draws = render(gl_ctx, SSAO, True, monkeypatch)
    # structurally cheaper: the same passes, the occlusion with half the kernel's taps
    assert [name for name, _ in moved_draws] == [name for name, _ in still_draws]
    taps = {kind: [n for name, n in draws if name == "post/ssao.frag"]
            for kind, draws in (("still", still_draws), ("moving", moved_draws))}
    assert taps == {"still": [12], "moving": [6]}, taps
    # and still occlusion: the crevice darkens, the open faces do not
    crevice, faces = crevice_and_faces((plain - moved).mean(axis=2), plain)
    still_crevice, _ = crevice_and_faces((plain - still).mean(axis=2), plain)
    assert crevice > 8 and crevice > 0.6 * still_crevice, (crevice, still_crevice)
    assert faces < 1.5, faces


def test_the_steps_of_a_drag_do_not_pile_up_depth_targets(gl_ctx):
    # each render scale is another G-buffer size; the pass keeps the objects of one
    renderer = Renderer(gl_ctx, PAIR, style(post=SSAO, lights=[light((0, 0, 10))], atom_scale=1 / 1.7), size=SIZE)
    try:
        for scale in (0.6, 0.7, 0.8, 0.9, 1.0):
            renderer.set_render_scale(scale)
            renderer.render_frame()
        mask = renderer._chain.effects[0]._mask
        assert len(mask._copies) == 1 and len(mask._depth) <= 1
    finally:
        renderer.release()
