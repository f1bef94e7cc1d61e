"""outlinePost at a reduced render scale keeps its lines' ink on screen (issue 15:
the moving picture keeps its outlines): the darkness the lines add to the
presented picture at scale 0.6 is within a fifth of what they add at full scale
(b4869e6 scaled the width, 0.9 pixels at 0.6, and lost a third of it)."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import light, style

SIZE = (400, 300)


def presented(ctx, molecule, post, scale):
    renderer = Renderer(ctx, molecule, style(post=post, lights=(light((0, 0, 10)),)), size=SIZE)
    texture = ctx.texture(SIZE, 4)
    target = ctx.framebuffer(color_attachments=[texture])
    try:
        renderer.set_render_scale(scale)
        renderer.present(renderer.render_frame(), target)
        return renderer.read_pixels(texture).astype(float).mean(axis=2)
    finally:
        renderer.release()
        target.release()
        texture.release()


@pytest.mark.parametrize("width", [1.5, 3.0])
def test_the_lines_keep_their_ink_at_a_reduced_scale(gl_ctx, width):
    caffeine = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    lines = [("outlinePost", {"width": width})]
    ink = {scale: float((presented(gl_ctx, caffeine, [], scale) - presented(gl_ctx, caffeine, lines, scale)).sum())
           for scale in (1.0, 0.6)}
    assert ink[1.0] > 255.0 * 500, ink          # lines there
    assert 0.8 < ink[0.6] / ink[1.0] < 1.2, ink
