"""Framing: the atoms' projected outline fills 1/margin of the frame for every view
and projection (not a bounding sphere's), centred; crystals open on three faces."""
import math

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers import framing
from molstyle.providers.camera import Bounds, CameraProvider, View, rotation_matrix
from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from molstyle.style.model import CameraSettings
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

SIZE = (200, 150)
PROMISED = 1 / 1.1   # camera.margin 1.1


def box(image):
    """(height, width) fractions of the foreground's bounding box, and its four gaps."""
    rows, cols = np.nonzero(foreground(image))
    h, w = image.shape[:2]
    gaps = (rows.min(), h - 1 - rows.max(), cols.min(), w - 1 - cols.max())
    return (rows.max() - rows.min() + 1) / h, (cols.max() - cols.min() + 1) / w, gaps


@pytest.mark.parametrize("name", ["caffeine.xyz", "anthracene.xyz", "c60.xyz", "water.xyz", "1crn.pdb"])
@pytest.mark.parametrize("angles", [(0, 0, 0), (30, 45, 0), (90, 0, 20)])
@pytest.mark.parametrize("orthographic", [False, True])
def test_the_molecule_fills_the_promised_fraction_of_the_frame(gl_ctx, name, angles, orthographic):
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    image = render_array(molecule, load_style("default"), size=SIZE, angles=angles,
                         orthographic=orthographic, ctx=gl_ctx)
    height, width, (top, bottom, left, right) = box(image)
    fill = max(height, width)   # the tighter direction is full, the other has room
    assert PROMISED - 0.02 <= fill <= PROMISED + 0.01, (height, width)
    assert abs(top - bottom) <= 2 and abs(left - right) <= 2   # centred


def test_a_sphere_fits_exactly_in_perspective():
    """One sphere off-centre: its tangent outline reaches 1/margin of the half-height."""
    half_fov, margin = math.radians(15), 1.1
    found = framing.fit([[2.0, 1.0, -3.0]], [1.5], np.eye(3), 4 / 3, half_fov, margin, False)
    distance = found.extent / math.tan(half_fov)
    rel = np.array([[2.0, 1.0, -3.0]]) - found.center
    lo, hi = framing._tangent_box(rel, np.array([1.5]), distance, np.zeros(2))
    assert (hi[1] - lo[1]) / 2 == pytest.approx(math.tan(half_fov) / margin, rel=1e-9)
    assert hi[1] + lo[1] == pytest.approx(0.0, abs=1e-9) and hi[0] + lo[0] == pytest.approx(0.0, abs=1e-9)


def test_orthographic_fit_is_the_projected_box():
    points, radii = np.array([[0.0, 0.0, 0.0], [10.0, 2.0, 5.0]]), np.array([1.0, 2.0])
    found = framing.fit(points, radii, np.eye(3), 2.0, math.radians(15), 1.0, True)
    # x from -1 to 12 (half 6.5) over an aspect of 2 beats y from -1 to 4 (half 2.5)
    assert found.extent == pytest.approx(6.5 / 2.0) and np.allclose(found.center[:2], [5.5, 1.5])


def test_a_given_centre_stays_and_the_extent_reaches_the_farthest_atom():
    points = np.array([[0.0, 0.0, 0.0], [4.0, 0.0, 0.0]])
    found = framing.fit(points, [0.5, 0.5], np.eye(3), 1.0, math.radians(15), 1.0, True, center=[0, 0, 0])
    assert np.allclose(found.center, 0.0) and found.extent == pytest.approx(4.5)


def test_without_atoms_the_bounding_sphere_is_framed():
    bounds = Bounds(center=np.array([1.0, 2.0, 3.0]), radius=5.0)
    camera = CameraProvider(CameraSettings(orthographic=True)).camera(bounds, 1.0)
    assert camera.viewport_height == pytest.approx(2 * 5.0 * 1.1)


def test_the_fit_is_computed_once_per_rotation():
    provider = CameraProvider(CameraSettings())
    points = np.random.default_rng(1).normal(size=(500, 3)) * 5
    bounds = Bounds(np.zeros(3), 20.0, points, np.full(500, 0.5))
    first = provider.camera(bounds, 1.0)
    assert provider.camera(bounds, 1.0).resolved.extent == first.resolved.extent
    key = provider._fitted[0][1]
    provider.camera(bounds, 1.0, View(zoom=2.0))          # zoom and pan do not refit
    assert provider._fitted[0][1] == key
    turned = provider.camera(bounds, 1.0, View(rotation=rotation_matrix(0, 40, 0)))
    assert provider._fitted[0][1] != key and turned.resolved.center != first.resolved.center


def face_normals(cell):
    """Outward unit normals of the cell's six faces (reciprocal directions)."""
    reciprocal = np.linalg.inv(np.asarray(cell, float)).T
    normals = [v / np.linalg.norm(v) for v in reciprocal]
    return [s * n for n in normals for s in (1, -1)]


@pytest.mark.parametrize("name", ["nacl_rocksalt_3x3x3.extxyz", "mg_hcp_4x4x3.extxyz", "nacl_rocksalt_3x3x3.cif"])
def test_a_crystal_opens_on_three_faces(gl_ctx, name):
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    assert molecule.cell is not None
    renderer = Renderer(gl_ctx, molecule, load_style("default"), size=(64, 48))
    rotation = renderer.camera().rotation
    renderer.release()
    toward = sorted(float((rotation @ n)[2]) for n in face_normals(molecule.cell))
    # three faces turn toward the viewer, none of them edge-on; straight down an axis shows one
    assert sum(z > 0.15 for z in toward) == 3, toward
    assert max(toward) < 0.97


def test_molecules_without_a_cell_keep_the_files_axes(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    renderer = Renderer(gl_ctx, molecule, load_style("default"), size=(64, 48))
    assert np.array_equal(renderer.camera().rotation, np.eye(3))
    renderer.release()
