"""outlinePost searches only the rings of samples that can ink (issue 15: a
1.5-pixel line, 1.1 pixels at render scale 0.6, searches one ring of the two its
window holds; llvmpipe pays for a masked-off sample as for any other), and loses
none: every sample nearer than the width + 0.5 (the ones that ink) lies on a
ring it searches, and the lines are the ones the full search draws, at full and
at reduced scale."""
import math

import numpy as np
import pytest

from molstyle.render.effects.outline_post import rings, width_pixels
from molstyle.render.renderer import Renderer
from tests.scenes import light, molecule, style


@pytest.mark.parametrize("width", np.linspace(0.5, 8.0, 31))
def test_every_sample_within_the_width_is_on_a_searched_ring(width):
    searched = rings(width)
    for r in range(1, 12):
        for offset in ((r, 0), (r, r)):
            if math.hypot(*offset) < width + 0.5:
                assert r <= searched, (width, offset, searched)


@pytest.mark.parametrize("scale", [1.0, 0.6])
def test_a_line_searches_one_ring_where_its_window_holds_two(scale):
    width = width_pixels(1.5, scale, scale)
    assert math.ceil(width + 0.5) == 2 and rings(width) == 1


@pytest.mark.parametrize("scale", [1.0, 0.6])
def test_the_lines_are_the_full_search_s(gl_ctx, scale):
    # the same frame with the search over the whole window (every ring) and over
    # the rings in reach: the same pixels
    chain = molecule(["C", "O", "N", "C"], [(-2.2, 0.0, 0.0), (-0.7, 0.6, 0.5), (0.7, -0.4, -0.5), (2.1, 0.3, 0.2)],
                     [(0, 1), (1, 2), (2, 3)])
    plain = Renderer(gl_ctx, chain, style(lights=(light((0, 0, 10)),)), size=(400, 300))
    plain.set_render_scale(scale)
    unlined = plain.render_image().astype(int)
    plain.release()
    sty = style(post=[("outlinePost", {"width": 1.5})], lights=(light((0, 0, 10)),))
    renderer = Renderer(gl_ctx, chain, sty, size=(400, 300))
    try:
        renderer.set_render_scale(scale)
        searched = renderer.render_image()
        import molstyle.render.effects.outline_post as outline
        original = outline.rings
        outline.rings = lambda w: math.ceil(w + 0.5)
        try:
            everything = renderer.render_image()
        finally:
            outline.rings = original
        inked = (np.abs(searched.astype(int) - unlined).max(axis=2) > 40).sum()
        assert inked > 200, f"lines drawn ({inked} pixels)"
        assert np.array_equal(searched, everything)
    finally:
        renderer.release()
