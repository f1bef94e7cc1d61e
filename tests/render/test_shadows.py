"""Shadows: cast where they should, as dark as `strength`, no maps for `none`, no acne."""

import numpy as np
import pytest

from molstyle.providers.camera import View, rotation_matrix
from molstyle.providers.lights import PlacedLight
from molstyle.render import shadows
from molstyle.render.renderer import Renderer
from molstyle.style.model import LightSettings
from tests.scenes import foreground, light, molecule, style

SIZE = (160, 120)
# the small front sphere sits between the light (upper left, in front) and the big one
PAIR = molecule(["C", "C"], [[-1.2, 1.2, 1.2], [0.6, -0.6, -0.5]])
SINGLE = molecule(["C"], [[0, 0, 0]])
FROM = (-10, 10, 10)
# centred on the origin, the front sphere keeps to the upper-left quadrant
CENTRED = View(center=(0.0, 0.0, 0.0))


def render(gl_ctx, mol, lights, view=View(), keep=False):
    renderer = Renderer(gl_ctx, mol, style(lights=lights, atom_scale=0.7), size=SIZE)
    renderer.set_view(view)
    image = renderer.render_image().astype(int)
    assert foreground(image.astype(np.uint8)).any(), "blank image"
    if keep:
        return image, renderer
    renderer.release()
    return image


