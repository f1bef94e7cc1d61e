"""The impostors' depth pre-pass runs only where it pays (impostors.prepass_pays, from
bench/prepass.py): shading that reads shadow maps over quads that overlap and are
not tiny; plain shading only where quads cover a pixel many times over. Either way
every pixel is a hit."""
import dataclasses

import pytest

from molstyle.molecule import read_molecule
from molstyle.render.impostors import (PREPASS_MIN_OVERDRAW, PREPASS_MIN_OVERDRAW_SHADOWED,
                                       PREPASS_MIN_QUAD_PIXELS, prepass_pays, proxy_area)
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

SIZE = (256, 192)


def passes_drawn(ctx, molecule, style, size=SIZE):
    """(passes timed, overdraw, mean quad pixels, image) of one impostor frame."""
    if isinstance(molecule, str):
        molecule = read_molecule(BUNDLED_MOLECULES / molecule)
    if isinstance(style, str):
        style = load_style(style)
    renderer = Renderer(ctx, molecule, style, size=size, geometry="impostor", profile=True)
    try:
        renderer.render_frame()
        ctx.finish()
        frame = renderer.frame()
        drawables = renderer._drawables
        return (set(renderer.timer.results_ms()), drawables.overdraw(frame), drawables.quad_pixels(frame),
                renderer.render_image())
    finally:
        renderer.release()


@pytest.mark.parametrize("name", ["water.xyz", "nacl_rocksalt_3x3x3.extxyz"])
def test_plain_shading_draws_in_one_pass(gl_ctx, name):
    # even the dense crystal (about two quads a pixel) shades faster than it pre-passes
    passes, overdraw, _, image = passes_drawn(gl_ctx, name, "default")
    assert "depth prepass" not in passes
    assert overdraw < PREPASS_MIN_OVERDRAW
    assert foreground(image).any()


@pytest.mark.parametrize("style", ["education", "advertisement"])
def test_shadowed_shading_takes_the_prepass_where_quads_overlap(gl_ctx, style):
    # C60 overlaps little (overdraw about 1.3), but shading that reads shadow maps is
    # dear enough that shading only the visible fragments pays
    passes, overdraw, quad_pixels, image = passes_drawn(gl_ctx, "c60.xyz", style)
    assert PREPASS_MIN_OVERDRAW_SHADOWED <= overdraw < PREPASS_MIN_OVERDRAW
    assert quad_pixels >= PREPASS_MIN_QUAD_PIXELS
    assert "depth prepass" in passes
    assert foreground(image).any()


@pytest.fixture(scope="module")
def ribosome():
    return read_molecule(BUNDLED_MOLECULES / "9bhh.cif.gz", "first")


def every_atom(name):
    return dataclasses.replace(load_style(name), rules=())


def test_a_large_scene_of_tiny_quads_draws_in_one_pass(gl_ctx, ribosome):
    # 9BHH in ball-and-stick at 1024x768: 187k quads of about 6 pixels, 1.4 a pixel:
    # the pre-pass measured 1.32x the one-pass frame (b4869e6 took it: more pixels than quads)
    passes, overdraw, quad_pixels, image = passes_drawn(gl_ctx, ribosome, every_atom("default"), (1024, 768))
    assert 1.0 < overdraw < PREPASS_MIN_OVERDRAW and 3.0 < quad_pixels < 10.0
    assert "depth prepass" not in passes
    assert foreground(image).mean() > 0.2


def test_shadowed_shading_of_tiny_quads_draws_in_one_pass(gl_ctx, ribosome):
    # the same atoms with education's shadows at 640x480: quads of about 2 pixels
    passes, overdraw, quad_pixels, image = passes_drawn(gl_ctx, ribosome, every_atom("education"), (640, 480))
    assert overdraw >= PREPASS_MIN_OVERDRAW_SHADOWED and quad_pixels < PREPASS_MIN_QUAD_PIXELS
    assert "depth prepass" not in passes
    assert foreground(image).mean() > 0.2


def test_the_rule():
    assert prepass_pays(50.0, overdraw=1.2, shadowed=True)
    assert not prepass_pays(50.0, overdraw=0.6, shadowed=True), "nothing hidden to save"
    assert not prepass_pays(2.0, overdraw=1.2, shadowed=True), "tiny quads: the second pass dominates"
    assert not prepass_pays(50.0, overdraw=3.0), "plain shading is cheaper than the pre-pass"
    assert prepass_pays(50.0, overdraw=12.0)
    assert not prepass_pays(2.0, overdraw=12.0)


def test_proxy_area_is_the_quads_area():
    import numpy as np
    atom = np.array([[0, 0, 0, 0.5, 1, 1, 1]], np.float32)
    bond = np.array([[0, 0, 0, 2, 0, 0, 0.25, 0.5, 1, 1, 1, 1, 1, 1]], np.float32)
    assert proxy_area(atom, False) == pytest.approx(1.0)
    assert proxy_area(bond, True) == pytest.approx(2 * 0.25 * (2 + 0.25))
