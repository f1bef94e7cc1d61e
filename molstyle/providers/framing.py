"""Framing: where the camera looks and how much it shows, from the atoms themselves.

`fit` finds, for one rotation, the centre and the extent (half the smaller image
side, in ångström at the centre's depth) at which the atoms' projected outline,
radii included, fills 1/margin of the image in its tighter direction. It is exact
for orthographic views and, for perspective ones, solves for the eye distance at
which each sphere's tangent lines reach the frame (a bounding sphere would leave
a third of the picture empty). Pure numpy, no GL.

`crystal_orientation` is the default turn for a lattice: the clinographic view of
mineralogy drawings (c up, a toward the viewer, turned 18.4 degrees about c and
tilted 9.5 degrees), which shows a front, a side and a top face.
"""
import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

# tan(turn) = 1/3, tan(tilt) = 1/6: the classical clinographic projection angles
CRYSTAL_TURN_DEG = math.degrees(math.atan(1.0 / 3.0))
CRYSTAL_TILT_DEG = math.degrees(math.atan(1.0 / 6.0))
MAX_FIT_POINTS = 400_000   # atoms x frames; a longer trajectory is fitted on evenly spaced frames
_ITERATIONS = 100
_CANDIDATES = 256         # atoms per image edge the perspective solve starts from


@dataclass(frozen=True)
class Fit:
    center: np.ndarray   # (3,) molecule coordinates: the point at the image centre
    extent: float        # ångström at the centre's depth: half the smaller image side


def fit(points: np.ndarray, radii: np.ndarray, rotation: np.ndarray, aspect: float,
        half_fov: float, margin: float, orthographic: bool,
        center: Optional[np.ndarray] = None) -> Fit:
    """The framing of spheres (points, radii) seen through `rotation`.

    With `center` given, the extent is fitted about it (the centre stays put);
    otherwise the centre is the middle of the projected outline."""
    points = np.asarray(points, np.float64).reshape(-1, 3)
    radii = np.broadcast_to(np.asarray(radii, np.float64), points.shape[:1])
    rotation = np.asarray(rotation, np.float64)
    # x right, y up, z toward the viewer (einsum: a BLAS matmul of N x 3 by 3 x 3 is slower here)
    view = np.einsum("ij,kj->ik", points, rotation)
    low, high = (view - radii[:, None]).min(axis=0), (view + radii[:, None]).max(axis=0)
    fixed = center is not None
    middle = rotation @ np.asarray(center, np.float64) if fixed else (low + high) / 2.0
    side = min(1.0, aspect)   # the smaller side's share of the height
    if orthographic:
        reach = np.abs(np.stack([low, high]) - middle).max(axis=0) if fixed else (high - low) / 2.0
        extent = margin * max(reach[1], reach[0] / aspect) * side
        return Fit(rotation.T @ middle, float(max(extent, 1e-6)))
    limit = math.tan(half_fov) / margin               # the outline's half height, as a tangent
    middle, distance = _perspective(view - middle, radii, limit, aspect, fixed, middle)
    return Fit(rotation.T @ middle, float(max(distance * math.tan(half_fov) * side, 1e-6)))


def _perspective(rel, radii, limit, aspect, fixed, middle):
    """Eye distance (and, unless fixed, the lateral centre) at which the tangent
    outline's half size is `limit` vertically or `aspect * limit` horizontally.

    Solved on the atoms that can touch the outline (the outermost ones toward each
    image edge, ranked for the first estimate of the distance), then checked on all:
    an atom beyond the outline joins them and the solve repeats, so the answer is
    exact, and a 100k-atom fit costs a few full passes instead of dozens."""
    depth_front = float((rel[:, 2] + radii).max())
    reach = np.abs(rel[:, :2]).max(axis=0) + radii.max()
    distance = max(reach[1] / limit, reach[0] / (aspect * limit)) + max(depth_front, 0.0)
    shift = np.zeros(2)
    chosen = _outermost(rel, radii, distance, shift)
    for _ in range(8):
        shift, distance = _solve(rel[chosen], radii[chosen], limit, aspect, fixed, depth_front, distance, shift)
        lo, hi = _tangent_box(rel, radii, distance, shift)
        lo_c, hi_c = _tangent_box(rel[chosen], radii[chosen], distance, shift)
        if np.allclose(lo, lo_c, rtol=0, atol=1e-12) and np.allclose(hi, hi_c, rtol=0, atol=1e-12):
            break
        chosen = np.union1d(chosen, _outermost(rel, radii, distance, shift))
    return middle + np.array([shift[0], shift[1], 0.0]), distance


