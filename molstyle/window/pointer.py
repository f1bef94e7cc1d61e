"""The mouse on the molecule: which atom is pointed at, clicked or double-clicked.

Glue between glfw's presses, releases and motions (gestures.py) and the exact
ray-sphere pick (picking.py). Pointing shows the atom in the label; a click
names it on stdout too; a double-click centres the view on it. A drag hides the
label, and the pick runs once per window step, not once per motion event.
"""
from typing import Optional

from molstyle.providers.camera import View
from molstyle.window.gestures import CLICK, DOUBLE, ClickTracker
from molstyle.window.picking import Picker, atom_info, centred_on


class Pointer:
    def __init__(self, molecule):
        self.molecule = molecule
        self.picker, self.clicks = Picker(molecule), ClickTracker()
        self.hovered: Optional[int] = None    # the atom under the pointer
        self.selected: Optional[int] = None   # the atom last clicked
        self._hover_at = None                 # a position not yet picked

    def atom_at(self, renderer, position, window_size) -> Optional[int]:
        return self.picker.atom_at(renderer, *position, window_size)

    def label(self) -> Optional[str]:
        atom = self.hovered if self.hovered is not None else self.selected
        return None if atom is None else atom_info(self.molecule, atom).label()

    # -- events (each returns True when the label changed) -----------------------------

    def moved(self, position, dragging: bool) -> None:
        if not dragging:
            self._hover_at = tuple(position)

    def pressed(self, position, left: bool) -> bool:
        if left:
            self.clicks.press(position)
        changed = self.hovered is not None
        self.hovered = self._hover_at = None
        return changed

    def released(self, position, left: bool, now: float) -> Optional[str]:
        """CLICK, DOUBLE or None."""
        return self.clicks.release(position, now) if left else None

    def update(self, renderer, window_size) -> bool:
        """Pick at the last position the pointer moved to, if it has not been yet."""
        if self._hover_at is None:
            return False
        atom, self._hover_at = self.atom_at(renderer, self._hover_at, window_size), None
        changed, self.hovered = atom != self.hovered, atom
        return changed

    # -- what a click and a double-click do --------------------------------------------

    def click(self, renderer, position, window_size) -> Optional[str]:
        """Select the atom under the pointer; the line to print for it, or None."""
        self.selected = self.atom_at(renderer, position, window_size)
        if self.selected is None:
            return None
        x, y, z = self.molecule.positions(renderer.frame_index)[self.selected]
        return f"atom: {atom_info(self.molecule, self.selected).label()} at ({x:.3f}, {y:.3f}, {z:.3f})"

    def centred(self, renderer, view: View, position, window_size) -> Optional[View]:
        """The view panned so the atom under the pointer is at the centre, or None."""
        atom = self.atom_at(renderer, position, window_size)
        if atom is None:
            return None
        camera = renderer.camera()   # pan is counted in the camera's pan_unit (ångström at the centre)
        return centred_on(view, camera, self.molecule.positions(renderer.frame_index)[atom], camera.pan_unit)


__all__ = ["Pointer", "CLICK", "DOUBLE"]
