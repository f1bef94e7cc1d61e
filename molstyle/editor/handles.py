"""Light handles in the view: where a light shows on screen, and where a drag puts it.

Pure numpy over the renderer's Camera. A point light's handle is the light
itself; a directional light's is its direction on the molecule's bounding
sphere (only the direction matters). Dragging keeps the handle's depth, so a
light moves in the screen's plane; a directional light keeps its distance.
"""
from typing import Optional, Tuple

import numpy as np

LIMIT = 1000.0     # the loader's range for a light position


def _offset(light, rotation) -> np.ndarray:
    offset = np.asarray(light.position, float)
    return np.asarray(rotation, float) @ offset if not light.movable else offset


def handle_view_point(light, camera) -> np.ndarray:
    """The handle's position in view space."""
    offset = _offset(light, camera.rotation)
    if light.type == "directional":
        norm = np.linalg.norm(offset)
        offset = offset / norm * camera.radius if norm > 0 else np.array([0.0, 0.0, camera.radius])
    return camera.center_view + offset


def to_screen(point, camera, window_size) -> Optional[Tuple[float, float]]:
    """Window coordinates (y down) of a view-space point, None behind the eye."""
    clip = camera.projection @ np.append(point, 1.0)
    if clip[3] <= 1e-6:
        return None
    ndc = clip[:3] / clip[3]
    width, height = window_size
    return float((ndc[0] + 1) / 2 * width), float((1 - ndc[1]) / 2 * height)


def from_screen(xy, depth_z: float, camera, window_size) -> np.ndarray:
    """The view-space point at window position `xy` and view depth `depth_z` (negative)."""
    width, height = window_size
    ndc = np.array([xy[0] / width * 2 - 1, 1 - xy[1] / height * 2])
    p = camera.projection
    if camera.orthographic:
        x, y = (ndc[0] - p[0, 3]) / p[0, 0], (ndc[1] - p[1, 3]) / p[1, 1]
    else:
        x, y = ndc[0] * -depth_z / p[0, 0], ndc[1] * -depth_z / p[1, 1]
    return np.array([x, y, depth_z])


def _ray(xy, camera, window_size):
    """(origin, unit direction) in view space of the eye ray through window position `xy`."""
    near = from_screen(xy, -1.0, camera, window_size)
    if camera.orthographic:
        return np.array([near[0], near[1], 0.0]), np.array([0.0, 0.0, -1.0])
    return np.zeros(3), near / np.linalg.norm(near)


def _on_sphere(xy, camera, window_size, front: bool) -> np.ndarray:
    """Where the eye ray meets the bounding sphere (its front or back half), or the
    sphere's rim nearest the ray when it misses: a directional handle stays under the cursor."""
    origin, direction = _ray(xy, camera, window_size)
    center, radius = camera.center_view, camera.radius
    along = float(np.dot(center - origin, direction))
    closest = origin + direction * along
    miss2 = float(np.dot(closest - center, closest - center))
    if miss2 >= radius * radius:
        offset = closest - center
        norm = np.linalg.norm(offset)
        return center + (offset / norm * radius if norm > 0 else np.array([0.0, 0.0, radius]))
    half = np.sqrt(radius * radius - miss2)
    return origin + direction * (along - half if front else along + half)


def dragged_position(light, camera, xy, window_size) -> list:
    """The light's new `position` for its handle dropped at window position `xy`."""
    start = handle_view_point(light, camera)
    if light.type == "directional":
        point = _on_sphere(xy, camera, window_size, front=start[2] >= camera.center_view[2])
        offset = point - camera.center_view
        length = np.linalg.norm(light.position)
        offset = offset / np.linalg.norm(offset) * (length if length > 0 else 10.0)
    else:
        offset = from_screen(xy, start[2], camera, window_size) - camera.center_view
    if not light.movable:
        offset = np.asarray(camera.rotation, float).T @ offset
    return [float(round(min(LIMIT, max(-LIMIT, v)), 3)) for v in offset]
