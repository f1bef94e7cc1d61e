"""CameraProvider: framing, clipping planes, projection kinds, view changes."""
import numpy as np
import pytest

from molstyle.providers.camera import Bounds, CameraProvider, View, rotation_matrix
from molstyle.style.model import CameraSettings

BOUNDS = Bounds(center=np.array([5.0, -3.0, 2.0]), radius=10.0)


def project(camera, point):
    clip = camera.projection @ camera.view @ np.append(point, 1.0)
    return clip[:3] / clip[3]


@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("aspect", [4 / 3, 0.5])
def test_bounding_sphere_fits_with_margin(orthographic, aspect):
    camera = CameraProvider(CameraSettings(orthographic=orthographic)).camera(BOUNDS, aspect)
    for axis in np.eye(3):
        for sign in (1, -1):
            ndc = project(camera, BOUNDS.center + sign * axis * BOUNDS.radius)
            assert np.all(np.abs(ndc) <= 1.0), ndc
    assert np.allclose(project(camera, BOUNDS.center)[:2], 0.0, atol=1e-9)


def test_near_and_far_hold_the_molecule():
    camera = CameraProvider(CameraSettings()).camera(BOUNDS, 1.0)
    assert 0 < camera.near < camera.distance - BOUNDS.radius
    assert camera.far > camera.distance + BOUNDS.radius


def test_zoom_magnifies_and_pan_moves():
    provider = CameraProvider(CameraSettings())
    edge = BOUNDS.center + np.array([BOUNDS.radius * 0.5, 0, 0])
    plain = project(provider.camera(BOUNDS, 1.0), edge)[0]
    zoomed = project(provider.camera(BOUNDS, 1.0, View(zoom=2.0)), edge)[0]
    panned = project(provider.camera(BOUNDS, 1.0, View(pan=(0.2, 0.0))), BOUNDS.center)[0]
    assert zoomed > plain * 1.5
    assert panned > 0.05


def test_view_rotation_turns_the_molecule_about_its_centre():
    camera = CameraProvider(CameraSettings()).camera(BOUNDS, 1.0, View(rotation=rotation_matrix(0, 90, 0)))
    assert np.allclose(project(camera, BOUNDS.center)[:2], 0.0, atol=1e-9)
    # a right-handed quarter turn about y takes the molecule's +x away from the viewer
    toward = camera.view @ np.append(BOUNDS.center + [1.0, 0, 0], 1.0)
    assert toward[2] == pytest.approx(-camera.distance - 1.0)


def test_orthographic_override_in_view():
    camera = CameraProvider(CameraSettings(orthographic=False)).camera(BOUNDS, 1.0, View(orthographic=True))
    assert camera.orthographic and camera.projection[3, 3] == 1.0
