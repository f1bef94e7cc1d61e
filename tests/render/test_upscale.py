"""The present pass at a reduced render scale: a depth-aware upscale keeps the
silhouettes sharp and the colours (render/upscale.py), where bilinear smears them."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import erode, foreground, light, style

SIZE = (320, 240)
# flat colours (one toon band, no outline): every pixel is the background, an
# element's colour, or a mix of them at an edge
FLAT = style("toon", {"steps": 1, "outline_bias": -1.0}, lights=(light((0.0, 0.0, 10.0)),))


@pytest.fixture
def caffeine():
    return read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")


def presented(ctx, molecule, style, scale, edge_aware=True, size=SIZE):
    """What the window shows: the frame at `scale`, presented onto a full-size target."""
    renderer = Renderer(ctx, molecule, style, size=size)
    texture = ctx.texture(size, 4)
    target = ctx.framebuffer(color_attachments=[texture])
    try:
        renderer.set_render_scale(scale)
        renderer.presenter.edge_aware = edge_aware
        renderer.present(renderer.render_frame(), target)
        return renderer.read_pixels(texture)
    finally:
        renderer.release()
        target.release()
        texture.release()


def mixed_pixels(image, palette, tolerance=6):
    """Pixels that are none of the palette's colours: the edges' transitions."""
    distance = np.abs(image[:, :, None, :].astype(int) - palette[None, None, :, :].astype(int)).max(axis=3)
    return distance.min(axis=2) > tolerance


def silhouette_length(image):
    mask = foreground(image)
    return int((mask & ~erode(mask, 1)).sum())


@pytest.mark.parametrize("scale", [0.5, 0.6])   # 0.6: the adaptive floor (window/adaptive.py)
def test_silhouettes_stay_sharp_at_reduced_scale(gl_ctx, caffeine, scale):
    full = presented(gl_ctx, caffeine, FLAT, 1.0)
    palette = np.unique(full.reshape(-1, 3), axis=0)
    assert 3 <= len(palette) <= 6, "the flat style gives one colour per element"
    edge = silhouette_length(full)
    # transition width: mixed pixels per silhouette pixel
    width = {aware: mixed_pixels(presented(gl_ctx, caffeine, FLAT, scale, aware), palette).sum() / edge
             for aware in (True, False)}
    assert width[False] > 1.0             # bilinear: a ramp a low-resolution texel wide
    assert width[True] < 0.6 * width[False]
    # within a pixel: an anti-aliased edge (at 0.6 the bonds' colour splits, one
    # surface, are bilinear over 1.7 pixels and add to the count: 1.09 measured)
    assert width[True] < {0.5: 1.0, 0.6: 1.2}[scale]


@pytest.mark.parametrize("scale", [0.5, 0.6])
def test_the_upscale_keeps_shape_and_colours(gl_ctx, caffeine, scale):
    full = presented(gl_ctx, caffeine, FLAT, 1.0)
    error = {}
    for aware in (True, False):
        image = presented(gl_ctx, caffeine, FLAT, scale, aware)
        mask, expected = foreground(image), foreground(full)
        # the shape: pixels on the wrong side of the silhouette, per silhouette pixel
        assert (mask ^ expected).sum() / silhouette_length(full) < 1.5
        error[aware] = np.abs(image.astype(int) - full.astype(int)).mean()
    assert error[True] < error[False]
    inside = erode(foreground(full), 3)
    image = presented(gl_ctx, caffeine, FLAT, scale)
    assert np.abs(image[inside].astype(int) - full[inside].astype(int)).max(axis=1).mean() < 8


def test_outlines_keep_their_ink(gl_ctx, caffeine):
    """Hull outlines (ink behind each atom) stay as dark lines where bilinear greys them."""
    outlined = style("toon", {"steps": 1, "outline_bias": -1.0, "hull_size": 0.03},
                     lights=(light((0.0, 0.0, 10.0)),))
    full = presented(gl_ctx, caffeine, outlined, 1.0)
    ink = lambda image: int((image.max(axis=2) < 40).sum())
    sharp, soft = (presented(gl_ctx, caffeine, outlined, 0.5, aware) for aware in (True, False))
    assert ink(full) > 1000
    assert ink(sharp) > 1.4 * ink(soft)
    error = lambda image: np.abs(image.astype(int) - full.astype(int)).mean()
    assert error(sharp) < 0.85 * error(soft)


@pytest.mark.parametrize("name", ["default", "education", "advertisement"])
def test_at_full_scale_the_present_pass_is_a_copy(gl_ctx, caffeine, name):
    renderer = Renderer(gl_ctx, caffeine, load_style(name), size=SIZE)
    texture = gl_ctx.texture(SIZE, 4)
    target = gl_ctx.framebuffer(color_attachments=[texture])
    try:
        frame = renderer.render_frame()
        renderer.present(frame, target)
        assert np.array_equal(renderer.read_pixels(texture), renderer.read_pixels(frame))
    finally:
        renderer.release()
        target.release()
        texture.release()
