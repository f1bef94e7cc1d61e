"""`hatch`: procedural pen-and-ink hatching, one test per property."""
import numpy as np

from tests.scenes import foreground
from tests.shading.probe import (BACK_LIGHT, FRONT_LIGHT, SIDE_LIGHT, SPACEFILL, SPHERE, crossings,
                                 halves, ink_fraction, luminance, render, stylesheet)

SCREEN = {"space": "screen", "albedo": 0.0, "ambient": 0.0}


def hatch(gl_ctx, lights=SIDE_LIGHT, angles=(0.0, 0.0, 0.0), **properties):
    doc = stylesheet("hatch", {**SCREEN, **properties}, lights=lights, representation=SPACEFILL)
    return render(gl_ctx, SPHERE, doc, angles=angles)


def stroke_direction(image) -> float:
    """Above 1: the strokes run along the rows (x); below 1: along the columns."""
    inside = foreground(image)
    lum = luminance(image)
    across_rows = np.abs(np.diff(lum, axis=0))[inside[1:] & inside[:-1]].mean()
    along_rows = np.abs(np.diff(lum, axis=1))[inside[:, 1:] & inside[:, :-1]].mean()
    return float(across_rows / max(along_rows, 1e-3))


def column_crossings(image) -> int:
    return crossings(image[16:112, 64])


def test_black_and_white_by_default(gl_ctx):
    image = hatch(gl_ctx)
    pixels = image[foreground(image)].astype(int)
    assert np.abs(pixels - pixels.mean(axis=1, keepdims=True)).max() <= 1   # grey levels only
    assert luminance(pixels).min() < 40


def test_density_follows_the_light(gl_ctx):
    lit, dark = halves(hatch(gl_ctx))
    assert (luminance(dark) < 128).mean() > (luminance(lit) < 128).mean() + 0.2


def test_space_object_strokes_turn_with_the_molecule(gl_ctx):
    # angle 0: horizontal strokes; a quarter turn of the molecule about the view axis
    # turns object-space strokes upright and leaves screen-space ones as they were
    turned = (0.0, 0.0, 90.0)
    screen = hatch(gl_ctx, lights=BACK_LIGHT, angles=turned, angle=0.0, layers=1, spacing=6.0)
    obj = hatch(gl_ctx, lights=BACK_LIGHT, angles=turned, angle=0.0, layers=1, space="object",
                spacing=2.0, object_spacing=0.3)
    assert stroke_direction(screen) > 2.0
    assert stroke_direction(obj) < 0.5


def test_spacing_sets_the_stroke_distance(gl_ctx):
    dense = hatch(gl_ctx, lights=BACK_LIGHT, angle=0.0, layers=1, spacing=4.0)
    sparse = hatch(gl_ctx, lights=BACK_LIGHT, angle=0.0, layers=1, spacing=12.0)
    assert column_crossings(dense) > 2 * column_crossings(sparse) > 0


def test_object_spacing_sets_the_stroke_distance_on_the_molecule(gl_ctx):
    common = dict(lights=BACK_LIGHT, angle=0.0, layers=1, space="object", spacing=2.0)
    dense = hatch(gl_ctx, object_spacing=0.15, **common)
    sparse = hatch(gl_ctx, object_spacing=0.6, **common)
    assert column_crossings(dense) > 2 * column_crossings(sparse) > 0


def test_object_space_strokes_thin_out_where_they_crowd(gl_ctx):
    # 0.02 angstrom is a third of a pixel here (170 strokes across the atom): the mip
    # levels keep whole strokes >= spacing / 2 pixels apart
    image = hatch(gl_ctx, lights=BACK_LIGHT, angle=0.0, layers=1, space="object",
                  spacing=8.0, object_spacing=0.02)
    assert 8 < column_crossings(image) <= 2 * 96 / 4


def test_line_width_thickens_the_strokes(gl_ctx):
    thin = hatch(gl_ctx, lights=BACK_LIGHT, layers=1, line_width=0.2)
    thick = hatch(gl_ctx, lights=BACK_LIGHT, layers=1, line_width=0.9)
    assert ink_fraction(thick) > ink_fraction(thin) + 0.3


def test_layers_add_cross_hatching(gl_ctx):
    one = hatch(gl_ctx, lights=BACK_LIGHT, layers=1, angle=0.0)
    two = hatch(gl_ctx, lights=BACK_LIGHT, layers=2, angle=0.0)
    assert ink_fraction(two) > ink_fraction(one) + 0.1
    assert stroke_direction(one) > 2.0 and 0.5 < stroke_direction(two) < 2.0   # a grid


def test_angle_turns_the_strokes(gl_ctx):
    flat = hatch(gl_ctx, lights=BACK_LIGHT, layers=1, angle=0.0)
    upright = hatch(gl_ctx, lights=BACK_LIGHT, layers=1, angle=90.0)
    assert stroke_direction(flat) > 2.0 > 0.5 > stroke_direction(upright)


def test_ink_colours_the_strokes(gl_ctx):
    red = hatch(gl_ctx, lights=BACK_LIGHT, ink=[255, 0, 0])
    pixels = red[foreground(red)].astype(int)
    assert (pixels[:, 0] > 200).all() and pixels[:, 1].min() < 60


def test_paper_colours_between_the_strokes(gl_ctx):
    yellow = hatch(gl_ctx, lights=FRONT_LIGHT, paper=[255, 255, 0])
    pixels = yellow[foreground(yellow)].astype(int)
    assert (pixels[:, 2] < pixels[:, 1] - 100).mean() > 0.3     # yellow paper shows


def test_albedo_darkens_by_the_atom_colour(gl_ctx):
    light_only = hatch(gl_ctx, lights=FRONT_LIGHT, albedo=0.0)
    with_colour = hatch(gl_ctx, lights=FRONT_LIGHT, albedo=1.0)   # carbon grey: darker
    assert ink_fraction(with_colour) > ink_fraction(light_only) + 0.1


def test_ambient_lightens_the_unlit_side(gl_ctx):
    dark = hatch(gl_ctx, lights=BACK_LIGHT, ambient=0.0)
    light = hatch(gl_ctx, lights=BACK_LIGHT, ambient=0.8)
    assert ink_fraction(dark) > ink_fraction(light) + 0.2


def test_stroke_spacing_follows_the_pixel_scale(gl_ctx):
    # at half the render scale (the window while the view moves) there are as many
    # strokes across the atom: the spacing is in style pixels, not device pixels
    import json
    from molstyle.render.renderer import Renderer
    from molstyle.style.loader import load_style_text
    doc = stylesheet("hatch", {**SCREEN, "angle": 0.0, "layers": 1, "spacing": 6.0}, lights=BACK_LIGHT,
                     representation=SPACEFILL)
    renderer = Renderer(gl_ctx, SPHERE, load_style_text(json.dumps(doc)), size=(256, 256))
    full = renderer.render_image()
    renderer.set_render_scale(0.5)
    half = renderer.render_image()
    renderer.release()
    assert half.shape[0] == 128
    strokes_full = crossings(full[32:224, 128])
    strokes_half = crossings(half[16:112, 64])
    assert strokes_full > 10 and abs(strokes_full - strokes_half) <= 2
