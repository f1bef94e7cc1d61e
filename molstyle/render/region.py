"""Where on screen the molecule is: the rectangle the post effects need to touch.

Full-screen passes cost the same whether the molecule fills the image or a tenth
of it; on a CPU rasteriser that fixed cost is most of a small molecule's frame.
The chain copies each effect's input to its output (a blit, well under a
millisecond) and lets the pass that writes the output run only inside the
molecule's rectangle grown by how far the effect reaches (PostEffect.reach).
"""
from typing import Optional, Tuple

import numpy as np

from molstyle.providers.camera import Camera

Rect = Tuple[int, int, int, int]   # x, y, width, height in pixels, GL's (bottom-left) origin
FULL_SCREEN_FRACTION = 0.8         # a rectangle this large gains nothing: use the screen


def molecule_rect(positions: np.ndarray, reach: float, camera: Camera,
                  size: Tuple[int, int]) -> Optional[Rect]:
    """Pixels covered by spheres of radius `reach` (ångström) around the positions,
    conservatively; None when that is (nearly) the whole screen or crosses the eye."""
    if len(positions) == 0:
        return None
    # in the positions' float32, by contiguous matrices: numpy multiplies float32 by a
    # float64 or transposed matrix many times slower (1M atoms: 0.8 s a frame); the
    # rectangle has `reach` to spare for the rounding
    dtype = np.float32 if positions.dtype == np.float32 else float
    view_matrix, projection = (np.asarray(m, dtype) for m in (camera.view, camera.projection))
    view = positions @ np.ascontiguousarray(view_matrix[:3, :3].T) + view_matrix[:3, 3]
    distance = -view[:, 2]
    if not camera.orthographic and distance.min() - reach <= camera.near:
        return None
    clip = view @ np.ascontiguousarray(projection[:3, :3].T) + projection[:3, 3]
    w = 1.0 if camera.orthographic else np.maximum(distance, 1e-6)
    ndc = clip[:, :2] / (w if np.isscalar(w) else w[:, None])
    nearest = 1.0 if camera.orthographic else max(distance.min() - reach, camera.near)
    half = np.array(size, float) / 2.0
    radius_px = reach * max(camera.projection[0, 0] * half[0], camera.projection[1, 1] * half[1]) / nearest
    low = (ndc.min(axis=0) + 1.0) * half - radius_px
    high = (ndc.max(axis=0) + 1.0) * half + radius_px
    return _clamped(low, high, size)


def grown(rect: Optional[Rect], pixels: Optional[float], size: Tuple[int, int]) -> Optional[Rect]:
    """The rectangle grown by `pixels` on every side (None stays the whole screen)."""
    if rect is None or pixels is None:
        return None
    x, y, w, h = rect
    return _clamped(np.array([x, y]) - pixels, np.array([x + w, y + h]) + pixels, size)


def scaled(rect: Rect, size: Tuple[int, int], target: Tuple[int, int]) -> Rect:
    """The same rectangle on a target of another size (a half-resolution one)."""
    sx, sy = target[0] / size[0], target[1] / size[1]
    x, y, w, h = rect
    x0, y0 = int(np.floor(x * sx)), int(np.floor(y * sy))
    return x0, y0, int(np.ceil((x + w) * sx)) - x0, int(np.ceil((y + h) * sy)) - y0


def _clamped(low, high, size) -> Optional[Rect]:
    x0, y0 = (max(0, int(np.floor(v))) for v in low)
    x1, y1 = min(size[0], int(np.ceil(high[0]))), min(size[1], int(np.ceil(high[1])))
    if x1 <= x0 or y1 <= y0:
        return 0, 0, 0, 0
    if (x1 - x0) * (y1 - y0) >= FULL_SCREEN_FRACTION * size[0] * size[1]:
        return None
    return x0, y0, x1 - x0, y1 - y0
