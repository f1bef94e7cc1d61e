"""Culling: the scene pass draws only the instances that can change a pixel.

Exact by construction: an instance is dropped only where it provably writes no
fragment that survives, so the image is the same with culling on or off
(tests/render/test_culling.py). Two tests, both per instance, in numpy:

- Frustum and pixel centres. From the view, the projection and the target size,
  each instance's proxy (the impostor's quad exactly as its vertex shader lays it
  out, or a ball around the mesh) gets a screen box. GL rasterises a fragment
  only at a pixel centre inside a triangle, so a box holding no pixel centre of
  the target (outside the frustum, or between centres: a small or distant atom,
  most half-bonds at a reduced render scale) draws nothing.
- Occlusion (impostors with the depth pre-pass). After the pre-pass the depth of
  every pixel is final; the shading pass keeps only fragments at that depth
  (scene_impostor.frag, DEPTH_TESTED). An instance whose nearest point lies behind
  the deepest pixel of its box by a margin has none, so the shading pass skips it.
  The depth is read back once per view.

Kept instances stay in their original order (a masked copy), so ties in depth
resolve as without culling. Work is done when the view, the projection or the
target size changes; a frame with none of those changed only draws. The shadow
and hull passes draw the full groups: the light sees other atoms than the
camera, and a hull can poke out from behind the atom in front.
"""
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import moderngl
import numpy as np

PIXEL_MARGIN = 0.05        # pixels: float rounding and llvmpipe's 1/256 px vertex snapping
DEPTH_MARGIN = 1e-4        # window depth: 5x scene_impostor.frag's DEPTH_EPSILON
EYE_MARGIN = 1e-4          # fraction of the depth: a proxy this close to the eye is always kept

SPHERE_ATTRIBUTES = ("a_center", "a_radius")
BOND_ATTRIBUTES = ("a_start", "a_end", "a_radius")


@dataclass
class ScreenBoxes:
    """Per instance: drawn at all, the pixel-centre range of its box, its nearest window depth."""
    keep: np.ndarray                      # (n,) bool
    columns: Tuple[np.ndarray, np.ndarray]   # first and last pixel-centre column (int32)
    rows: Tuple[np.ndarray, np.ndarray]
    near: np.ndarray                      # (n,) window depth of the instance's nearest point


# -- screen boxes ------------------------------------------------------------------------

def _view_points(points: np.ndarray, view: np.ndarray) -> np.ndarray:
    return points @ view[:3, :3].T.astype(np.float32) + view[:3, 3].astype(np.float32)


def window_depth(depth: np.ndarray, projection: np.ndarray, orthographic: bool) -> np.ndarray:
    """Window depth (0..1) of view-space points at positive distance `depth` down -z."""
    if orthographic:
        ndc = -projection[2, 2] * depth + projection[2, 3]
    else:
        ndc = (-projection[2, 2] * depth + projection[2, 3]) / np.maximum(depth, 1e-30)
    return (0.5 * ndc + 0.5).astype(np.float32)


def sphere_boxes(centers, radii, view, projection, orthographic, impostor):
    """(x0, x1, y0, y1) in NDC, undecided, gone, nearest depth: the proxies of atoms.

    Impostor: the quad of geometry/sphere_impostor.vert (its FRONT_PLANE quad lies
    on the same rays). Mesh: the icosphere is inside the ball of radius r."""
    c = _view_points(centers, view)
    r = radii.astype(np.float32)
    depth = -c[:, 2]
    if orthographic:
        lo_x, hi_x, lo_y, hi_y = c[:, 0] - r, c[:, 0] + r, c[:, 1] - r, c[:, 1] + r
        undecided = np.zeros(len(c), bool)
        reach = r
    elif impostor:
        lo_x, hi_x, lo_y, hi_y, undecided, reach = _quad_tan_box(c, r)
    else:
        lo_x, hi_x, lo_y, hi_y, undecided = _ball_tan_box(c, r)
        reach = r
    gone = (depth + reach < 0.0) | (depth - reach > 0.0) & False
    x0, x1 = _to_ndc(lo_x, hi_x, projection[0, 0], projection[0, 3], orthographic)
    y0, y1 = _to_ndc(lo_y, hi_y, projection[1, 1], projection[1, 3], orthographic)
    return (x0, x1, y0, y1), undecided, (depth + reach, depth - r - reach + r), depth - r


def _to_ndc(lo, hi, scale, offset, orthographic):
    if orthographic:
        return lo * scale + offset, hi * scale + offset
    return lo * scale, hi * scale


def _quad_tan_box(c, r):
    """The impostor quad's corners in tan space (x/depth, y/depth), as the shader makes them."""
    d = np.sqrt(np.einsum("ij,ij->i", c, c))
    depth = -c[:, 2]
    safe = d > r * 1.0001
    half = np.where(safe, r * d / np.sqrt(np.maximum(d * d - r * r, 1e-30)), 0.0).astype(np.float32)
    to_eye = -c / np.maximum(d, 1e-20)[:, None]
    helper = np.zeros_like(c)
    flat = np.abs(to_eye[:, 1]) < 0.99
    helper[flat, 1] = 1.0
    helper[~flat, 0] = 1.0
    right = np.cross(helper, to_eye)
    right /= np.maximum(np.linalg.norm(right, axis=1), 1e-30)[:, None]
    up = np.cross(to_eye, right)
    right *= half[:, None]
    up *= half[:, None]
    xs, ys, zs = [], [], []
    for sx, sy in ((-1, -1), (1, -1), (-1, 1), (1, 1)):
        corner = c + sx * right + sy * up
        xs.append(corner[:, 0])
        ys.append(corner[:, 1])
        zs.append(-corner[:, 2])
    zs = np.stack(zs)
    undecided = ~safe | (zs.min(axis=0) <= EYE_MARGIN * depth)
    z = np.maximum(zs, 1e-30)
    tx, ty = np.stack(xs) / z, np.stack(ys) / z
    reach = half * np.float32(1.5) + r          # every corner within this of the centre (both quads)
    return tx.min(axis=0), tx.max(axis=0), ty.min(axis=0), ty.max(axis=0), undecided, reach


def _ball_tan_box(c, r):
    """A conservative tan-space box of the ball (the box around it, projected)."""
    depth = -c[:, 2]
    near, far = depth - r, depth + r
    undecided = near <= EYE_MARGIN * depth
    near = np.maximum(near, 1e-30)
    lo_x = np.where(c[:, 0] - r < 0, (c[:, 0] - r) / near, (c[:, 0] - r) / far)
    hi_x = np.where(c[:, 0] + r > 0, (c[:, 0] + r) / near, (c[:, 0] + r) / far)
    lo_y = np.where(c[:, 1] - r < 0, (c[:, 1] - r) / near, (c[:, 1] - r) / far)
    hi_y = np.where(c[:, 1] + r > 0, (c[:, 1] + r) / near, (c[:, 1] + r) / far)
    return lo_x, hi_x, lo_y, hi_y, undecided
