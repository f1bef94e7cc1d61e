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


def test_the_maps_are_drawn_again_only_when_something_moved(gl_ctx, map_draws):
    renderer = renderer_for(gl_ctx)
    first = image_of(renderer)
    assert len(map_draws) == 1, "the first frame draws its one map"
    assert np.array_equal(first, image_of(renderer))
    assert len(map_draws) == 1, "a still frame drew its shadow map again"
    # a movable light's map follows a turning camera, and shows what a fresh renderer shows
    turned = View(rotation=rotation_matrix(0, 25, 0))
    renderer.set_view(turned)
    moved = image_of(renderer)
    assert len(map_draws) == 2, "the turned view did not redraw the map"
    fresh = renderer_for(gl_ctx)
    fresh.set_view(turned)
    assert np.array_equal(moved, image_of(fresh))
    fresh.release()
    # new shadow settings (hard: another polygon offset) redraw it too
    count = len(map_draws)
    renderer.set_style(style(lights=[light(FROM, shadow="hard", strength=1.0)], atom_scale=0.7))
    hard = image_of(renderer)
    assert len(map_draws) == count + 1 and not np.array_equal(hard, moved)
    renderer.release()


def moving_render(renderer):
    renderer.set_interacting(True)
    try:
        return image_of(renderer)
    finally:
        renderer.set_interacting(False)


def sizes_and_taps(shadow_pass):
    sizes = [m.size for m in shadow_pass.maps]
    return sizes, shadow_pass.taps() if hasattr(shadow_pass, "taps") else None


def test_a_moving_view_keeps_its_shadow_with_fewer_taps_and_texels(gl_ctx):
    # big enough that the still map is above MIN_MAP_SIZE
    plain = Renderer(gl_ctx, PAIR, style(lights=[light(FROM)], atom_scale=0.7), size=LARGE)
    unshadowed = image_of(plain)
    renderer = renderer_for(gl_ctx, size=LARGE)
    still = image_of(renderer)
    still_sizes, still_taps = sizes_and_taps(renderer.shadows)
    moving = moving_render(renderer)
    moving_sizes, moving_taps = sizes_and_taps(renderer.shadows)
    assert moving_sizes[0] < still_sizes[0], (still_sizes, moving_sizes)
    assert still_taps == [shadows.PCF_TAPS] and moving_taps == [1], (still_taps, moving_taps)
    glsl = (shaders_dir() / "common" / "shadows.glsl").read_text()
    assert f"#define PCF_TAPS {shadows.PCF_TAPS}" in glsl, "the taps counted are not the shader's"
    shadowed = {name: ((unshadowed - image).mean(axis=2) > 30).sum()
                for name, image in (("still", still), ("moving", moving))}
    assert shadowed["still"] > 100, shadowed
    assert shadowed["moving"] >= 0.7 * shadowed["still"], f"the moving frame lost its shadow: {shadowed}"
    # the next still frame is the still picture again
    assert np.array_equal(image_of(renderer), still)
    for r in (plain, renderer):
        r.release()
