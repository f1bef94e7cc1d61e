"""CameraProvider: from the style's camera settings and the molecule's atoms to a Camera.

The camera looks down -z. The view (rotation, zoom, centre, pan) turns the
molecule about the view's centre, so a fixed light turns with the molecule and a
movable one does not. What the view leaves open (no rotation, no centre, no
extent) comes from the atoms: the default orientation (a clinographic view for
crystals), and a framing fitted to their projected outline (framing.py).
"""
import math
from dataclasses import dataclass, field, replace
from typing import Optional

import numpy as np

from molstyle.providers import framing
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
    """What the user changes interactively: the molecule's rotation, zoom, centre and pan.

    `rotation` turns the molecule after its default orientation (none, or
    framing.crystal_orientation for a lattice) unless `oriented` is False, when it
    is the whole turn from the file's axes. None leaves the rest to the molecule
    and the style: center and extent are fitted to the visible atoms.
    """
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))   # 3x3, about the screen axes
    oriented: bool = True                  # apply the molecule's default orientation first
    zoom: float = 1.0                      # > 1 magnifies
    pan: tuple = (0.0, 0.0)                # screen offset, in units of Camera.pan_unit
    orthographic: bool = None              # None: as the style says
    center: Optional[tuple] = None         # ångström, molecule coordinates: turned about, at the image centre
    extent: Optional[float] = None         # ångström at the centre: half the smaller image side at zoom 1
    margin: Optional[float] = None         # None: the style's camera.margin (for a fitted extent)

    def rotated(self, matrix: np.ndarray) -> "View":
        return replace(self, rotation=np.asarray(matrix) @ self.rotation)


@dataclass(frozen=True)
class Bounds:
    """The molecule's bounding sphere, radii of the atoms included; the spheres to
    frame (points, radii; None: the bounding sphere) and the default orientation."""
    center: np.ndarray
    radius: float
    points: Optional[np.ndarray] = field(default=None, compare=False)
    radii: Optional[np.ndarray] = field(default=None, compare=False)
    orientation: Optional[np.ndarray] = field(default=None, compare=False)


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
    resolved: View = None     # the view with rotation, centre and extent filled in
    pan_unit: float = 1.0     # ångström at the centre per View.pan unit

    @property
    def center_view(self) -> np.ndarray:
        return np.array([0.0, 0.0, -self.distance])

    def linear_depth_range(self) -> tuple:
        """The molecule's own front and back as view distances (for normalised depth)."""
        return self.distance - self.radius, self.distance + self.radius


class CameraProvider:
    def __init__(self, settings: CameraSettings):
        self.settings = settings
        self._fitted = (None, None)   # (key, Fit) of the last fit: once per rotation, not per frame

    def resolve(self, bounds: Bounds, aspect: float, view: View = View()) -> View:
        """The view with the whole rotation (oriented False), centre and extent filled in."""
        s = self.settings
        rotation = np.asarray(view.rotation, np.float64)
        if view.oriented and bounds.orientation is not None:
            rotation = rotation @ bounds.orientation
        ortho = s.orthographic if view.orthographic is None else view.orthographic
        center, extent = view.center, view.extent
        if center is None or extent is None:
            found = self._fit(bounds, aspect, rotation, ortho, view)
            center = found.center if center is None else center
            extent = found.extent if extent is None else extent
        return replace(view, rotation=rotation, oriented=False, center=tuple(float(v) for v in center),
                       extent=float(extent))

    def _fit(self, bounds: Bounds, aspect: float, rotation, ortho: bool, view: View) -> framing.Fit:
        margin = self.settings.margin if view.margin is None else view.margin
        key = (aspect, rotation.tobytes(), ortho, margin, self.settings.fov,
               None if view.center is None else tuple(view.center))
        cached_bounds, cached_key = self._fitted[0] or (None, None)
        if cached_bounds is not bounds or cached_key != key:
            points, radii = bounds.points, bounds.radii
            if points is None or not len(points):
                points, radii = np.asarray(bounds.center)[None], np.array([bounds.radius])
            center = None if view.center is None else np.asarray(view.center, np.float64)
            self._fitted = ((bounds, key), framing.fit(points, radii, rotation, aspect, math.radians(self.settings.fov) / 2.0,
                                             margin, ortho, center))
        return self._fitted[1]

    def camera(self, bounds: Bounds, aspect: float, view: View = View()) -> Camera:
        s = self.settings
        view = self.resolve(bounds, aspect, view)
        ortho = s.orthographic if view.orthographic is None else view.orthographic
        center = np.asarray(view.center, np.float64)
        # everything lies within `radius` of the centre: clipping planes for any rotation
        radius = max(float(bounds.radius) + float(np.linalg.norm(center - np.asarray(bounds.center))), 1e-3)
        framed = view.extent / max(view.zoom, 1e-6)
        half_fov = math.radians(s.fov) / 2.0
        half_height = framed / min(1.0, aspect)   # a portrait image fits the width
        if ortho:
            distance = radius * 3.0 + 1.0
        else:
            # zooming in stops where the eye would enter the molecule (or at the fit)
            closest = min(radius * 1.05 + 0.5, view.extent / min(1.0, aspect) / math.tan(half_fov))
            distance = max(half_height / math.tan(half_fov), closest)
            half_height = distance * math.tan(half_fov)
        near = max(distance - radius * 1.02, distance * 0.01)
        far = distance + radius * 1.02
        if ortho:
            projection = orthographic(half_height * aspect, half_height, near, far)
        else:
            projection = perspective(half_fov, aspect, near, far)
        unit = view.extent / max(view.zoom, 1e-6)
        pan = np.array([view.pan[0] * unit, view.pan[1] * unit, 0.0])
        matrix = np.eye(4)
        matrix[:3, :3] = view.rotation
        matrix[:3, 3] = -view.rotation @ center + pan + [0.0, 0.0, -distance]
        return Camera(view=matrix, projection=projection, near=near, far=far, orthographic=ortho,
                      distance=distance, radius=radius, rotation=np.asarray(view.rotation),
                      bgcolor=tuple(s.bgcolor), viewport_height=2.0 * half_height,
                      resolved=view, pan_unit=unit)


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
