"""The post chain fills each effect's output outside its region with the
background (a clear) instead of copying the whole input (render/postchain.py)."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render import postchain
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

VIEWS = [View(), View(rotation=rotation_matrix(30, 60, 0), zoom=0.5, pan=(0.6, -0.3))]


def copy_input(chain):
    """The chain as it was: the whole input copied to the output first."""
    def background(output, frame):
        gbuffer = frame.gbuffer
        source = gbuffer.spare_fbo if output is gbuffer.color_fbo else gbuffer.color_fbo
        chain.ctx.copy_framebuffer(output, source)
    chain._background = background


def render(ctx, molecule, style, view, copying):
    renderer = Renderer(ctx, molecule, style, size=(240, 180))
    renderer.set_view(view)
    if copying:
        copy_input(renderer._chain)
    # stale pixels in the ping-pong target from an earlier frame must not show
    renderer.gbuffer.spare_fbo.clear(1.0, 0.0, 1.0, 1.0)
    image = renderer.render_image()
    region = renderer.last_frame.region
    renderer.release()
    return image, region


@pytest.mark.parametrize("style", ["advertisement", "education", "ligand-spotlight"])
@pytest.mark.parametrize("name", ["caffeine.xyz", "water.xyz", "c60.xyz"])
def test_same_pixels_as_copying_the_input(gl_ctx, style, name):
    molecule, sty = read_molecule(BUNDLED_MOLECULES / name), load_style(style)
    limited = 0
    for view in VIEWS:
        cleared, region = render(gl_ctx, molecule, sty, view, copying=False)
        copied, _ = render(gl_ctx, molecule, sty, view, copying=True)
        np.testing.assert_array_equal(cleared, copied)
        limited += region is not None
    assert limited >= 1, "some view puts the molecule in a smaller rectangle"


def test_no_full_screen_copy_in_the_chain(gl_ctx, monkeypatch):
    renderer = Renderer(gl_ctx, read_molecule(BUNDLED_MOLECULES / "c60.xyz"),
                        load_style("advertisement"), size=(240, 180))
    copies = []
    original = postchain.PostChain.run

    def counted(chain, frame):
        ctx = chain.ctx
        plain = ctx.copy_framebuffer
        ctx.copy_framebuffer = lambda *a, **k: copies.append(a) or plain(*a, **k)
        try:
            return original(chain, frame)
        finally:
            del ctx.copy_framebuffer
    monkeypatch.setattr(postchain.PostChain, "run", counted)
    renderer.render_frame()
    assert renderer.last_frame.region is not None
    assert len(renderer._chain.effects) >= 2
    assert copies == [], f"{len(copies)} full-screen copies in the post chain"
    renderer.release()