def lower_right(image):
    """The big back sphere's half of the image."""
    h, w = image.shape[:2]
    return image[h // 2:, w // 2:]


@pytest.mark.parametrize("kind", ["hard", "soft"])
def test_front_sphere_shadows_the_back_one(gl_ctx, kind):
    plain = render(gl_ctx, PAIR, [light(FROM)])
    shadowed = render(gl_ctx, PAIR, [light(FROM, shadow=kind, strength=1.0)])
    darker = (lower_right(plain) - lower_right(shadowed)).mean(axis=2)
    assert (darker > 30).sum() > 100, "no shadow on the back sphere"
    front = (plain - shadowed)[: SIZE[1] // 3, : SIZE[0] // 3]
    assert np.abs(front).max() <= 2, "the front sphere, in full light, changed"


def test_soft_shadow_has_a_wider_penumbra(gl_ctx):
    plain = lower_right(render(gl_ctx, PAIR, [light(FROM)], CENTRED)).mean(axis=2)
    edges = {}
    for kind in ("hard", "soft"):
        shadowed = render(gl_ctx, PAIR, [light(FROM, shadow=kind, strength=1.0)], CENTRED)
        shadow = plain - lower_right(shadowed).mean(axis=2)
        edges[kind] = max(np.abs(np.diff(shadow, axis=0)).max(), np.abs(np.diff(shadow, axis=1)).max())
    assert edges["soft"] < 0.7 * edges["hard"], edges


def test_strength_zero_looks_like_no_shadow(gl_ctx):
    plain = render(gl_ctx, PAIR, [light(FROM)])
    assert np.array_equal(plain, render(gl_ctx, PAIR, [light(FROM, shadow="soft", strength=0.0)]))


def test_strength_sets_the_darkness(gl_ctx):
    plain = lower_right(render(gl_ctx, PAIR, [light(FROM)]))
    half = lower_right(render(gl_ctx, PAIR, [light(FROM, shadow="hard", strength=0.5)]))
    full = lower_right(render(gl_ctx, PAIR, [light(FROM, shadow="hard", strength=1.0)]))
    assert (plain - half).sum() > 0 and (half - full).sum() > 0.5 * (plain - half).sum()


def test_none_creates_no_shadow_map(gl_ctx):
    _, renderer = render(gl_ctx, PAIR, [light(FROM), light((5, 0, 10))], keep=True)
    assert renderer.shadows.maps == []
    renderer.set_style(style(lights=[light(FROM, shadow="soft")], atom_scale=0.7))
    renderer.render_image()
    assert len(renderer.shadows.maps) == 1
    renderer.set_style(style(lights=[light(FROM)], atom_scale=0.7))
    renderer.render_image()
    assert renderer.shadows.maps == [], "maps kept after the style dropped its shadows"
    renderer.release()


@pytest.mark.parametrize("kind", ["hard", "soft"])
def test_no_acne_on_a_lit_sphere(gl_ctx, kind):
    # a lone sphere lit from the front and turned: its own shadow map must leave
    # its lit side exactly as without shadows
    view = View(rotation=rotation_matrix(20, 35, 0))
    for direction in [(0, 0, 10), FROM, (10, -3, 4)]:
        plain = render(gl_ctx, SINGLE, [light(direction)], view)
        shadowed = render(gl_ctx, SINGLE, [light(direction, shadow=kind, strength=1.0)], view)
        assert np.abs(plain - shadowed).max() <= 2, f"acne with light from {direction}"


def test_shadow_starts_at_the_contact(gl_ctx):
    # touching spheres, light along their axis: the back sphere is shadowed right
    # next to the contact (a detached shadow would leave a lit rim there)
    mol = molecule(["C", "C"], [[-1.19, 0, 0], [1.19, 0, 0]])
    side = [light((-10, 0, 1), shadow="hard", strength=1.0)]
    plain = render(gl_ctx, mol, [light((-10, 0, 1))])
    shadowed = render(gl_ctx, mol, side)
    h, w = plain.shape[:2]
    beside_contact = (plain - shadowed)[h // 2 - 3:h // 2 + 4, w // 2 + 2:w // 2 + 6].mean()
    assert beside_contact > 20


def test_movable_light_shadow_follows_the_camera(gl_ctx):
    # PAIR turned back by half a turn about y, then viewed turned: the screen shows
    # PAIR again. A movable light stays upper left with the camera, so the shadow is
    # PAIR's; a fixed one turned with the molecule to behind it and casts none there.
    turned = View(rotation=rotation_matrix(0, 180, 0))
    mol = molecule(["C", "C"], [[1.2, 1.2, -1.2], [-0.6, -0.6, 0.5]])
    expected = render(gl_ctx, PAIR, [light(FROM, shadow="hard", strength=1.0)])
    movable = render(gl_ctx, mol, [light(FROM, shadow="hard", strength=1.0)], turned)
    assert (np.abs(movable - expected).max(axis=2) > 24).mean() < 0.002
    fixed = [light(FROM, movable=False, shadow="hard", strength=1.0)]
    fixed_plain = render(gl_ctx, mol, [light(FROM, movable=False)], turned)
    assert ((lower_right(fixed_plain) - lower_right(render(gl_ctx, mol, fixed, turned))).mean(axis=2) > 30).sum() < 20


def test_point_light_casts_and_inside_bounds_warns(gl_ctx):
    near = LightSettings(type="point", position=(-6.0, 6.0, 6.0), shadow="hard", strength=1.0)
    plain = render(gl_ctx, PAIR, [LightSettings(type="point", position=(-6.0, 6.0, 6.0))])
    assert ((lower_right(plain) - lower_right(render(gl_ctx, PAIR, [near]))).mean(axis=2) > 30).sum() > 50
    inside = LightSettings(type="point", position=(0.0, 0.0, 0.5), shadow="hard")
    with pytest.warns(shadows.ShadowWarning, match="inside the molecule's bounds"):
        _, renderer = render(gl_ctx, PAIR, [inside], keep=True)
    assert renderer.shadows.maps == []
    renderer.release()


def test_map_sizes_stay_within_the_memory_budget():
    assert shadows.map_sizes([2048]) == [2048]
    assert shadows.map_sizes([1 << 20]) == [shadows.MAX_MAP_SIZE]
    sizes = shadows.map_sizes([4096] * shadows.MAX_CASTERS)
    assert sum(s * s for s in sizes) <= shadows.TEXEL_BUDGET
    assert shadows.map_sizes([2048], max_texture_size=1024) == [1024]


def test_at_most_max_casters_cast():
    placed = [PlacedLight(LightSettings(shadow="hard"), (0.0, 0.0, 1.0, 0.0), (1.0, 1.0, 1.0))] * 6
    found, problems = shadows.casters(placed, np.zeros(3), 5.0)
    assert len(found) == shadows.MAX_CASTERS and len(problems) == 2


def test_directional_map_holds_the_whole_molecule():
    placed = PlacedLight(LightSettings(shadow="hard"), (0.6, 0.8, 0.0, 0.0), (1.0, 1.0, 1.0))
    center, radius = np.array([1.0, 2.0, -30.0]), 5.0
    view, projection = shadows.light_matrices(placed, center, radius)
    rng = np.random.default_rng(0)
    points = center + rng.normal(size=(200, 3)) * radius / 3
    points = points[np.linalg.norm(points - center, axis=1) <= radius]
    clip = (projection @ view @ np.column_stack([points, np.ones(len(points))]).T).T
    assert (np.abs(clip[:, :3] / clip[:, 3:]) <= 1.0).all()
