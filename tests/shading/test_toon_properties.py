"""toon's banding formula, measured pixel by pixel on a rendered sphere (issue #16).

A sphere lit from the viewer in orthographic projection has n.l = sqrt(1 - (r/R)^2)
at distance r from its centre (R its radius on screen), so the band every pixel
should show follows from the formula
    band  = clamp(floor(s * max(a(n.l)+b, 0)^g / (a+b)^g), 0, s-1)
    light = (a+b)^g * ((band + 1) / s)^2.2
(issue #13: the bands evenly spaced in display brightness, the brightest the full
colour) with non-default a (scale), b (bias), g (exponent), s (steps). A pixel counts as
right if it shows the band of a point within a pixel of its centre (the border
between two bands falls somewhere inside a pixel).
"""
import numpy as np

from molstyle.render.renderer import Renderer
from molstyle.shading.properties import srgb_to_linear
from tests.scenes import foreground, light, molecule, style

SIZE = (160, 160)
BASE = (220, 220, 220)
PROPERTIES = {"scale": 0.5, "bias": 0.2, "exponent": 2.5, "steps": 5, "ambient": 0.1,
              "outline_bias": -1.0}
TOON_GAMMA = 2.2   # shaders/shading/toon.glsl: band k shows (k+1)/s of the light on screen
LINEAR = np.array([srgb_to_linear(v) for v in range(256)])


def render(ctx, properties, color=(255, 255, 255)):
    sty = style("toon", properties, lights=[light((0, 0, 10), color=color)], orthographic=True,
                element_colors={"C": BASE})
    renderer = Renderer(ctx, molecule(["C"], [(0, 0, 0)]), sty, size=SIZE)
    image = renderer.render_image()
    renderer.release()
    return image


def light_factor(nl, p):
    a, b, g, s = p["scale"], p["bias"], p["exponent"], p["steps"]
    top = max(a + b, 1e-6) ** g
    band = np.clip(np.floor(s * np.maximum(a * nl + b, 0.0) ** g / top), 0, s - 1)
    return top * ((band + 1) / s) ** TOON_GAMMA


def agreement(image, properties, color=(255, 255, 255)):
    """Share of the sphere's pixels whose colour the formula gives (per channel)."""
    mask = foreground(image)
    radius = np.sqrt(mask.sum() / np.pi)
    rows, cols = np.mgrid[0:SIZE[1], 0:SIZE[0]]
    r = np.hypot(cols + 0.5 - SIZE[0] / 2, rows + 0.5 - SIZE[1] / 2)
    inside = mask & (r < radius - 1.5)
    observed = LINEAR[image[inside]]                                 # (n, 3)
    base = np.array([srgb_to_linear(c) for c in BASE])
    tint = np.array([srgb_to_linear(c) for c in color])
    right = np.zeros(len(observed), bool)
    for dr in (-0.75, 0.0, 0.75):      # the band of a point within a pixel of the centre
        nl = np.sqrt(np.clip(1 - ((r[inside] + dr) / radius) ** 2, 0, 1))
        expected = base * (properties["ambient"] + tint * light_factor(nl, properties)[:, None])
        right |= (np.abs(observed - expected) < 0.01 + 0.02 * expected).all(axis=1)
    return right.mean(), len(np.unique(image[inside].reshape(-1, 3), axis=0))


def test_bands_fall_where_the_exponent_puts_them(gl_ctx):
    """The band borders follow (a(n.l)+b)^g / (a+b)^g: the exponent moves them."""
    share, bands = agreement(render(gl_ctx, PROPERTIES), PROPERTIES)
    assert bands == PROPERTIES["steps"]
    assert share > 0.97, f"only {share:.1%} of the sphere shows the band the formula gives"


def test_a_different_exponent_moves_the_borders(gl_ctx):
    """The test above can fail: the image for g = 1.2 does not fit the formula for 2.5."""
    other = {**PROPERTIES, "exponent": 1.2}
    share, _ = agreement(render(gl_ctx, other), PROPERTIES)
    assert share < 0.85
    assert agreement(render(gl_ctx, other), other)[0] > 0.97


def test_the_light_colour_tints_the_bands(gl_ctx):
    """Each band is the base colour times the light's colour (ambient aside)."""
    color = (255, 140, 40)
    image = render(gl_ctx, PROPERTIES, color=color)
    share, _ = agreement(image, PROPERTIES, color=color)
    assert share > 0.97, f"only {share:.1%} of the sphere shows the tinted band"
    lit = foreground(image) & (image[..., 0] > image[..., 2] + 20)
    assert lit.mean() > 0.2, "the orange light does not tint the sphere"
