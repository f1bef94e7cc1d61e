"""The present pass at a reduced scale costs what the pixels it draws cost
(issue 15): every target pixel is drawn once (the copy around the region where
the frame differs from the background, the upscale inside it; b4869e6 copied all
of it and upscaled the region over it), and the pack pass maps the depth buffer
to the molecule's depth range by one projective function (no branch on the
projection) that is the view distance the depth-buffer value stands for."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View
from molstyle.render.region import grown
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import light, style

SIZE = (320, 240)


@pytest.mark.parametrize("name", ["default", "education"])
def test_the_present_draws_every_pixel_once(gl_ctx, name):
    caffeine = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    renderer = Renderer(gl_ctx, caffeine, load_style(name), size=SIZE)
    texture = gl_ctx.texture(SIZE, 4)
    target = gl_ctx.framebuffer(color_attachments=[texture])
    query = gl_ctx.query(samples=True)
    try:
        renderer.set_view(View(zoom=0.5))     # the molecule in the middle half of the screen
        renderer.set_render_scale(0.6)
        frame = renderer.render_frame()
        assert renderer._chain.last_region is not None, "the molecule covers part of the screen"
        with query:
            renderer.present(frame, target)
        # the target's pixels once, and the pack pass's texels: the region at the
        # reduced size, grown by 2 for the 2x2 reads and by 1 beyond (upscale.py)
        _, _, w, h = grown(renderer._chain.last_region, 3, frame.size)
        assert query.samples == SIZE[0] * SIZE[1] + w * h
    finally:
        renderer.release()
        target.release()
        texture.release()


def view_distance(camera, d):
    """shaders/common/depth.glsl: linear_depth."""
    n, f, z = camera.near, camera.far, d * 2.0 - 1.0
    if camera.orthographic:
        return 0.5 * (z * (f - n) + f + n)
    return 2.0 * n * f / (f + n - z * (f - n))


@pytest.mark.parametrize("orthographic", [False, True])
def test_the_pack_maps_depth_to_the_molecule_range_by_view_distance(gl_ctx, orthographic):
    from molstyle.render.upscale import depth_map
    from tests.scenes import molecule
    mol = molecule(["C", "O"], [[0.0, 0.0, -4.0], [0.0, 0.0, 4.0]])
    renderer = Renderer(gl_ctx, mol, style(lights=(light((0, 0, 10)),), orthographic=orthographic), size=SIZE)
    try:
        frame = renderer.frame()
        camera, (front, back) = frame.camera, frame.depth_range
        a, b, c, e = depth_map(camera, front, back)
        for d in np.linspace(0.0, 0.999, 40):
            expected = np.clip((view_distance(camera, d) - front) / (back - front), 0.0, 1.0) * 254.0 / 255.0
            got = np.clip((a * d + b) / (c * d + e), 0.0, 254.0 / 255.0)
            assert got == pytest.approx(expected, abs=1e-4), (d, got, expected)
    finally:
        renderer.release()
