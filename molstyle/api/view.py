"""molstyle.View: the camera view as a small mutable object for scripts and notebooks.

It holds what a view document holds (docs/views.md): rotation, zoom, centre, pan,
extent, projection. Methods change it in place and return it, so they chain:
`View().rotate(0, 30, 0).zoomed(1.5)`. Rotations are about the screen's axes
(x right, y up, z toward the viewer), applied after what is already there.
"""
from dataclasses import replace
from pathlib import Path
from typing import Optional

import numpy as np

from molstyle.errors import MolstyleError
from molstyle.providers import camera


class View:
    def __init__(self, rotation=None, zoom: float = 1.0, center=None, pan=(0.0, 0.0),
                 extent: Optional[float] = None, orthographic: Optional[bool] = None):
        """rotation: None (the molecule's default orientation, then turns), three angles
        in degrees (x, then y, then z, from the file's axes) or a 3x3 matrix."""
        self._view = camera.View()
        if rotation is not None:
            matrix = np.asarray(rotation, np.float64)
            matrix = camera.rotation_matrix(*matrix) if matrix.shape == (3,) else matrix
            if matrix.shape != (3, 3):
                raise MolstyleError(f"rotation {rotation!r}: expected three angles or a 3x3 matrix")
            self._view = replace(self._view, rotation=matrix, oriented=False)
        self.zoom, self.center, self.pan, self.extent = zoom, center, pan, extent
        self.orthographic = orthographic

    # -- values -----------------------------------------------------------------------

    @property
    def rotation(self) -> np.ndarray:
        """3x3, molecule -> screen (after the default orientation if `oriented`)."""
        return self._view.rotation.copy()

    @property
    def oriented(self) -> bool:
        return self._view.oriented

    @property
    def zoom(self) -> float:
        return self._view.zoom

    @zoom.setter
    def zoom(self, value: float) -> None:
        value = float(value)
        if not 0 < value < float("inf"):
            raise MolstyleError(f"zoom {value!r}: expected a number above 0")
        self._view = replace(self._view, zoom=value)

    @property
    def center(self):
        return self._view.center

    @center.setter
    def center(self, value) -> None:
        point = None if value is None else tuple(float(v) for v in value)
        if point is not None and len(point) != 3:
            raise MolstyleError(f"center {value!r}: expected three numbers (x, y, z) in ångström")
        self._view = replace(self._view, center=point)

    @property
    def pan(self):
        return self._view.pan

    @pan.setter
    def pan(self, value) -> None:
        self._view = replace(self._view, pan=tuple(float(v) for v in value))

    @property
    def extent(self):
        return self._view.extent

    @extent.setter
    def extent(self, value) -> None:
        self._view = replace(self._view, extent=None if value is None else float(value))

    @property
    def orthographic(self):
        return self._view.orthographic

    @orthographic.setter
    def orthographic(self, value) -> None:
        self._view = replace(self._view, orthographic=None if value is None else bool(value))

    # -- changes ----------------------------------------------------------------------

    def rotate(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> "View":
        """Turn by these degrees about the screen's x, then y, then z axis."""
        self._view = self._view.rotated(camera.rotation_matrix(x, y, z))
        return self

    def zoomed(self, factor: float) -> "View":
        self.zoom = self.zoom * float(factor)
        return self

    def reset(self) -> "View":
        self._view = camera.View()
        return self

    def copy(self) -> "View":
        return View.from_camera(self._view)

    # -- conversions ------------------------------------------------------------------

    def to_camera(self) -> camera.View:
        return self._view

    @classmethod
    def from_camera(cls, view: camera.View) -> "View":
        made = cls()
        made._view = view
        return made

    def to_dict(self) -> dict:
        """The view document (needs a whole rotation: a view from Scene.current_view)."""
        from molstyle.views.document import ViewDocument, view_to_data
        try:
            return view_to_data(ViewDocument(self._view))
        except ValueError as error:
            raise MolstyleError(f"view: {error} (Scene.current_view() gives one)") from None

    def save(self, path) -> Path:
        from molstyle.views.document import save_view, ViewDocument
        self.to_dict()   # the same check
        save_view(ViewDocument(self._view), path)
        return Path(path)

    @classmethod
    def load(cls, path) -> "View":
        from molstyle.views.document import load_view
        return cls.from_camera(load_view(path).view)

    @classmethod
    def from_dict(cls, data: dict, source: str = "<view dict>") -> "View":
        from molstyle.views.document import view_from_data
        return cls.from_camera(view_from_data(data, source=source).view)

    def __repr__(self) -> str:
        angles = "default orientation" if self.oriented and np.array_equal(self.rotation, np.eye(3)) else "turned"
        return (f"<molstyle.View {angles}, zoom {self.zoom:g}, center {self.center}, pan {self.pan}, "
                f"extent {self.extent}, orthographic {self.orthographic}>")


def camera_view(view) -> camera.View:
    """What render(view=...) accepts, as the camera's View."""
    if view is None:
        return camera.View()
    if isinstance(view, View):
        return view.to_camera()
    if isinstance(view, camera.View):
        return view
    if isinstance(view, dict):
        return View.from_dict(view).to_camera()
    if isinstance(view, (str, Path)):
        return View.load(view).to_camera()
    raise MolstyleError(f"view {type(view).__name__}: expected a View, a view dict or a .view.json path")
