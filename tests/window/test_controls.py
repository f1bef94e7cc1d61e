"""Input -> View maths: trackball, zoom, pan, projection toggle (no window, no GL)."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from molstyle.providers.camera import Bounds, CameraProvider, View, rotation_matrix
from molstyle.style.model import CameraSettings
from molstyle.window import controls
from molstyle.window.controls import Controls

WINDOW = (400.0, 300.0)
CENTRE = (200.0, 150.0)
positions = st.tuples(st.floats(-200, 600), st.floats(-200, 500))


def is_rotation(m):
    return np.allclose(m @ m.T, np.eye(3), atol=1e-9) and math.isclose(np.linalg.det(m), 1.0, abs_tol=1e-9)


def test_the_window_centre_is_the_front_of_the_ball():
    assert np.allclose(controls.trackball_point(*CENTRE, *WINDOW), [0, 0, 1])


def test_the_ball_and_the_sheet_join_without_a_step():
    radius = min(WINDOW) / 2
    join = radius * math.sqrt(0.5)
    inside = controls.trackball_point(CENTRE[0] + join - 1e-6, CENTRE[1], *WINDOW)
    outside = controls.trackball_point(CENTRE[0] + join + 1e-6, CENTRE[1], *WINDOW)
    assert np.allclose(inside, outside, atol=1e-5)


@given(positions)
def test_every_window_position_is_a_unit_vector_facing_the_viewer(p):
    v = controls.trackball_point(*p, *WINDOW)
    assert math.isclose(np.linalg.norm(v), 1.0) and v[2] > 0


@given(positions, positions)
def test_a_drag_step_is_a_rotation_taking_one_point_to_the_other(p, q):
    a, b = controls.trackball_point(*p, *WINDOW), controls.trackball_point(*q, *WINDOW)
    m = controls.rotation_between(a, b)
    assert is_rotation(m)
    assert np.allclose(m @ a, b, atol=1e-9)


def drag(c: Controls, start, end, button="left", shift=False, steps=5):
    c.press(button, shift, start)
    for t in np.linspace(0, 1, steps + 1)[1:]:
        c.move(tuple(np.add(start, t * np.subtract(end, start))), WINDOW, pan_scale=0.01)
    c.release()


@pytest.mark.parametrize("end, axis, sign", [((260, 150), 0, 1), ((140, 150), 0, -1),
                                             ((200, 90), 1, 1), ((200, 210), 1, -1)])
def test_the_front_of_the_molecule_follows_the_mouse(end, axis, sign):
    # window y grows downwards, view y upwards
    c = Controls()
    drag(c, CENTRE, end)
    front = c.view.rotation @ [0, 0, 1]
    assert sign * front[axis] > 0.1
    assert abs(front[1 - axis]) < 1e-9


def test_a_horizontal_drag_turns_about_the_vertical_axis_only():
    c = Controls()
    drag(c, (100, 150), (300, 150))
    up = c.view.rotation @ [0, 1, 0]
    assert np.allclose(up, [0, 1, 0], atol=1e-9)


def test_a_drag_and_back_returns_to_the_start():
    c = Controls()
    drag(c, CENTRE, (260, 120))
    drag(c, (260, 120), CENTRE)
    assert np.allclose(c.view.rotation, np.eye(3), atol=1e-9)


def test_scroll_up_magnifies_within_limits():
    c = Controls()
    assert c.scroll(1) and c.view.zoom == pytest.approx(controls.ZOOM_STEP)
    c.scroll(-2)
    assert c.view.zoom == pytest.approx(1 / controls.ZOOM_STEP)
    c.scroll(1000)
    assert c.view.zoom == controls.MAX_ZOOM
    assert not c.scroll(1)


@pytest.mark.parametrize("button, shift", [("right", False), ("middle", False), ("left", True)])
def test_right_middle_and_shift_drags_pan(button, shift):
    c = Controls()
    drag(c, CENTRE, (CENTRE[0] + 30, CENTRE[1] + 20), button, shift)
    assert np.allclose(c.view.rotation, np.eye(3))
    assert c.view.pan[0] == pytest.approx(0.3) and c.view.pan[1] == pytest.approx(-0.2)


@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("zoom", [1.0, 2.5])
def test_panning_moves_the_centre_with_the_mouse(orthographic, zoom):
    """The molecule's centre moves on screen by as many pixels as the mouse."""
    settings = CameraSettings(orthographic=orthographic)
    bounds = Bounds(center=np.array([1.0, 2.0, 3.0]), radius=5.0)
    width, height = 400, 300
    view = View(rotation=rotation_matrix(20, 30, 0), zoom=zoom)

    def centre_on_screen(v):
        cam = CameraProvider(settings).camera(bounds, width / height, v)
        clip = cam.projection @ cam.view @ np.append(bounds.center, 1.0)
        ndc = clip[:2] / clip[3]
        return np.array([(ndc[0] + 1) * width / 2, (1 - ndc[1]) * height / 2])

    cam = CameraProvider(settings).camera(bounds, width / height, view)
    scale = controls.pan_per_unit(cam.viewport_height, cam.pan_unit, height)
    moved = controls.pan(view, 25.0, -10.0, scale)
    assert np.allclose(centre_on_screen(moved) - centre_on_screen(view), [25.0, -10.0], atol=1e-6)


def test_o_toggles_from_what_the_style_says():
    c = Controls()
    c.toggle_orthographic(style_orthographic=False)
    assert c.view.orthographic is True
    c.toggle_orthographic(style_orthographic=False)
    assert c.view.orthographic is False
    assert Controls().toggle_orthographic(True) and Controls(View()).view.orthographic is None


def test_reset_returns_to_the_start_but_keeps_the_projection():
    home = View(rotation=rotation_matrix(10, 20, 30))
    c = Controls(home)
    drag(c, CENTRE, (300, 200))
    c.scroll(3)
    drag(c, CENTRE, (250, 150), "right")
    c.toggle_orthographic(False)
    c.reset()
    assert np.allclose(c.view.rotation, home.rotation) and c.view.zoom == 1.0 and c.view.pan == (0.0, 0.0)
    assert c.view.orthographic is True


def test_moving_without_a_button_changes_nothing():
    c = Controls()
    assert not c.move((10, 10), WINDOW, 0.01)
    c.press("left", False, (10, 10))
    assert not c.move((10, 10), WINDOW, 0.01)


def test_the_key_list_names_every_control():
    text = controls.key_help()
    for word in ("rotate", "pan", "zoom", "reset", "orthographic", "screenshot", "Tab", "space",
                 "frame", "quit", "Esc"):
        assert word in text
