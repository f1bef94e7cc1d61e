"""`toon`: hard bands of the modified Lambert term, and the dot-product outline."""
import numpy as np
import pytest

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.shading.properties import srgb_to_linear
from tests.scenes import foreground, light, molecule, style

SIZE = (200, 200)
FRONT = (light((0.0, 0.0, 10.0)),)          # a directional light from the viewer
CARBON_GREY = 144                           # the C colour, sRGB


def render(mol, properties, size=SIZE, angles=(0.0, 0.0, 0.0), gl_ctx=None):
    renderer = Renderer(gl_ctx, mol, style("toon", properties, lights=FRONT, orthographic=True),
                        size=size)
    renderer.set_view(View(rotation=rotation_matrix(*angles)))
    image = renderer.render_image()
    renderer.release()
    assert foreground(image).any(), "nothing drawn"
    return image


def radius_profile(image):
    """The pixels from the centre of the image to the sphere's edge, along +x."""
    h, w, _ = image.shape
    row = image[h // 2, w // 2:]
    inside = foreground(row[None])[0]
    edge = int(np.argmin(inside)) if not inside.all() else len(row)
    assert edge > 20, "the sphere is too small to count bands"
    return row[:edge]


def band_count(profile):
    return len({tuple(p) for p in profile})


def band_borders(profile):
    return [i for i in range(1, len(profile)) if (profile[i] != profile[i - 1]).any()]


SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
# exponent 2 turns the term into 1 - r^2 on a front-lit sphere, so even the
# outermost band of 8 is several pixels wide along the radius
BANDS = {"scale": 1.0, "bias": 0.0, "exponent": 2.0, "outline_bias": -1.0}


@pytest.mark.parametrize("steps", [1, 2, 3, 4, 6, 8])
def test_sphere_lit_from_the_front_shows_steps_bands(gl_ctx, steps):
    profile = radius_profile(render(SPHERE, {**BANDS, "steps": steps}, gl_ctx=gl_ctx))
    assert band_count(profile) == steps


def test_brightest_band_follows_the_formula(gl_ctx):
    # centre: n.l = 1, band index clamped to s-1, which shows the full light:
    # ambient + (a+b)^g * ((s-1+1)/s)^2.2 = ambient + 1
    steps, ambient = 4, 0.25
    profile = radius_profile(render(SPHERE, {**BANDS, "steps": steps, "ambient": ambient},
                                    gl_ctx=gl_ctx))
    linear = srgb_to_linear(CARBON_GREY) * (ambient + 1.0)
    expected = 255 * (1.055 * linear ** (1 / 2.4) - 0.055)
    assert abs(int(profile[0, 0]) - expected) <= 2


@pytest.mark.parametrize("change", [{"bias": 0.3}, {"exponent": 1.0}])
def test_bias_and_exponent_move_the_band_borders(gl_ctx, change):
    base = band_borders(radius_profile(render(SPHERE, {**BANDS, "steps": 4}, gl_ctx=gl_ctx)))
    moved = band_borders(radius_profile(render(SPHERE, {**BANDS, "steps": 4, **change},
                                               gl_ctx=gl_ctx)))
    assert moved != base
    assert len(moved) >= 1


def test_negative_bases_clamp_to_the_darkest_band(gl_ctx):
    # bias -0.5: everything with n.l < 0.5 has a negative base, so it is the ambient band
    profile = radius_profile(render(SPHERE, {**BANDS, "exponent": 1.0, "bias": -0.5, "steps": 2},
                                    gl_ctx=gl_ctx))
    darkest = profile[-1]
    r = np.arange(len(profile)) / len(profile)
    outer = profile[r > 0.9]
    assert (outer == darkest).all()
    assert band_count(profile) == 2


OUTLINE = (0, 0, 255)
BOND = molecule(["C", "C"], [(-1.2, 0.0, 0.0), (1.2, 0.0, 0.0)], [(0, 1)])


def outline_pixels(image):
    return int(np.all(image == np.array(OUTLINE, np.uint8), axis=2).sum())


def test_dot_product_outline_rings_a_sphere(gl_ctx):
    image = render(SPHERE, {"outline_bias": 0.4, "outline_color": OUTLINE}, gl_ctx=gl_ctx)
    profile = radius_profile(image)
    is_outline = np.all(profile == np.array(OUTLINE, np.uint8), axis=1)
    # dot <= 0.4 where r >= sqrt(1 - 0.4^2) = 0.92 of the radius
    assert not is_outline[: int(0.85 * len(profile))].any()
    assert is_outline[int(0.95 * len(profile)):].all()


def test_bond_seen_end_on_does_not_turn_to_outline(gl_ctx):
    # turned 60 degrees toward the viewer, the bond's normals are all almost perpendicular to the view:
    # the plain dot-product test would paint the visible stub in outline colour
    props = {"outline_bias": 0.4, "outline_color": OUTLINE}
    side = render(BOND, props, angles=(0.0, 0.0, 0.0), gl_ctx=gl_ctx)
    atoms_only = render(molecule(["C", "C"], [(-1.2, 0.0, 0.0), (1.2, 0.0, 0.0)]),
                        props, angles=(0.0, 60.0, 0.0), gl_ctx=gl_ctx)
    end_on = render(BOND, props, angles=(0.0, 60.0, 0.0), gl_ctx=gl_ctx)
    assert outline_pixels(side) > 0
    # the bond adds at most a thin rim to the atoms' outline, not a dark band
    added = outline_pixels(end_on) - outline_pixels(atoms_only)
    bond_pixels = int((foreground(end_on) & ~foreground(atoms_only)).sum())
    assert bond_pixels > 20, "the bond should show between the atoms"
    assert added < 0.35 * bond_pixels
