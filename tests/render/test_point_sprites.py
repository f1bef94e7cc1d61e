"""Atoms drawn as point sprites where spheres are a few pixels (render/impostors.py,
POINT_SPRITE in geometry/sphere_impostor.vert): one primitive an atom instead of
two, the same picture, no hole inside a sphere; larger spheres keep their quads."""
import dataclasses

import numpy as np
import pytest

from molstyle.bench import cases
from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.render.test_pinholes import BACKGROUND

SIZE = (320, 240)


def ball_and_stick(orthographic=False):
    style = cases.load_case_style("ball-and-stick", load_style)
    return dataclasses.replace(style, camera=dataclasses.replace(style.camera, orthographic=orthographic))


def plain(orthographic):
    """Ball-and-stick on a background no atom shows, without post effects (the edge
    pass draws lines over holes)."""
    style = ball_and_stick(orthographic)
    return dataclasses.replace(style, camera=dataclasses.replace(style.camera, bgcolor=BACKGROUND),
                               mapping=dataclasses.replace(style.mapping, post_effects=()))


def protein(gl_ctx, style, size=SIZE, **options):
    molecule = cases.read_molecule(cases.find_molecule("9bhh").path)
    return Renderer(gl_ctx, molecule, style, size=size, geometry="impostor", **options)


def primitives(gl_ctx, renderer) -> int:
    query = gl_ctx.query(primitives=True)
    with query:
        renderer.render_frame()
    return query.primitives


def frame_as(renderer, points):
    renderer._drawables.use_points = points
    return renderer.render_image().copy()


def atom_count(renderer) -> int:
    return sum(g.count for g in renderer._drawables.groups if not g.connector)


def test_a_protein_of_tiny_atoms_draws_its_atoms_as_points(gl_ctx):
    # culling off: every atom drawn (culling drops some: counted apart, below)
    renderer = protein(gl_ctx, ball_and_stick(), culling=False)
    try:
        renderer._drawables.use_points = False
        quads = primitives(gl_ctx, renderer)
        renderer._drawables.use_points = None     # the renderer's own choice
        chosen = primitives(gl_ctx, renderer)
        # a quad is two triangles, a point one primitive: one fewer an atom
        assert quads - chosen == atom_count(renderer) > 10000
    finally:
        renderer.release()


@pytest.mark.parametrize("orthographic, jitter", [(False, (0.0, 0.0)), (False, (0.37, -0.21)),
                                                  (True, (0.0, 0.0)), (True, (-0.3, 0.45))])
def test_points_draw_the_quads_picture(gl_ctx, orthographic, jitter):
    renderer = protein(gl_ctx, ball_and_stick(orthographic))
    try:
        renderer.jitter = jitter
        renderer.set_view(View(rotation=rotation_matrix(20, 30, 0)))
        quads, points = frame_as(renderer, False), frame_as(renderer, None)
        assert renderer._drawables.points      # the renderer's own choice
        step = np.abs(quads.astype(int) - points.astype(int)).max(axis=2)
        # the two rays through a pixel's centre differ in their last bits (one
        # interpolated on the quad, one from gl_FragCoord): a colour level where the
        # normal rounds the other way, more where two objects' depths all but tie
        assert np.mean(step > 0) < 0.002
        assert np.mean(step > 2) < 0.0003
    finally:
        renderer.release()


def sphere_pixels(camera, size, spheres, margin=0.25):
    """(row, col) of every pixel whose centre's ray passes `margin` pixels or more
    inside one of the spheres (view-space centre, radius)."""
    w, h = size
    inverse = np.linalg.inv(camera.projection)
    cols, rows = np.meshgrid(np.arange(w), np.arange(h))
    ndc = np.stack([(cols + 0.5) / w * 2 - 1, 1 - (rows + 0.5) / h * 2], axis=-1)
    ends = []
    for z in (-1.0, 1.0):
        p = np.concatenate([ndc, np.full((h, w, 1), z), np.ones((h, w, 1))], axis=-1) @ inverse.T
        ends.append(p[..., :3] / p[..., 3:])
    origin, direction = ends[0], ends[1] - ends[0]
    direction /= np.linalg.norm(direction, axis=-1, keepdims=True)
    pixel = 2.0 / (camera.projection[1, 1] * h)      # view units a pixel, per unit distance
    inside = np.zeros((h, w), bool)
    for center, radius in spheres:
        clip = camera.projection @ np.append(center, 1.0)
        col, row = (clip[0] / clip[3] + 1) / 2 * w, (1 - clip[1] / clip[3]) / 2 * h
        reach = int(radius / (pixel * (1.0 if camera.orthographic else -center[2]))) + 2
        r0, r1 = max(int(row) - reach, 0), min(int(row) + reach + 1, h)
        c0, c1 = max(int(col) - reach, 0), min(int(col) + reach + 1, w)
        if r0 >= r1 or c0 >= c1:
            continue
        o, d = origin[r0:r1, c0:c1], direction[r0:r1, c0:c1]
        t = np.sum((center - o) * d, axis=-1)
        miss = np.linalg.norm(o + t[..., None] * d - center, axis=-1)
        distance = 1.0 if camera.orthographic else -center[2]
        inside[r0:r1, c0:c1] |= (t > 0) & (miss < radius - margin * pixel * distance)
    return inside


