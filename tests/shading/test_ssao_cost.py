"""ssaoPost shades the molecule's pixels only (issue #15).

llvmpipe runs both sides of a branch, so a background pixel that returned at once
cost as much as one on the molecule; a fragment that fails the early depth test
is never shaded. Counted here with occlusion queries: the samples each of the
effect's draws let through. The occlusion and both blurs (half resolution) pass
exactly the texels of the surface; the blend exactly the molecule's pixels, and
everywhere in its region where an effect before it may have drawn on the
background (which the blend must then carry over, as the picture shows).
"""
import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style, watch_post_draws

SIZE = (160, 120)
# three spheres a little apart: much of their rectangle is background
TRIO = molecule(["C", "C", "O"], [[-2.2, -0.8, 0], [2.2, -0.8, 0], [0, 1.6, 0.5]])
SSAO = ("ssaoPost", {"radius": 0.08, "ssao_factor": 2.0, "samples": 8, "blur_size": 4})
VIGNETTE = ("vignettePost", {})


def render(gl_ctx, post, monkeypatch, zoom=1.0):
    """The image, the depth buffer (rows from the bottom) and [(fragment, samples passed,
    scissor area)] of every post draw."""
    draws = []

    def counted(fragment, uniforms, run):
        query = gl_ctx.query(samples=True)
        with query:
            run()
        gl_ctx.finish()
        draws.append((fragment, query.samples))
    watch_post_draws(monkeypatch, counted)
    renderer = Renderer(gl_ctx, TRIO, style(post=post, lights=[light((0, 0, 10))], atom_scale=0.5), size=SIZE)
    renderer.set_view(View(zoom=zoom))
    try:
        image = renderer.render_image()
        depth = np.frombuffer(renderer.gbuffer.depth.read(), np.float32).reshape(SIZE[1], SIZE[0])
        region = renderer.last_frame.region
    finally:
        renderer.release()
        monkeypatch.undo()
    assert foreground(image).any(), "blank image"
    return image, depth, draws, region


def samples_of(draws, fragment):
    return [n for name, n in draws if name == fragment]


@pytest.mark.parametrize("zoom, framed", [(1.0, False), (0.6, True)], ids=["fills the view", "in a region"])
def test_the_occlusion_blur_and_blend_shade_the_molecule_only(gl_ctx, monkeypatch, zoom, framed):
    _, depth, draws, region = render(gl_ctx, [SSAO], monkeypatch, zoom)
    assert (region is not None) == framed
    molecule_pixels = int((depth < 1.0).sum())
    surface_texels = int((depth[::2, ::2] < 1.0).sum())
    assert molecule_pixels < 0.6 * depth.size, "the scene leaves too little background to tell"
    assert samples_of(draws, "post/ssao.frag") == [surface_texels]
    assert samples_of(draws, "post/blur_bilateral.frag") == [surface_texels, surface_texels]
    assert samples_of(draws, "post/ssao_blend.frag") == [molecule_pixels]


def test_after_an_effect_that_drew_on_the_background_the_blend_carries_it_over(gl_ctx, monkeypatch):
    vignetted, _, _, _ = render(gl_ctx, [VIGNETTE], monkeypatch)
    image, depth, draws, _ = render(gl_ctx, [VIGNETTE, SSAO], monkeypatch)
    assert samples_of(draws, "post/ssao.frag") == [(depth[::2, ::2] < 1.0).sum()]   # still the surface only
    [blend] = samples_of(draws, "post/ssao_blend.frag")
    assert blend > (depth < 1.0).sum(), "the blend skipped background that the vignette darkened"
    background = np.flipud(depth >= 1.0)        # the image's rows from the top
    assert (vignetted[background] != 255).any(), "the vignette left the background alone"
    assert np.array_equal(image[background], vignetted[background])
