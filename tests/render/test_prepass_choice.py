"""The impostors' depth pre-pass runs only where the quads overlap enough for it
to pay (impostors.PREPASS_MIN_OVERDRAW): water's three atoms are drawn in one
pass, a dense crystal with the pre-pass. Either way every pixel is a hit."""
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.impostors import PREPASS_MIN_OVERDRAW, prepass_pays, proxy_area
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

SIZE = (256, 192)


def passes_drawn(ctx, name, style="default"):
    renderer = Renderer(ctx, read_molecule(BUNDLED_MOLECULES / name), load_style(style), size=SIZE,
                        geometry="impostor", profile=True)
    try:
        renderer.render_frame()
        ctx.finish()
        overdraw = renderer._drawables.overdraw(renderer.frame())
        return set(renderer.timer.results_ms()), overdraw, renderer.render_image()
    finally:
        renderer.release()


@pytest.mark.parametrize("name, prepass", [("water.xyz", False), ("nacl_rocksalt_3x3x3.extxyz", True)])
def test_the_prepass_runs_where_quads_overlap(gl_ctx, name, prepass):
    passes, overdraw, image = passes_drawn(gl_ctx, name)
    assert ("depth prepass" in passes) == prepass
    assert (overdraw >= PREPASS_MIN_OVERDRAW) == prepass
    assert foreground(image).any()


@pytest.mark.parametrize("style", ["education", "advertisement"])
def test_shadowed_shading_takes_the_prepass_at_low_overdraw(gl_ctx, style):
    # C60 overlaps little (overdraw about 1.3), but shading that reads shadow maps is
    # dear enough that shading only the visible fragments pays (1.15x / 1.27x measured)
    passes, overdraw, image = passes_drawn(gl_ctx, "c60.xyz", style)
    assert overdraw < PREPASS_MIN_OVERDRAW
    assert "depth prepass" in passes
    assert foreground(image).any()


def test_the_rule():
    assert prepass_pays((100, 100), 10, overdraw=1.0, shadowed=True)
    assert not prepass_pays((100, 100), 20_000, overdraw=1.0, shadowed=True)
    assert not prepass_pays((100, 100), 10, overdraw=1.0)
    assert prepass_pays((100, 100), 10, overdraw=3.0)
    assert not prepass_pays((100, 100), 20_000, overdraw=3.0), "more quads than pixels: vertices dominate"


def test_proxy_area_is_the_quads_area():
    import numpy as np
    atom = np.array([[0, 0, 0, 0.5, 1, 1, 1]], np.float32)
    bond = np.array([[0, 0, 0, 2, 0, 0, 0.25, 1, 1, 1]], np.float32)
    assert proxy_area(atom, False) == pytest.approx(1.0)
    assert proxy_area(bond, True) == pytest.approx(2 * 0.25 * (2 + 0.25))
