"""The shadow maps are drawn again only when something moved relative to the light,
and a moving view's shadow is cheaper but still there (render/shadows.py)."""

import moderngl
import numpy as np
import pytest

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render import shadows
from molstyle.render.renderer import Renderer
from molstyle.resources import shaders_dir
from tests.scenes import light, molecule, style

SIZE = (160, 120)
LARGE = (640, 480)
PAIR = molecule(["C", "C"], [[-1.2, 1.2, 1.2], [0.6, -0.6, -0.5]])
FROM = (-10, 10, 10)


class Moving:
    """A frame as the renderer makes it while the view moves (Frame.interacting)."""

    interacting = True

    def __init__(self, frame):
        self._frame = frame

    def __getattr__(self, name):
        return getattr(self._frame, name)


@pytest.fixture
def map_draws(monkeypatch):
    """Counts the clears of shadow-map framebuffers: one per map drawn."""
    counted = []
    clear = moderngl.Framebuffer.clear

    def counting(fbo, *args, **kwargs):
        if fbo.depth_attachment is not None and not fbo.color_attachments:
            counted.append(fbo)
        return clear(fbo, *args, **kwargs)
    monkeypatch.setattr(moderngl.Framebuffer, "clear", counting)
    return counted


def renderer_for(gl_ctx, movable=True, kind="soft", size=SIZE):
    lights = [light(FROM, shadow=kind, strength=1.0, movable=movable)]
    return Renderer(gl_ctx, PAIR, style(lights=lights, atom_scale=0.7), size=size)


def image_of(renderer):
    return renderer.render_image().astype(int)


def test_a_still_frame_reuses_the_maps_and_looks_the_same(gl_ctx, map_draws):
    renderer = renderer_for(gl_ctx)
    first = image_of(renderer)
    drawn = len(map_draws)
    assert drawn == 1, "the first frame draws its one map"
    second = image_of(renderer)
    assert len(map_draws) == drawn, "a still frame drew its shadow map again"
    assert np.array_equal(first, second)
    renderer.release()


def test_a_turned_view_redraws_the_maps_as_a_fresh_renderer_would(gl_ctx, map_draws):
    turned = View(rotation=rotation_matrix(0, 25, 0))
    renderer = renderer_for(gl_ctx)
    image_of(renderer)
    renderer.set_view(turned)
    moved = image_of(renderer)
    assert len(map_draws) == 2, "a movable light's map must follow a turning camera"
    fresh = renderer_for(gl_ctx)
    fresh.set_view(turned)
    assert np.array_equal(moved, image_of(fresh))
    for r in (renderer, fresh):
        r.release()


def test_new_shadow_settings_redraw_the_maps(gl_ctx, map_draws):
    renderer = renderer_for(gl_ctx, kind="hard")
    hard = image_of(renderer)
    renderer.set_style(style(lights=[light(FROM, shadow="soft", strength=1.0)], atom_scale=0.7))
    soft = image_of(renderer)
    assert len(map_draws) == 2 and not np.array_equal(hard, soft)
    renderer.release()


def moving_render(renderer):
    still_frame = renderer.frame
    renderer.frame = lambda: Moving(still_frame())
    try:
        return image_of(renderer)
    finally:
        del renderer.frame


def test_a_moving_view_keeps_its_shadow_with_fewer_taps_and_texels(gl_ctx):
    # big enough that the still map is above MIN_MAP_SIZE
    plain = Renderer(gl_ctx, PAIR, style(lights=[light(FROM)], atom_scale=0.7), size=LARGE)
    unshadowed = image_of(plain)
    renderer = renderer_for(gl_ctx, size=LARGE)
    still = image_of(renderer)
    still_taps, still_sizes = renderer.shadows.taps(), [m.size for m in renderer.shadows.maps]
    moving = moving_render(renderer)
    moving_taps, moving_sizes = renderer.shadows.taps(), [m.size for m in renderer.shadows.maps]
    assert still_taps == [shadows.PCF_TAPS] and moving_taps == [1], (still_taps, moving_taps)
    assert moving_sizes[0] < still_sizes[0], (still_sizes, moving_sizes)
    shadowed = {name: ((unshadowed - image).mean(axis=2) > 30).sum()
                for name, image in (("still", still), ("moving", moving))}
    assert shadowed["still"] > 100, shadowed
    assert shadowed["moving"] >= 0.7 * shadowed["still"], f"the moving frame lost its shadow: {shadowed}"
    # the next still frame is the still picture again
    assert np.array_equal(image_of(renderer), still)
    for r in (plain, renderer):
        r.release()


def test_pcf_taps_match_the_shader():
    text = (shaders_dir() / "common" / "shadows.glsl").read_text()
    assert f"#define PCF_TAPS {shadows.PCF_TAPS}" in text
