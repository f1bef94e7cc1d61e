"""`gooch`: the cool-to-warm model of Gooch et al. 1998, one test per property."""
import numpy as np
import pytest

from molstyle.resources import shaders_dir
from tests.scenes import foreground
from tests.shading.probe import FRONT_LIGHT, SPHERE, halves, luminance, render, stylesheet

CARBON = 144          # sRGB grey of carbon


def gooch(gl_ctx, **properties):
    return render(gl_ctx, SPHERE, stylesheet("gooch", {"specular": 0.0, **properties}))


def test_front_lit_centre_is_k_warm(gl_ctx):
    # n.l = 1 at the centre: t = 1, I = k_warm = k_yellow + beta k_d (display values)
    image = render(gl_ctx, SPHERE, stylesheet("gooch", {"specular": 0.0}, lights=FRONT_LIGHT))
    centre = image[64, 64].astype(float)
    expected = np.array([102, 102, 0]) + 0.6 * CARBON
    assert np.abs(centre - expected).max() <= 3


def test_lit_side_is_warm_and_the_other_cool(gl_ctx):
    lit, dark = halves(gooch(gl_ctx))
    assert lit[:, 0].mean() > lit[:, 2].mean() + 40       # yellowish: red over blue
    assert dark[:, 2].mean() > dark[:, 0].mean() + 15     # bluish (t from 0.64 to 0 across it)


def test_cool_colours_the_side_away_from_the_light(gl_ctx):
    _, blue = halves(gooch(gl_ctx, cool=[0, 0, 102]))
    _, green = halves(gooch(gl_ctx, cool=[0, 102, 0]))
    assert green[:, 1].mean() > blue[:, 1].mean() + 30
    assert blue[:, 2].mean() > green[:, 2].mean() + 30


def test_warm_colours_the_lit_side(gl_ctx):
    yellow, _ = halves(gooch(gl_ctx, warm=[102, 102, 0]))
    magenta, _ = halves(gooch(gl_ctx, warm=[102, 0, 102]))
    assert magenta[:, 2].mean() > yellow[:, 2].mean() + 30
    assert yellow[:, 1].mean() > magenta[:, 1].mean() + 30


def test_alpha_brings_the_atom_colour_into_the_cool_side(gl_ctx):
    _, low = halves(gooch(gl_ctx, alpha=0.0))
    _, high = halves(gooch(gl_ctx, alpha=0.8))
    assert luminance(high).mean() > luminance(low).mean() + 20


def test_beta_brings_the_atom_colour_into_the_warm_side(gl_ctx):
    low, _ = halves(gooch(gl_ctx, beta=0.1))
    high, _ = halves(gooch(gl_ctx, beta=0.9))
    assert luminance(high).mean() > luminance(low).mean() + 20


def object_luminance(image):
    return luminance(image[foreground(image)])


def test_specular_adds_a_white_highlight(gl_ctx):
    plain = gooch(gl_ctx, specular=0.0)
    shiny = gooch(gl_ctx, specular=1.0)
    assert object_luminance(shiny).max() > object_luminance(plain).max() + 20


@pytest.mark.parametrize("low, high", [(8.0, 128.0)])
def test_shininess_narrows_the_highlight(gl_ctx, low, high):
    def bright(shininess):
        image = gooch(gl_ctx, specular=1.0, shininess=shininess)
        return int((object_luminance(image) > 235).sum())
    assert bright(low) > 2 * bright(high) > 0


def test_colour_values_reach_the_shader_as_display_values():
    # the paper mixes display colours: k_blue (0, 0, 0.4) reaches the shader as 0.4, once
    # per draw (Gooch.derive), not as linear light it turned back per fragment
    from molstyle.shading.registry import get
    uniforms = get("gooch").uniforms(get("gooch").defaults())
    assert uniforms["u_cool_srgb"] == pytest.approx((0.0, 0.0, 0.4))
    assert uniforms["u_warm_srgb"] == pytest.approx((0.4, 0.4, 0.0))
    assert "u_cool" not in uniforms and "linear_to_srgb(u_" not in (
        shaders_dir() / "shading" / "gooch.glsl").read_text()
