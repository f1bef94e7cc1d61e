"""LightProvider: default rig, replacement, fixed and movable placement."""
import numpy as np
import pytest

from molstyle.providers.camera import rotation_matrix
from molstyle.providers.lights import DEFAULT_RIG, MAX_LIGHTS, LightProvider
from molstyle.style.model import LightSettings

CENTER = np.array([0.0, 0.0, -50.0])


def test_no_lights_gives_the_default_rig():
    assert LightProvider().place_lights(()) == DEFAULT_RIG


def test_stylesheet_lights_replace_the_rig():
    mine = (LightSettings(position=(0, 0, 10)),)
    assert LightProvider().place_lights(mine) == mine


def test_at_most_eight_lights():
    many = tuple(LightSettings(position=(i, 1, 1)) for i in range(12))
    assert len(LightProvider().place_lights(many)) == MAX_LIGHTS


def test_movable_directional_light_stays_with_the_camera():
    light = LightSettings(type="directional", position=(0, 0, 10), movable=True)
    placed, = LightProvider().in_view([light], rotation_matrix(0, 90, 0), CENTER)
    assert placed.vector == pytest.approx((0, 0, 1, 0))


def test_fixed_directional_light_turns_with_the_molecule():
    light = LightSettings(type="directional", position=(0, 0, 10), movable=False)
    placed, = LightProvider().in_view([light], rotation_matrix(0, 90, 0), CENTER)
    assert placed.vector == pytest.approx((1, 0, 0, 0), abs=1e-9)


def test_point_light_is_placed_relative_to_the_centre():
    light = LightSettings(type="point", position=(3, 4, 5), movable=True)
    placed, = LightProvider().in_view([light], np.eye(3), CENTER)
    assert placed.vector == pytest.approx((3, 4, -45, 1))


def test_colour_is_linear_times_intensity():
    light = LightSettings(color=(255, 128, 0), intensity=2.0)
    placed, = LightProvider().in_view([light], np.eye(3), CENTER)
    assert placed.color[0] == pytest.approx(2.0)
    assert placed.color[1] == pytest.approx(2.0 * 0.2158605, rel=1e-4)
    assert placed.color[2] == 0.0
