"""Adaptive resolution: a reduced render scale while moving, full quality at rest."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer, scaled_size
from molstyle.window.adaptive import (FIRST_SCALE, MAX_SCALE, MIN_SCALE, STEP,
                                      AdaptiveResolution, quantize)
from tests.scenes import foreground, light, molecule, style

SIZE = (192, 144)
CHAIN = molecule(["C", "O", "N"], [(-1.5, -0.4, 0.0), (0.0, 0.5, 0.3), (1.5, -0.2, -0.4)],
                 [(0, 1), (1, 2)])
# one-pixel lines at this size: sample_distance counts pixels of a 768-pixel-high image
EDGES = style(post=[("edgePost", {"edge_color": (255, 0, 255), "sample_distance": -(-768 // SIZE[1]),
                                  "fade_below": 0.0})], lights=(light((0, 0, 10)),))


def presented(gl_ctx, renderer):
    """What the window would show: the frame drawn by present() into a full-size target."""
    texture = gl_ctx.texture(renderer.size, 4)
    fbo = gl_ctx.framebuffer(color_attachments=[texture])
    try:
        renderer.present(renderer.render_frame(), fbo)
        return renderer.read_pixels(texture)
    finally:
        fbo.release()
        texture.release()


@pytest.mark.parametrize("geometry", ["mesh", "impostor"])
def test_reduced_scale_renders_fewer_pixels_and_presents_the_same_picture(gl_ctx, geometry):
    sty = style(post=[("ssaoPost", {})], lights=(light((0, 0, 10)),))
    renderer = Renderer(gl_ctx, CHAIN, sty, size=SIZE, geometry=geometry)
    try:
        full = presented(gl_ctx, renderer)
        renderer.set_render_scale(0.5)
        assert renderer.render_frame().size == scaled_size(SIZE, 0.5) == (96, 72)
        half = presented(gl_ctx, renderer)
        assert half.shape == full.shape and foreground(half).any()
        # the same picture, softer: silhouettes agree but for the upscaled rim
        xor = (solid(full) ^ solid(half)).sum()
        assert xor < 0.15 * solid(full).sum(), xor
        assert np.abs(full.astype(int) - half.astype(int)).mean() < 12
        # back at full quality: exactly the picture of a renderer that never moved
        renderer.set_render_scale(1.0)
        assert np.array_equal(presented(gl_ctx, renderer), full)
    finally:
        renderer.release()


def test_switching_scales_reuses_the_gbuffers(gl_ctx):
    renderer = Renderer(gl_ctx, CHAIN, EDGES, size=SIZE)
    try:
        full = renderer.gbuffer
        renderer.set_render_scale(0.5)
        half = renderer.gbuffer
        renderer.set_render_scale(1.0)
        assert renderer.gbuffer is full
        renderer.set_render_scale(0.5)
        assert renderer.gbuffer is half
        renderer.set_render_scale(0.01)
        assert renderer.render_scale > 0 and min(renderer.gbuffer.size) >= 1
        renderer.resize((100, 80))
        assert renderer.gbuffer.size == scaled_size((100, 80), renderer.render_scale)
        renderer.set_render_scale(1.0)
        assert renderer.render_frame().size == (100, 80)
    finally:
        renderer.release()


def solid(image):
    """Pixels well away from the white background (an upscaled rim is a blend)."""
    return (255 - image.astype(int)).max(axis=2) > 100


def test_edge_lines_keep_their_screen_width_at_reduced_scale(gl_ctx):
    # pixel-sized properties shrink with the scale: a 2-pixel stride at full size is
    # 1 pixel at half size, as wide on screen
    sty = style(post=[("edgePost", {"edge_color": (255, 0, 255), "sample_distance": 2 * -(-768 // SIZE[1]),
                                    "fade_below": 0.0})],
                lights=(light((0, 0, 10)),))
    renderer = Renderer(gl_ctx, CHAIN, sty, size=SIZE)
    try:
        def line_pixels():
            image = presented(gl_ctx, renderer).astype(int)
            return int((np.abs(image - [255, 0, 255]).max(axis=2) < 90).sum())
        full = line_pixels()
        renderer.set_render_scale(0.5)
        half = line_pixels()
        assert full > 50 and 0.6 * full < half < 1.6 * full, (full, half)
    finally:
        renderer.release()


# -- the policy (no window: a clock and frame times) ---------------------------------

def test_still_views_draw_at_full_quality():
    adaptive = AdaptiveResolution()
    assert adaptive.scale_for_frame(0.0) == 1.0
    assert not adaptive.full_frame_due(0.0) and adaptive.wait_s(0.0) is None


def test_a_drag_draws_reduced_then_one_full_frame_when_it_stops():
    adaptive = AdaptiveResolution(budget_s=0.05, settle_s=0.2)
    adaptive.view_changed(1.0)
    scale = adaptive.scale_for_frame(1.0)
    assert scale == FIRST_SCALE
    adaptive.frame_done(scale, 0.03, 1.03)
    assert not adaptive.full_frame_due(1.1)
    assert adaptive.wait_s(1.1) == pytest.approx(0.1)
    assert adaptive.full_frame_due(1.25)
    assert adaptive.scale_for_frame(1.25) == 1.0
    adaptive.frame_done(1.0, 0.2, 1.45)
    assert not adaptive.full_frame_due(2.0) and adaptive.wait_s(2.0) is None


def test_the_scale_follows_the_frame_time_within_bounds():
    adaptive = AdaptiveResolution(budget_s=0.05, settle_s=10.0)
    adaptive.view_changed(0.0)
    scales = []
    for _ in range(12):   # far too slow: down to the floor, never below
        scale = adaptive.scale_for_frame(0.0)
        adaptive.frame_done(scale, 0.5 * (scale / 0.5) ** 2, 0.0)
        scales.append(adaptive.interactive_scale)
    assert scales == sorted(scales, reverse=True) and scales[-1] == MIN_SCALE
    for _ in range(20):   # far too fast: up to full size, never above
        scale = adaptive.scale_for_frame(0.0)
        adaptive.frame_done(scale, 0.001, 0.0)
    assert adaptive.interactive_scale == MAX_SCALE


def test_the_scale_settles_where_the_budget_is_met():
    # a renderer whose frame costs 10 ms + 80 ms x scale^2: the budget of 50 ms
    # is met at scale 0.71; the policy should get there and stay
    adaptive = AdaptiveResolution(budget_s=0.05, settle_s=10.0)
    adaptive.view_changed(0.0)
    for _ in range(30):
        scale = adaptive.scale_for_frame(0.0)
        adaptive.frame_done(scale, 0.010 + 0.080 * scale ** 2, 0.0)
    assert abs(adaptive.interactive_scale - 0.71) <= STEP


def test_quantize():
    assert quantize(0.01) == MIN_SCALE and quantize(3.0) == MAX_SCALE
    assert quantize(0.52) == 0.6 and quantize(0.66) == 0.7 and quantize(0.84) == 0.8
