"""Picking maths without a display: the ray through a pixel against the drawn spheres."""
from dataclasses import replace

import numpy as np
import pytest

from molstyle.molecule.model import Molecule
from molstyle.providers.camera import Bounds, CameraProvider, View, rotation_matrix
from molstyle.style.model import CameraSettings
from molstyle.window.gestures import CLICK, DOUBLE, ClickTracker
from molstyle.window.picking import atom_info, centred_on, pick
from tests.scenes import molecule

SIZE = (200, 100)
POSITIONS = np.array([[0.0, 0.0, 0.0], [3.0, 1.0, -1.0], [-2.0, -1.5, 2.0]])
RADII = np.array([0.8, 0.5, 0.6])
ALL = np.ones(3, bool)


def camera(orthographic=False, view=View()):
    settings = replace(CameraSettings(), orthographic=orthographic)
    return CameraProvider(settings).camera(Bounds(np.zeros(3), 4.0), SIZE[0] / SIZE[1], view)


def project(cam, point):
    """Window position (x right, y down) of a molecule-space point."""
    clip = cam.projection @ cam.view @ np.append(point, 1.0)
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * SIZE[0], (1 - ndc[1]) / 2 * SIZE[1]


VIEWS = [View(), View(rotation=rotation_matrix(30, 60, 10), zoom=2.0, pan=(0.2, -0.1))]


@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("view", VIEWS)
def test_each_atom_is_picked_at_its_projected_centre(orthographic, view):
    cam = camera(orthographic, view)
    for index, point in enumerate(POSITIONS):
        assert pick(cam, POSITIONS, RADII, ALL, *project(cam, point), SIZE) == index


@pytest.mark.parametrize("orthographic", [False, True])
def test_the_sphere_edge_is_exact(orthographic):
    """Just inside the silhouette picks, just outside misses: for the atom on the view
    axis the silhouette is the radius (orthographic) or r / sqrt(1 - (r/D)^2) at its depth."""
    cam = camera(orthographic)
    centre, radius = POSITIONS[0], RADII[0]
    steps = np.linspace(0.0, 1.5, 3001)
    y = project(cam, centre)[1]
    hits = [pick(cam, POSITIONS, RADII, ALL, project(cam, centre + [radius * t, 0, 0])[0], y, SIZE) == 0
            for t in steps]
    edge = steps[hits.index(False)]   # in radii, along view x at the atom's depth
    assert all(hits[:hits.index(False)])
    expected = 1.0 if orthographic else 1.0 / np.sqrt(1 - (radius / cam.distance) ** 2)
    assert edge == pytest.approx(expected, abs=1e-3)


def test_the_nearest_of_overlapping_atoms_wins_and_hidden_ones_are_skipped():
    positions = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])   # one in front of the other
    radii = np.array([0.5, 0.9])
    cam = camera()
    x, y = project(cam, positions[0])
    assert pick(cam, positions, radii, np.array([True, True]), x, y, SIZE) == 0
    assert pick(cam, positions, radii, np.array([False, True]), x, y, SIZE) == 1
    assert pick(cam, positions, radii, np.array([False, False]), x, y, SIZE) is None


def test_empty_space_picks_nothing():
    cam = camera()
    assert pick(cam, POSITIONS, RADII, ALL, 2, 2, SIZE) is None


@pytest.mark.parametrize("orthographic", [False, True])
def test_centring_on_an_atom_puts_it_in_the_middle(orthographic):
    view = View(rotation=rotation_matrix(20, -40, 0), zoom=1.7, pan=(0.3, 0.1))
    cam = camera(orthographic, view)
    moved = centred_on(view, cam, POSITIONS[2], cam.pan_unit)   # pan counts in pan_unit (api framing)
    assert moved.zoom == view.zoom and (moved.rotation == view.rotation).all()
    x, y = project(camera(orthographic, moved), POSITIONS[2])
    assert (x, y) == (pytest.approx(SIZE[0] / 2), pytest.approx(SIZE[1] / 2))


def test_the_label_names_element_name_residue_chain_and_number():
    mol = molecule(["C", "O"], [[0, 0, 0], [1.2, 0, 0]])
    assert atom_info(mol, 1).label() == "O atom 2"
    mol = replace(mol, atom_names=np.array(["CA", "OG"]), residue_names=np.array(["SER", "SER"]),
                  residue_numbers=np.array([7, 7]), chains=np.array(["A", "B"]))
    assert isinstance(mol, Molecule)
    assert atom_info(mol, 1).label() == "O OG SER7 chain B atom 2"


def test_clicks_and_double_clicks():
    clicks = ClickTracker()
    clicks.press((10, 10))
    assert clicks.release((11, 10), now=0.0) == CLICK
    clicks.press((10, 10))
    assert clicks.release((10, 10), now=0.2) == DOUBLE
    clicks.press((10, 10))
    assert clicks.release((10, 10), now=0.3) == CLICK, "a third click starts a new pair"
    clicks.press((10, 10))
    assert clicks.release((10, 10), now=1.0) == CLICK, "too late for a double-click"
    clicks.press((10, 10))
    assert clicks.release((40, 10), now=1.1) is None, "a drag is no click"


def test_text_boxes_are_placed_inside_the_window():
    from molstyle.window.overlay import CENTER, TOP_LEFT, TOP_RIGHT, placement
    assert placement(TOP_RIGHT, (50, 20), (200, 100), 8) == (142, 72, 50, 20)
    assert placement(TOP_LEFT, (50, 20), (200, 100), 8) == (8, 72, 50, 20)
    assert placement(CENTER, (50, 20), (200, 100), 8) == (75, 40, 50, 20)
    assert placement(CENTER, (50, 300), (200, 100), 8) == (75, -200, 50, 300), "too tall: the top shows"


def test_a_text_box_is_cut_to_the_width_and_keeps_columns():
    from molstyle.window.overlay import text_box
    image = text_box(["a rather long line of text that cannot fit in the box"], 1, (255, 255, 255), (0, 0, 0), 100)
    assert image.shape[1] <= 100
    table = text_box([("x", "first"), ("longer key", "second")], 1, (255, 255, 255), (0, 0, 0), 400)
    ink = (table > 128).all(axis=2)   # the font is anti-aliased
    half = ink.shape[0] // 2
    rows = [ink[:half], ink[half:]]
    second_column_starts = [int(np.argmax(r.any(axis=0)[70:])) + 70 for r in rows]   # past "longer key"
    assert min(second_column_starts) > 70 and abs(second_column_starts[0] - second_column_starts[1]) <= 1, \
        "the actions line up (to the anti-aliased pixel)"
