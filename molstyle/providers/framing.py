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
_ITERATIONS = 60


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
    view = points @ rotation.T                         # x right, y up, z toward the viewer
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
    outline's half size is `limit` vertically or `aspect * limit` horizontally."""
    depth_front = float((rel[:, 2] + radii).max())
    reach = np.abs(rel[:, :2]).max(axis=0) + radii.max()
    distance = max(reach[1] / limit, reach[0] / (aspect * limit)) + max(depth_front, 0.0)
    shift = np.zeros(2)
    for _ in range(_ITERATIONS):
        lo, hi = _tangent_box(rel, radii, distance, shift)
        half = (hi - lo) / 2.0
        scale = max(half[1] / limit, half[0] / (aspect * limit))
        move = (hi + lo) / 2.0 * (distance - 0.0) if not fixed else np.zeros(2)
        if fixed:   # about a fixed centre the outline need not be symmetric
            scale = max(max(hi[1], -lo[1]) / limit, max(hi[0], -lo[0]) / (aspect * limit))
        shift += move
        # screen sizes go as 1 / (eye distance to the atoms): scale the part beyond the front
        new = depth_front + (distance - depth_front) * scale
        if abs(new - distance) <= 1e-10 * distance and np.abs(move).max(initial=0.0) <= 1e-10 * distance:
            distance = new
            break
        distance = new
    return middle + np.array([shift[0], shift[1], 0.0]), distance


def _tangent_box(rel, radii, distance, shift):
    """(low, high) tangents of the spheres' outline seen from an eye at `distance`
    in front of the centre plane, moved sideways by `shift` (x, y)."""
    ahead = distance - rel[:, 2]
    lo, hi = np.empty(2), np.empty(2)
    for axis in (0, 1):
        across = rel[:, axis] - shift[axis]
        rho = np.hypot(across, ahead)
        base = np.arctan2(across, ahead)
        spread = np.arcsin(np.clip(radii / np.maximum(rho, 1e-12), 0.0, 1.0))
        hi[axis] = math.tan(min(float((base + spread).max()), 1.5))
        lo[axis] = math.tan(max(float((base - spread).min()), -1.5))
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
