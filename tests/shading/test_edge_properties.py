"""edgePost's thresholds, measured against the G-buffer they read (issue #16).

A big sphere on the background: each background pixel beside its silhouette
sees a hard step in the normal (from the background's, facing the viewer, to
the rim's) and in the depth. Per the declaration a pixel is an edge where the
normal changes by more than `normal_threshold` across the Sobel window (a hard
step reads as its size), or the depth by more than `depth_threshold` of the
local depth; and the Sobel window is the same across as down.
"""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SIZE = (240, 200)
EDGE = (255, 0, 255)
SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
BACKGROUND_NORMAL = np.array([0.0, 0.0, 1.0])


def render(ctx, **properties):
    """The image with edgePost, and the view normals of the scene (rows top first)."""
    post = [("edgePost", {"sample_distance": 1, "edge_color": EDGE, **properties})]
    renderer = Renderer(ctx, SPHERE, style("default", post=post, lights=[light((0, 0, 10))],
                                           orthographic=True, atom_scale=1.0), size=SIZE)
    image = renderer.render_image()
    w, h = renderer.gbuffer.size
    normals = np.frombuffer(renderer.gbuffer.normal.read(), np.uint8).reshape(h, w, 4)[::-1]
    renderer.release()
    return image, normals[..., :3].astype(float) / 255.0 * 2.0 - 1.0, normals[..., 3] > 0


def beside_the_silhouette(covered):
    """Background pixels next to the sphere along x or y, where the silhouette runs
    across that axis (within 15 degrees): (rows, cols, neighbour rows, neighbour cols, side)."""
    rows, cols = np.nonzero(covered)
    cy, cx = rows.mean(), cols.mean()
    found = []
    for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        shifted = np.zeros_like(covered)
        shifted[max(-dy, 0):covered.shape[0] - max(dy, 0), max(-dx, 0):covered.shape[1] - max(dx, 0)] = \
            covered[max(dy, 0):covered.shape[0] - max(-dy, 0), max(dx, 0):covered.shape[1] - max(-dx, 0)]
        r, c = np.nonzero(shifted & ~covered)       # background whose neighbour (r+dy, c+dx) is the sphere
        angle = np.degrees(np.arctan2(r - cy, c - cx))
        axis = 0.0 if dx else 90.0
        facing = np.abs(((angle - axis + 90) % 180) - 90) < 15
        found.append((r[facing], c[facing], r[facing] + dy, c[facing] + dx, "across" if dx else "down"))
    return found


def test_the_normal_threshold_is_the_step_it_inks_across_and_down(gl_ctx):
    """Depth edges off. Below most of the silhouette's normal steps, the threshold
    inks most of the pixels beside it on every side; above them all, none."""
    _, normals, covered = render(gl_ctx)
    sides = beside_the_silhouette(covered)
    steps = np.concatenate([np.linalg.norm(normals[nr, nc] - BACKGROUND_NORMAL, axis=1)
                            for _, _, nr, nc, _ in sides])
    for threshold, least, most in ((np.percentile(steps, 20) - 0.01, 0.6, 1.0), (steps.max() + 0.05, 0.0, 0.1)):
        # creases: every normal jump over the threshold inks (issue #13: by default only
        # atom-bond junctions and jumps over a depth step, which depth_threshold 10 removes)
        image, _, _ = render(gl_ctx, normal_threshold=float(threshold), depth_threshold=10.0, creases=True)
        inked = np.all(image == np.array(EDGE, np.uint8), axis=-1)
        for r, c, _, _, side in sides:
            share = inked[r, c].mean()
            assert least <= share <= most, f"threshold {threshold:.3f}, {side}: {share:.0%} inked"


@pytest.mark.parametrize("sample_distance", [1, 2])
def test_depth_edges_ring_the_whole_silhouette(gl_ctx, sample_distance):
    """Normal edges off: the depth step alone inks the background beside the sphere,
    across and down alike."""
    image, _, covered = render(gl_ctx, normal_threshold=8.0, depth_threshold=0.05,
                               sample_distance=sample_distance)
    inked = np.all(image == np.array(EDGE, np.uint8), axis=-1)
    for r, c, _, _, side in beside_the_silhouette(covered):
        assert len(r) > 10 and inked[r, c].mean() > 0.95, f"{side}: {inked[r, c].mean():.0%} inked"


def test_no_edges_inside_the_sphere(gl_ctx):
    image, _, covered = render(gl_ctx, normal_threshold=0.3, depth_threshold=0.05)
    inked = np.all(image == np.array(EDGE, np.uint8), axis=-1)
    rows, cols = np.nonzero(covered)
    radius = np.sqrt(covered.sum() / np.pi)
    inner = np.hypot(rows - rows.mean(), cols - cols.mean()) < radius - 4
    assert not inked[rows[inner], cols[inner]].any()
    assert foreground(image).any()
