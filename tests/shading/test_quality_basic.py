"""`basic` reads as a studio render (issue 13, point 4): highlights that follow
smoothness up to 1, and metals that reflect an environment instead of going black."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SPHERE = molecule(["O"], [(0.0, 0.0, 0.0)])     # red: a white highlight stands out
DARK = (28, 32, 42)


def render(gl_ctx, properties, mol=SPHERE):
    renderer = Renderer(gl_ctx, mol, style("basic", properties, lights=(light((-6, 7, 10)),), bgcolor=DARK),
                        size=(240, 240))
    image = renderer.render_image().astype(int)
    renderer.release()
    return image


def highlight_pixels(image):
    """Pixels of the red sphere that the highlight turns near white."""
    return int(((image[..., 1] > 200) & (image[..., 2] > 200)).sum())


@pytest.mark.parametrize("smoothness", [0.9, 1.0])
def test_smooth_surfaces_show_a_highlight(gl_ctx, smoothness):
    # (a point light's GGX lobe at smoothness 1 was under a pixel: 5 pixels, 25 at 0.9)
    area = highlight_pixels(render(gl_ctx, {"smoothness": smoothness}))
    assert area >= 60, f"smoothness {smoothness}: a highlight of {area} pixels"


def test_the_highlight_narrows_as_smoothness_grows(gl_ctx):
    matte = render(gl_ctx, {"smoothness": 0.0})[..., 1]
    spread = [int((render(gl_ctx, {"smoothness": s})[..., 1] > matte + 25).sum()) for s in (0.7, 0.85, 1.0)]
    assert spread[0] > spread[1] > spread[2] > 0, spread


@pytest.mark.parametrize("smoothness", [0.3, 0.6, 0.9])
def test_metal_reads_as_metal_not_black(gl_ctx, smoothness):
    carbon = molecule(["C"], [(0.0, 0.0, 0.0)])
    metal = render(gl_ctx, {"smoothness": smoothness, "metallic": 1.0}, carbon)
    plastic = render(gl_ctx, {"smoothness": smoothness, "metallic": 0.0}, carbon)
    mask = foreground(plastic.astype(np.uint8), DARK)
    assert metal[mask].mean() >= 0.85 * plastic[mask].mean(), (metal[mask].mean(), plastic[mask].mean())
    # it reflects the studio, bright above and dark below, more than the plastic shows
    h = metal.shape[0]
    upper, lower = mask.copy(), mask.copy()
    upper[h // 2:], lower[:h // 2] = False, False

    def contrast(image):
        return image[upper].mean() - image[lower].mean()

    assert contrast(metal) > contrast(plastic) + 5, (contrast(metal), contrast(plastic))
