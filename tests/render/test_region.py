"""Post effects limited to the molecule's rectangle change no pixel (render/region.py)."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.region import grown, molecule_rect, scaled
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

STYLES = ["education", "advertisement", "ligand-spotlight", "education-hull"]
VIEWS = [View(), View(rotation=rotation_matrix(30, 60, 0), zoom=0.5, pan=(0.6, -0.3)),
         View(rotation=rotation_matrix(-20, 10, 5), zoom=2.5)]


def render(ctx, molecule, style, view, regions, size=(200, 150)):
    renderer = Renderer(ctx, molecule, style, size=size)
    renderer.post_regions = regions
    renderer.set_view(view)
    image = renderer.render_image()
    region = renderer.screen_region(renderer.camera())
    renderer.release()
    return image, region


@pytest.mark.parametrize("style", STYLES)
@pytest.mark.parametrize("name", ["caffeine.xyz", "4hhb.pdb"])
def test_same_pixels_with_and_without_regions(gl_ctx, style, name):
    molecule, sty = read_molecule(BUNDLED_MOLECULES / name), load_style(style)
    limited = 0
    for view in VIEWS:
        plain, _ = render(gl_ctx, molecule, sty, view, regions=False)
        fast, region = render(gl_ctx, molecule, sty, view, regions=True)
        np.testing.assert_array_equal(fast, plain)
        limited += region is not None
    assert limited >= 1, "some view puts the molecule in a smaller rectangle"


@pytest.mark.parametrize("style", ["education", "advertisement"])
def test_frames_in_a_row_stay_exact(gl_ctx, style):
    """What the last frame left outside its region (in the clears, in the effects'
    scratch targets) never shows in the next one."""
    molecule, sty = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz"), load_style(style)
    renderer = Renderer(gl_ctx, molecule, sty, size=(160, 120))
    last = View(zoom=0.4, pan=(-0.8, -0.5))
    for view in (View(zoom=0.4, pan=(0.8, 0.5)), View(zoom=0.4, pan=(0.0, 0.6)), last):
        renderer.set_view(view)
        image = renderer.render_image()
    renderer.release()
    expected, _ = render(gl_ctx, molecule, sty, last, regions=False, size=(160, 120))
    np.testing.assert_array_equal(image, expected)


def camera_looking_at(distance=20.0, orthographic=False):
    from molstyle.providers.camera import Bounds, CameraProvider
    from molstyle.style.model import CameraSettings
    return CameraProvider(CameraSettings(orthographic=orthographic)).camera(
        Bounds(np.zeros(3), 5.0), 4 / 3)


@pytest.mark.parametrize("orthographic", [False, True])
def test_rect_holds_the_projected_spheres(orthographic):
    camera = camera_looking_at(orthographic=orthographic)
    points = np.array([[-1.0, 0.5, 0.0], [1.5, -1.0, 2.0]])
    x, y, w, h = molecule_rect(points, 0.5, camera, (400, 300))
    for p in points:
        for offset in ([0.5, 0, 0], [-0.5, 0, 0], [0, 0.5, 0], [0, -0.5, 0]):
            clip = camera.projection @ camera.view @ np.append(p + offset, 1.0)
            px = (clip[:2] / clip[3] + 1.0) * np.array([200, 150])
            assert x <= px[0] <= x + w and y <= px[1] <= y + h


def test_a_molecule_filling_the_screen_needs_no_rect():
    camera = camera_looking_at()
    assert molecule_rect(np.array([[0.0, 0.0, 0.0]]), 20.0, camera, (400, 300)) is None


def test_grown_and_scaled():
    assert grown((10, 10, 20, 20), 5, (100, 100)) == (5, 5, 30, 30)
    assert grown((10, 10, 20, 20), None, (100, 100)) is None
    assert grown((0, 0, 90, 90), 5, (100, 100)) is None   # over 80 % of the screen
    assert scaled((10, 11, 20, 21), (100, 100), (50, 50)) == (5, 5, 10, 11)
