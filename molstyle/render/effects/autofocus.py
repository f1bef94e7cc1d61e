"""Where a photographer would focus: the front of the atoms at the image centre.

Depth of field without a `focus` selection keeps the subject sharp: the subject
is what the image centre shows, so the focus follows the view as the molecule
turns or the window pans. The atoms whose discs reach within SUBJECT_WINDOW of
the image centre are the subject's candidates; the nearest surface among them
is what the eye meets there (C60's front atoms, not its far side; a crystal's
nearest corner; the ring of a flat molecule). A `focus` selection counts by the
part of it in view (`seen`): the atoms no nearer atom hides. Pure numpy over the
visible atoms, once per view.
"""
from typing import Optional

import numpy as np

# of the image's half-height, around its centre
SUBJECT_WINDOW = 0.25


def on_screen(positions: np.ndarray, radii: np.ndarray, camera, aspect: float):
    """Per atom: its disc's centre (x, y) and radius in half-height units, its depth."""
    view = positions @ camera.view[:3, :3].T + camera.view[:3, 3]
    depth = -view[:, 2]
    scale = camera.projection[1, 1]           # half-height units per view unit (at depth 1)
    per_depth = np.ones_like(depth) if camera.orthographic else 1.0 / np.maximum(depth, 1e-6)
    x = view[:, 0] * camera.projection[0, 0] * per_depth * aspect
    y = view[:, 1] * scale * per_depth
    return x, y, radii * scale * per_depth, depth


def subject_front(positions: np.ndarray, radii: np.ndarray, camera, aspect: float) -> Optional[float]:
    """The view distance of the front of the atoms at the image centre (None: no atoms)."""
    if len(positions) == 0:
        return None
    x, y, reach, depth = on_screen(positions, radii, camera, aspect)
    off_centre = np.hypot(x, y) - reach
    candidates = off_centre <= SUBJECT_WINDOW
    if not candidates.any():                   # nothing near the centre: the nearest disc to it
        candidates = off_centre <= off_centre.min() + 1e-9
    return float((depth - radii)[candidates].min())


def seen(positions: np.ndarray, radii: np.ndarray, chosen: np.ndarray, camera, aspect: float) -> np.ndarray:
    """Which of the `chosen` atoms (a mask) show their centre: no other atom's disc
    covers it from in front. A selection to focus on counts by its visible part."""
    x, y, reach, depth = on_screen(positions, radii, camera, aspect)
    front = depth - radii
    shown = np.zeros(len(positions), bool)
    for i in np.flatnonzero(chosen):
        covers = (np.hypot(x - x[i], y - y[i]) < reach) & (front < front[i] - 0.5 * radii[i])
        shown[i] = not covers.any()
    return shown


class SubjectCache:
    """subject_front once per view and frame for one molecule's visible atoms."""

    def __init__(self):
        self._key = None
        self._value = None

    def front(self, frame) -> Optional[float]:
        selections = frame.selections
        camera = frame.camera
        size = frame.size
        key = (id(selections), camera.view.tobytes(), camera.projection.tobytes(), frame.frame_index)
        if key != self._key:
            visible = selections.visible
            positions = selections.molecule.positions(frame.frame_index)[visible]
            self._value = subject_front(positions, selections.radii[visible], camera, size[0] / size[1])
            self._key = key
        return self._value

    def focus_range(self, frame, selection) -> Optional[tuple]:
        """Front and back view distances of the part of `selection` in view: its
        atoms that show (all of it where none shows); None: it picks no atom."""
        selections = frame.selections
        camera, size = frame.camera, frame.size
        mask = selections.mask(selection)
        if not mask.any():
            return None
        key = ("focus", id(selections), repr(selection), camera.view.tobytes(), frame.frame_index)
        if key != getattr(self, "_focus_key", None):
            visible = selections.visible
            positions = selections.molecule.positions(frame.frame_index)[visible]
            radii = selections.radii[visible]
            chosen = mask[visible]
            shown = seen(positions, radii, chosen, camera, size[0] / size[1])
            part = shown if shown.any() else chosen
            distance = -(positions[part] @ camera.view[2, :3] + camera.view[2, 3])
            self._focus = (float((distance - radii[part]).min()), float((distance + radii[part]).max()))
            self._focus_key = key
        return self._focus
