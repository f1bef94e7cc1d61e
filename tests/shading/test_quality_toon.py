"""Toon bands a designer can see: every band shows, evenly spaced, with contrast;
`steps` 1 is flat colour; shadows are banded like the light (issue 13, point 7)."""
import numpy as np

from molstyle.render.renderer import Renderer
from molstyle.shading.properties import srgb_to_linear
from molstyle.style.loader import load_style
from tests.scenes import foreground, light, molecule, style

SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
CARBON_GREY = 144
EDUCATION_LIGHT = (light((10.0, 10.0, 10.0)),)


def render(gl_ctx, mol, properties, lights=EDUCATION_LIGHT, size=(200, 200)):
    renderer = Renderer(gl_ctx, mol, style("toon", {"outline_bias": -1.0, **properties}, lights=lights),
                        size=size)
    image = renderer.render_image()
    renderer.release()
    return image


def bands(image):
    """Grey levels of a carbon sphere and the fraction of its pixels at each."""
    grey = image[foreground(image)][:, 0]
    levels, counts = np.unique(grey, return_counts=True)
    keep = counts > 0.002 * len(grey)     # edge pixels blended by nothing: none expected
    return levels[keep].astype(int), counts[keep] / len(grey)


def education_toon():
    return dict(load_style("education").shaders["school"].properties)


def test_education_sphere_shows_all_four_bands_with_contrast(gl_ctx):
    # (education keeps DESIGN.md's half-Lambert term: its darkest band is the
    # crescent away from the light; a squared term spreads all four evenly)
    levels, shares = bands(render(gl_ctx, SPHERE, education_toon()))
    assert len(levels) == 4, levels
    assert levels.max() - levels.min() >= 60, levels
    steps = np.diff(levels)
    assert steps.min() >= 18 and steps.max() <= 2 * steps.min(), f"uneven bands {levels}"
    levels, shares = bands(render(gl_ctx, SPHERE, {**education_toon(), "exponent": 2.0}))
    assert len(levels) == 4 and shares.min() >= 0.1, (levels, shares)
    assert levels.max() - levels.min() >= 60, levels
    steps = np.diff(levels)
    assert steps.min() >= 18 and steps.max() <= 2 * steps.min(), f"uneven bands {levels}"


def test_one_step_is_flat_colour(gl_ctx):
    props = {**education_toon(), "steps": 1, "ambient": 0.25}
    levels, shares = bands(render(gl_ctx, SPHERE, props))
    assert len(levels) == 1
    # the full colour under the light (plus ambient), not the ambient alone
    expected = 255 * (1.055 * (srgb_to_linear(CARBON_GREY) * 1.25) ** (1 / 2.4) - 0.055)
    assert abs(levels[0] - expected) <= 2, (levels, expected)


def test_shadows_are_banded(gl_ctx):
    # a small atom between a soft light and a big one: the shadow on the big one
    # must take band levels, not a gradient of in-between greys
    pair = molecule(["C", "C"], [(-1.0, 1.0, 1.6), (0.5, -0.5, -0.5)])
    props = {**education_toon(), "steps": 3}
    lit = render(gl_ctx, pair, props, lights=(light((-10, 10, 10)),))
    shadowed = render(gl_ctx, pair, props, lights=(light((-10, 10, 10), shadow="soft", strength=0.6),))
    assert (np.abs(lit.astype(int) - shadowed.astype(int)).max(axis=2) > 10).sum() > 200, "no shadow"
    levels, _ = bands(shadowed)
    assert len(levels) <= 3, f"{len(levels)} grey levels on a 3-band toon with a soft shadow: {levels}"
