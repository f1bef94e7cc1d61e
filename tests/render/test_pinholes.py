"""No pinholes in impostors: every pixel whose centre sees an atom or a bond shows it.

A pinhole is a background pixel with no background among its eight neighbours.
Some are real (a gap of one pixel where three silhouettes meet), so each one is
checked against the exact geometry: a ray through the pixel's centre that passes
a quarter of a pixel or more inside a sphere or a cylinder must not show the
background. The impostors' early depth test once tied with the ray-cast depth
where the front plane touched a sphere's centre or a bond's ridge, and rounding
dropped those pixels (geometry/sphere_impostor.vert, FRONT_GAP).
"""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

# a colour no atom shows (a white hydrogen's highlight is the white background's)
BACKGROUND = (255, 0, 255)


def styled(name):
    style = load_style(name)
    return dataclasses.replace(style, camera=dataclasses.replace(style.camera, bgcolor=BACKGROUND))


def isolated_background(image, bgcolor=BACKGROUND):
    """(row, col) of background pixels whose 8 neighbours are all foreground."""
    background = np.all(image == np.array(bgcolor, np.uint8), axis=2)
    h, w = background.shape
    padded = np.pad(~background, 1)
    neighbours = sum(padded[1 + dy:h + 1 + dy, 1 + dx:w + 1 + dx].astype(int)
                     for dy in (-1, 0, 1) for dx in (-1, 0, 1) if dy or dx)
    return np.argwhere(background & (neighbours == 8))


def pixel_ray(camera, size, row, col):
    """Origin and unit direction, view space, of the ray through a pixel's centre."""
    w, h = size
    ndc = np.array([(col + 0.5) / w * 2 - 1, 1 - (row + 0.5) / h * 2])
    inverse = np.linalg.inv(camera.projection)
    ends = []
    for z in (-1.0, 1.0):
        p = inverse @ np.array([ndc[0], ndc[1], z, 1.0])
        ends.append(p[:3] / p[3])
    direction = ends[1] - ends[0]
    return ends[0], direction / np.linalg.norm(direction)


def covered(origin, direction, spheres, cylinders, margin):
    """Whether the ray passes at least `margin(depth)` inside any sphere or cylinder."""
    for center, radius in spheres:
        t = np.dot(center - origin, direction)
        miss = np.linalg.norm(origin + t * direction - center)
        if t > 0 and miss < radius - margin(t):
            return True
    for start, end, radius in cylinders:
        axis = end - start
        length = np.linalg.norm(axis)
        axis = axis / length
        cross = np.cross(direction, axis)
        if np.linalg.norm(cross) < 1e-6:
            continue
        normal = cross / np.linalg.norm(cross)
        distance = abs(np.dot(start - origin, normal))   # between the ray and the axis line
        # the ray's closest point to the axis, as a position along the axis
        w0 = origin - start
        b, d, e = np.dot(direction, axis), np.dot(direction, w0), np.dot(axis, w0)
        denominator = 1 - b * b
        t = (b * e - d) / denominator
        s = (e - b * d) / denominator
        if t > 0 and distance < radius - margin(t) and margin(t) < s < length - margin(t):
            return True
    return False


def pinholes(renderer):
    image = renderer.render_image()
    camera = renderer.camera()
    size = renderer.gbuffer.size
    spheres, cylinders = [], []
    for group in renderer._drawables.groups:
        data = np.asarray(group.data, np.float64)
        if group.connector:
            for row in data:
                start = (camera.view @ np.append(row[0:3], 1.0))[:3]
                end = (camera.view @ np.append(row[3:6], 1.0))[:3]
                cylinders.append((start, end, row[6]))
        else:
            for row in data:
                spheres.append(((camera.view @ np.append(row[0:3], 1.0))[:3], row[3]))
    # a quarter pixel at distance t along the ray, in view units
    pixel = 2.0 / (camera.projection[1, 1] * size[1])
    margin = (lambda t: 0.25 * pixel) if camera.orthographic else (lambda t: 0.25 * pixel * t)
    found = []
    for row, col in isolated_background(image, BACKGROUND):
        origin, direction = pixel_ray(camera, size, row, col)
        if covered(origin, direction, spheres, cylinders, margin):
            found.append((int(row), int(col)))
    return found


VIEWS = [(0, 0, 0), (30, 40, 0), (70, 10, 20)]


@pytest.mark.parametrize("name", ["c60.xyz", "caffeine.xyz"])
@pytest.mark.parametrize("size, ratio", [((333, 257), 1.0), ((640, 480), 1.0), ((1024, 768), 1.0),
                                         ((1280, 960), 2.0)])   # 2: as --supersample 2 draws 640x480
@pytest.mark.parametrize("angles", VIEWS)
def test_no_pinholes_in_impostors(gl_ctx, name, size, ratio, angles):
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    renderer = Renderer(gl_ctx, molecule, styled("default"), size=size, pixel_ratio=ratio,
                        geometry="impostor")
    try:
        renderer.set_view(View(rotation=rotation_matrix(*angles)))
        assert renderer._drawables.geometry == "impostor"
        assert pinholes(renderer) == []
    finally:
        renderer.release()


@pytest.mark.parametrize("style_name", ["scientific", "education"])
def test_no_pinholes_in_other_styles(gl_ctx, style_name):
    # orthographic (scientific), and the toon shader with its derivatives (education)
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    style = styled(style_name)
    # the edge pass draws lines over pinholes too: look at the scene pass alone
    style = dataclasses.replace(style, mapping=dataclasses.replace(style.mapping, post_effects=()))
    renderer = Renderer(gl_ctx, molecule, style, size=(640, 480), geometry="impostor")
    try:
        renderer.set_view(View(rotation=rotation_matrix(30, 40, 0)))
        assert pinholes(renderer) == []
    finally:
        renderer.release()


def test_the_detector_finds_a_pinhole(gl_ctx):
    # a mutant: the front plane touching the sphere again must show holes
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    renderer = Renderer(gl_ctx, molecule, styled("default"), size=(640, 480), geometry="impostor")
    try:
        image = renderer.render_image().copy()
        camera = renderer.camera()
        # punch a hole at the middle of the nearest atom's image
        group = next(g for g in renderer._drawables.groups if not g.connector)
        centers = (camera.view @ np.column_stack([group.data[:, :3], np.ones(len(group.data))]).T).T
        nearest = centers[np.argmax(centers[:, 2])]
        clip = camera.projection @ np.append(nearest[:3], 1.0)
        col = int((clip[0] / clip[3] + 1) / 2 * 640)
        row = int((1 - clip[1] / clip[3]) / 2 * 480)
        image[row, col] = BACKGROUND
        found = isolated_background(image)
        assert [row, col] in found.tolist()
        origin, direction = pixel_ray(camera, (640, 480), row, col)
        spheres = [(centers[i, :3], group.data[i, 3]) for i in range(len(centers))]
        assert covered(origin, direction, spheres, [], lambda t: 0.0)
    finally:
        renderer.release()
