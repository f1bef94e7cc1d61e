"""Renderers on one GL context share its compiled programs (render/programs.py)."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.render.programs import context_programs, release_context_programs
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

SIZE = (96, 72)


@pytest.fixture
def caffeine():
    return read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")


def own_programs(molecule, style, ctx, **options):
    """The image the old way: a renderer that compiles its own programs."""
    Renderer.share_programs = False
    try:
        return render_array(molecule, style, size=SIZE, ctx=ctx, **options)
    finally:
        Renderer.share_programs = True


def test_a_second_renderer_compiles_nothing(gl_ctx, caffeine):
    style = load_style("education")
    render_array(caffeine, style, size=SIZE, ctx=gl_ctx)
    cache = context_programs(gl_ctx)
    compiled = cache.compiled
    assert compiled > 0 and len(cache) >= 1
    renderer = Renderer(gl_ctx, caffeine, style, size=SIZE)
    try:
        assert renderer.programs is cache
        renderer.render_image()
    finally:
        renderer.release()
    assert cache.compiled == compiled


def test_shared_programs_give_the_same_pixels_in_any_order(gl_ctx, caffeine):
    """Uniforms are set per draw, so styles rendered in between leave no trace."""
    styles = [load_style(name) for name in ("default", "education", "advertisement", "default")]
    expected = {id(s): own_programs(caffeine, s, gl_ctx) for s in styles}
    for style in styles + styles[::-1]:
        image = render_array(caffeine, style, size=SIZE, ctx=gl_ctx, antialias=True)
        assert np.array_equal(image, own_programs(caffeine, style, gl_ctx, antialias=True))
        assert np.array_equal(render_array(caffeine, style, size=SIZE, ctx=gl_ctx), expected[id(style)])


def test_a_renderer_of_its_own_compiles_and_releases_its_programs(gl_ctx, caffeine):
    Renderer.share_programs = False
    try:
        renderer = Renderer(gl_ctx, caffeine, load_style("default"), size=SIZE)
    finally:
        Renderer.share_programs = True
    renderer.render_image()
    own = renderer.programs
    assert own is not context_programs(gl_ctx) and not own.shared and own.compiled > 0
    renderer.release()
    assert len(own) == 0


def test_the_cache_goes_with_its_context(gl_ctx, caffeine):
    style = load_style("default")
    before = render_array(caffeine, style, size=SIZE, ctx=gl_ctx)
    old = context_programs(gl_ctx)
    release_context_programs(gl_ctx)
    assert len(old) == 0                       # its programs released
    fresh = context_programs(gl_ctx)
    assert fresh is not old and fresh.compiled == 0
    assert np.array_equal(render_array(caffeine, style, size=SIZE, ctx=gl_ctx), before)
    assert fresh.compiled > 0