def _outermost(rel, radii, distance, shift, count=_CANDIDATES):
    """Indices of the atoms whose tangents reach furthest toward each image edge."""
    if len(rel) <= 4 * count:
        return np.arange(len(rel))
    ahead = np.maximum(distance - rel[:, 2] - radii, 1e-9)
    picks = []
    for axis in (0, 1):
        across = rel[:, axis] - shift[axis]
        for sign in (1.0, -1.0):
            score = (sign * across + radii) / ahead
            picks.append(np.argpartition(score, -count)[-count:])
    return np.unique(np.concatenate(picks))


def _solve(rel, radii, limit, aspect, fixed, depth_front, distance, shift):
    shift = np.array(shift, np.float64)
    for _ in range(_ITERATIONS):
        lo, hi = _tangent_box(rel, radii, distance, shift)
        if fixed:   # about a fixed centre the outline need not be symmetric
            scale = max(max(hi[1], -lo[1]) / limit, max(hi[0], -lo[0]) / (aspect * limit))
            move = np.zeros(2)
        else:
            half = (hi - lo) / 2.0
            scale = max(half[1] / limit, half[0] / (aspect * limit))
            move = (hi + lo) / 2.0 * distance
        shift += move
        # screen sizes go as 1 / (eye distance to the atoms): scale the part beyond the front
        new = depth_front + (distance - depth_front) * scale
        done = abs(new - distance) <= 1e-12 * distance and np.abs(move).max(initial=0.0) <= 1e-12 * distance
        distance = new
        if done:
            break
    return shift, distance


def _tangent_box(rel, radii, distance, shift):
    """(low, high) tangents of the spheres' outline seen from an eye at `distance`
    in front of the centre plane, moved sideways by `shift` (x, y).

    A sphere at lateral offset c and distance d ahead, radius r, spans the angles
    atan(c/d) -/+ asin(r/rho); their tangents are (c q -/+ r d) / (d q +/- c r) with
    q = sqrt(c^2 + d^2 - r^2): no trigonometry, so a 100k-atom fit takes milliseconds."""
    ahead = distance - rel[:, 2]
    ahead2_r2 = ahead * ahead - radii * radii
    lo, hi = np.empty(2), np.empty(2)
    for axis in (0, 1):
        across = rel[:, axis] - shift[axis]
        q = np.sqrt(np.maximum(across * across + ahead2_r2, 1e-12))
        rc, rd, cq, dq = radii * across, radii * ahead, across * q, ahead * q
        hi[axis] = float(((cq + rd) / np.maximum(dq - rc, 1e-9)).max())
        lo[axis] = float(((cq - rd) / np.maximum(dq + rc, 1e-9)).min())
    return lo, hi


def crystal_orientation(cell: np.ndarray) -> np.ndarray:
    """The default rotation (molecule -> view) for a lattice with vectors a, b, c as rows."""
    a, b, c = (np.asarray(v, np.float64) for v in np.asarray(cell, np.float64).reshape(3, 3))
    up = _unit(c)
    right = _unit(b - (b @ up) * up)
    toward = np.cross(right, up)   # a's direction, made orthogonal: right-handed (x, y, z)
    base = np.stack([right, up, toward])
    return _about_x(CRYSTAL_TILT_DEG) @ _about_y(-CRYSTAL_TURN_DEG) @ base


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-12 else np.array([0.0, 0.0, 1.0])


def _about_x(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]], np.float64)


def _about_y(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], np.float64)


def fit_points(frames: np.ndarray, mask: np.ndarray, radii: np.ndarray):
    """(points, radii) to fit: the masked atoms of every frame (evenly spaced frames
    past MAX_FIT_POINTS), so the camera holds still in playback."""
    frames = np.asarray(frames)
    count = int(mask.sum())
    if count == 0:
        return np.zeros((0, 3)), np.zeros(0)
    step = max(1, math.ceil(frames.shape[0] * count / MAX_FIT_POINTS))
    chosen = frames[::step][:, mask]
    return chosen.reshape(-1, 3), np.tile(np.asarray(radii)[mask], chosen.shape[0])
