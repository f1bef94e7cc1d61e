"""Renderer properties that can fail: projection, lights, colours, background."""
import numpy as np
import pytest

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SIZE = (160, 120)


def render(gl_ctx, mol, sty, view=View(), size=SIZE):
    renderer = Renderer(gl_ctx, mol, sty, size=size)
    renderer.set_view(view)
    image = renderer.render_image()
    renderer.release()
    assert foreground(image, sty.camera.bgcolor).any(), "blank image"
    assert not foreground(image, sty.camera.bgcolor).all(), "no background left"
    return image


def sphere_widths(image, bgcolor=(255, 255, 255)):
    """Widths in pixels of the left and right objects (split at the image centre)."""
    mask = foreground(image, bgcolor)
    half = mask.shape[1] // 2
    return [int(mask[:, cols].any(axis=0).sum()) for cols in (slice(0, half), slice(half, None))]


def two_spheres_at_depths():
    # equal carbons, the left one 8 Å nearer the viewer than the right one
    return molecule(["C", "C"], [[-2.5, 0, 4], [2.5, 0, -4]])


def test_orthographic_keeps_equal_spheres_equal(gl_ctx):
    left, right = sphere_widths(render(gl_ctx, two_spheres_at_depths(), style(orthographic=True)))
    assert left > 5 and abs(left - right) <= 1


def test_perspective_makes_the_nearer_sphere_larger(gl_ctx):
    left, right = sphere_widths(render(gl_ctx, two_spheres_at_depths(), style(orthographic=False)))
    assert left > right + 2


def halves_brightness(image):
    mask = foreground(image)
    gray = image.mean(axis=2)
    cols = np.nonzero(mask.any(axis=0))[0]
    middle = (cols.min() + cols.max()) // 2
    left = gray[:, :middle][mask[:, :middle]].mean()
    right = gray[:, middle + 1:][mask[:, middle + 1:]].mean()
    return left, right


def test_light_from_the_left_brightens_the_left_half(gl_ctx):
    image = render(gl_ctx, molecule(["C"], [[0, 0, 0]]), style(lights=[light((-10, 0, 0))]))
    left, right = halves_brightness(image)
    assert left > right + 20


def test_fixed_light_turns_with_the_molecule_movable_does_not(gl_ctx):
    mol = molecule(["C"], [[0, 0, 0]])
    turned = View(rotation=rotation_matrix(0, 180, 0))
    fixed = render(gl_ctx, mol, style(lights=[light((-10, 0, 0), movable=False)]), turned)
    movable = render(gl_ctx, mol, style(lights=[light((-10, 0, 0), movable=True)]), turned)
    fixed_left, fixed_right = halves_brightness(fixed)
    movable_left, movable_right = halves_brightness(movable)
    assert fixed_right > fixed_left + 20, "a fixed light turned half a turn lights from the right"
    assert movable_left > movable_right + 20, "a movable light stays on the left"


def test_half_bonds_take_their_atoms_colours(gl_ctx):
    # O at the left, H far to the right, a long bond between, on a dark background:
    # the bond's left half is red and its right half white
    mol = molecule(["O", "H"], [[-3, 0, 0], [3, 0, 0]], bonds=[(0, 1)])
    dark = (30, 30, 30)
    image = render(gl_ctx, mol, style(lights=[light((0, 0, 10))], atom_scale=0.15, bgcolor=dark))
    middle = SIZE[1] // 2
    row = image[middle].astype(int)
    cols = np.nonzero(foreground(image, dark)[middle])[0]
    span = cols.max() - cols.min()
    assert span > SIZE[0] // 2, "the bond spans the molecule"
    left_bond = row[cols.min() + span // 3]
    right_bond = row[cols.max() - span // 3]
    assert left_bond[0] > 120 and left_bond[0] > left_bond[1] + 60, f"red half: {left_bond}"
    assert right_bond.min() > 150 and np.ptp(right_bond) < 30, f"white half: {right_bond}"


@pytest.mark.parametrize("bgcolor", [(255, 255, 255), (12, 34, 56), (0, 0, 0)])
def test_background_colour_is_exact(gl_ctx, bgcolor):
    image = render(gl_ctx, molecule(["C"], [[0, 0, 0]]), style(bgcolor=bgcolor))
    assert tuple(image[0, 0]) == bgcolor and tuple(image[-1, -1]) == bgcolor


@pytest.mark.parametrize("shader", ["default", "basic"])
def test_oxygen_is_red(gl_ctx, shader):
    image = render(gl_ctx, molecule(["O"], [[0, 0, 0]]), style(shader=shader))
    pixels = image[foreground(image)].astype(int)
    reddish = (pixels[:, 0] > 150) & (pixels[:, 0] > pixels[:, 1] + 80) & (pixels[:, 0] > pixels[:, 2] + 80)
    assert reddish.mean() > 0.5


def test_metallic_takes_the_highlight_colour(gl_ctx):
    mol = molecule(["O"], [[0, 0, 0]])
    dielectric = render(gl_ctx, mol, style("basic", {"smoothness": 0.8, "metallic": 0.0}))
    metal = render(gl_ctx, mol, style("basic", {"smoothness": 0.8, "metallic": 1.0}))
    # a dielectric's brightest pixel is a near-white highlight; a metal's stays red
    def brightest(img):
        px = img[foreground(img)].astype(int)
        return px[px.sum(axis=1).argmax()]
    assert brightest(dielectric)[1] > brightest(metal)[1] + 40


def test_render_is_deterministic(gl_ctx):
    mol = molecule(["O", "H"], [[0, 0, 0], [0.96, 0, 0]], bonds=[(0, 1)])
    assert np.array_equal(render(gl_ctx, mol, style()), render(gl_ctx, mol, style()))


def test_supersampling_softens_silhouettes_and_keeps_the_picture(gl_ctx):
    from molstyle.render.headless import render_array
    # a flat-coloured sphere (ambient only) on black: two colours without anti-aliasing
    flat = style(properties={"ambient": 1.0, "specular": 0.0}, bgcolor=(0, 0, 0),
                 lights=[light((0, 0, 10), intensity=0.0)])
    mol = molecule(["C"], [[0, 0, 0]])
    plain = render_array(mol, flat, size=SIZE, ctx=gl_ctx)
    smooth = render_array(mol, flat, size=SIZE, ctx=gl_ctx, supersample=3)
    assert smooth.shape == plain.shape
    covered_plain = foreground(plain, (0, 0, 0)).sum()
    assert abs(int(foreground(smooth, (0, 0, 0)).sum()) - int(covered_plain)) < 0.1 * covered_plain
    colours = lambda image: len({tuple(p) for p in image.reshape(-1, 3)})
    assert colours(plain) == 2
    assert colours(smooth) > 8, "edge pixels mix sphere and background"
