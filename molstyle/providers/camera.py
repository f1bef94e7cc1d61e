"""CameraProvider: from the style's camera settings and the molecule's bounds to a Camera.

The camera looks down -z. The view (rotation, zoom, pan) turns the molecule about
its centre, so a fixed light turns with the molecule and a movable one does not.
"""
import math
from dataclasses import dataclass, field, replace

import numpy as np

from molstyle.style.model import CameraSettings


def rotation_matrix(x_deg: float = 0.0, y_deg: float = 0.0, z_deg: float = 0.0) -> np.ndarray:
    """Rotation about x, then y, then z (degrees), as a 3x3 matrix."""
    def axis(angle, i, j):
        c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        m = np.eye(3)
        m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
        return m
    return axis(z_deg, 0, 1) @ axis(y_deg, 2, 0) @ axis(x_deg, 1, 2)


@dataclass(frozen=True)
class View:
    """What the user changes interactively: the molecule's rotation, zoom and pan."""
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))
    zoom: float = 1.0                      # > 1 magnifies
    pan: tuple = (0.0, 0.0)                # in units of the framed radius
    orthographic: bool = None              # None: as the style says

    def rotated(self, matrix: np.ndarray) -> "View":
        return replace(self, rotation=np.asarray(matrix) @ self.rotation)


@dataclass(frozen=True)
class Bounds:
    """The molecule's bounding sphere, radii of the atoms included."""
    center: np.ndarray
    radius: float


@dataclass(frozen=True)
class Camera:
    view: np.ndarray          # 4x4 world (molecule) -> view space
    projection: np.ndarray    # 4x4 view -> clip
    near: float
    far: float
    orthographic: bool
    distance: float           # from the eye to the molecule's centre
    radius: float             # the molecule's bounding radius
    rotation: np.ndarray      # 3x3 model rotation (for fixed lights)
    bgcolor: tuple            # 0-255
    viewport_height: float    # view-space height seen at the centre (for pixel sizes)

    @property
    def center_view(self) -> np.ndarray:
        return np.array([0.0, 0.0, -self.distance])

    def linear_depth_range(self) -> tuple:
        """The molecule's own front and back as view distances (for normalised depth)."""
        return self.distance - self.radius, self.distance + self.radius


class CameraProvider:
    def __init__(self, settings: CameraSettings):
        self.settings = settings

    def camera(self, bounds: Bounds, aspect: float, view: View = View()) -> Camera:
        s = self.settings
        ortho = s.orthographic if view.orthographic is None else view.orthographic
        radius = max(float(bounds.radius), 1e-3)
        framed = radius * s.margin / max(view.zoom, 1e-6)
        half_fov = math.radians(s.fov) / 2.0
        if ortho:
            half_height = framed / min(1.0, aspect)  # a portrait image fits the width
            distance = radius * 3.0 + 1.0
        else:
            # the tighter of the vertical and horizontal half-angles must hold the sphere
            half_angle = half_fov if aspect >= 1.0 else math.atan(aspect * math.tan(half_fov))
            distance = max(framed / math.sin(half_angle), radius * 1.05 + 0.5)
            half_height = distance * math.tan(half_fov)
        near = max(distance - radius * 1.02, distance * 0.01)
        far = distance + radius * 1.02
        if ortho:
            projection = orthographic(half_height * aspect, half_height, near, far)
        else:
            projection = perspective(half_fov, aspect, near, far)
        pan = np.array([view.pan[0] * framed, view.pan[1] * framed, 0.0])
        matrix = np.eye(4)
        matrix[:3, :3] = view.rotation
        matrix[:3, 3] = -view.rotation @ np.asarray(bounds.center, float) + pan + [0.0, 0.0, -distance]
        return Camera(view=matrix, projection=projection, near=near, far=far, orthographic=ortho,
                      distance=distance, radius=radius, rotation=np.asarray(view.rotation),
                      bgcolor=tuple(s.bgcolor), viewport_height=2.0 * half_height)


def perspective(half_fov: float, aspect: float, near: float, far: float) -> np.ndarray:
    f = 1.0 / math.tan(half_fov)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def orthographic(half_width: float, half_height: float, near: float, far: float) -> np.ndarray:
    m = np.eye(4)
    m[0, 0], m[1, 1] = 1.0 / half_width, 1.0 / half_height
    m[2, 2], m[2, 3] = -2.0 / (far - near), -(far + near) / (far - near)
    return m