def scattered(path, count=12000, seed=3):
    """Carbon atoms apart on a jittered grid (no bonds: 3.5 angstrom or more apart),
    so every sphere stands alone against the background."""
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(count)))
    grid = np.stack(np.meshgrid(np.arange(side), np.arange(side)), -1).reshape(-1, 2)[:count] * 4.0
    xyz = np.column_stack([grid + rng.uniform(-0.25, 0.25, grid.shape), rng.uniform(-20, 20, count)])
    lines = [str(count), "scattered"] + [f"C {x:.4f} {y:.4f} {z:.4f}" for x, y, z in xyz]
    path.write_text("\n".join(lines) + "\n")
    return read_molecule(path)


@pytest.mark.parametrize("orthographic", [False, True])
def test_no_background_inside_a_point_sprite(gl_ctx, tmp_path, orthographic):
    style = plain(orthographic)
    # spheres of 1.7 angstrom (vdW carbon, space-filling), about 4 pixels across
    style = dataclasses.replace(style, representation=dataclasses.replace(style.representation, atom_scale=1.0))
    renderer = Renderer(gl_ctx, scattered(tmp_path / "scattered.xyz"), style, size=(640, 480),
                        geometry="impostor")
    try:
        renderer._drawables.use_points = None
        image = renderer.render_image()
        assert renderer._drawables.points
        camera = renderer.camera()
        spheres = []
        for group in renderer._drawables.groups:
            if not group.connector:
                centers = np.column_stack([group.data[:, :3], np.ones(len(group.data))]) @ camera.view.T
                spheres += [(c[:3], r) for c, r in zip(centers, group.data[:, 3].astype(float))]
        inside = sphere_pixels(camera, renderer.gbuffer.size, spheres)
        background = np.all(image == np.array(BACKGROUND, np.uint8), axis=2)
        assert inside.sum() > 5000
        assert np.argwhere(inside & background).tolist() == []
    finally:
        renderer.release()


def test_culled_rows_draw_as_points(gl_ctx):
    # zoomed on one corner: culling keeps a part of the atoms, drawn as points
    style = ball_and_stick()
    culled, full = protein(gl_ctx, style, size=(640, 480)), protein(gl_ctx, style, size=(640, 480),
                                                                     culling=False)
    try:
        images = []
        for renderer in (culled, full):
            base = renderer.resolved_view()
            center = np.asarray(base.center) + np.array([base.extent * 0.4, base.extent * 0.3, 0.0])
            renderer.set_view(dataclasses.replace(base, center=tuple(center), extent=base.extent / 2.5))
            images.append(frame_as(renderer, None))
            assert renderer._drawables.points
        total, drawn = culled._culling.drawn()
        assert drawn < 0.6 * total
        assert np.array_equal(images[0], images[1])
    finally:
        culled.release()
        full.release()


def test_a_zoomed_in_view_and_small_molecules_keep_quads(gl_ctx):
    style = ball_and_stick()
    renderer = protein(gl_ctx, style, size=(1024, 768), culling=False)
    try:
        base = renderer.resolved_view()
        renderer.set_view(dataclasses.replace(base, extent=base.extent / 4))
        quads = primitives(gl_ctx, renderer)
        assert not renderer._drawables.points
        renderer._drawables.use_points = True
        # one fewer an atom in each pass over the atoms (here the pre-pass and the shading)
        assert quads - primitives(gl_ctx, renderer) in (atom_count(renderer), 2 * atom_count(renderer))
    finally:
        renderer.release()
    small = Renderer(gl_ctx, cases.read_molecule(cases.find_molecule("c60").path), style,
                     size=SIZE, geometry="impostor")
    try:
        small.render_frame()
        assert not small._drawables.points
    finally:
        small.release()


def test_points_stay_well_under_the_largest_point_size():
    from molstyle.render.impostors import points_pay
    assert points_pay(4.0, 100.0, 255.0)
    assert not points_pay(4.0, 200.0, 255.0)    # the largest sphere would near the limit
    assert not points_pay(200.0, 20.0, 255.0)   # spheres too big for points to pay
