"""Mouse and keys -> View changes, the way the common molecular viewers do it.

Pure Python and numpy: no glfw, no GL, so the maths is unit-tested. Positions are
window coordinates as glfw reports them (x right, y down, in screen units, not
framebuffer pixels); the View turns the molecule in view space (x right, y up,
z toward the viewer), so a drag to the right turns the molecule's front to the right.
"""
import math
from dataclasses import dataclass, replace
from typing import Optional, Tuple

import numpy as np

from molstyle.providers.camera import View

ZOOM_STEP = 1.1              # per scroll click
MIN_ZOOM, MAX_ZOOM = 0.05, 50.0
ROTATE, PAN = "rotate", "pan"

# What the window does, for `H` and for docs/window.md: (input, action).
BINDINGS = (
    ("left drag", "rotate (trackball)"),
    ("right / middle drag, shift + left drag", "pan"),
    ("scroll", "zoom"),
    ("point at / click an atom", "its element, name, residue, chain, number (a click prints it)"),
    ("double-click an atom", "centre the view on it"),
    ("R", "reset the view"),
    ("O", "toggle orthographic / perspective"),
    ("1 - 9, Tab, shift + Tab", "switch among the --style stylesheets"),
    ("space", "play / pause (multi-frame molecules)"),
    ("left / right arrow", "previous / next frame"),
    ("S", "save a screenshot PNG (its path is printed)"),
    ("shift + S", "save a poster still: the view rendered off screen at --still-size, --still-supersample"),
    ("V", "save the view as a .view.json and print the `molview render` line that redraws it"),
    ("F", "show / hide the frames-per-second meter"),
    ("E", "show / hide the style editor panel (docs/editor.md)"),
    ("F11", "fullscreen on / off"),
    ("H", "show / hide this list (also printed on the terminal)"),
    ("Esc", "leave fullscreen, close this list"),
    ("Q", "quit"),
)


def key_help() -> str:
    width = max(len(keys) for keys, _ in BINDINGS)
    return "\n".join(f"  {keys:<{width}}  {action}" for keys, action in BINDINGS)


# -- the maths -----------------------------------------------------------------------

def trackball_point(x: float, y: float, width: float, height: float) -> np.ndarray:
    """A window position on Bell's virtual trackball, as a unit vector.

    A sphere of radius 1 (half the smaller window side) near the centre, joined
    smoothly to a hyperbolic sheet outside it, so a drag never falls off the ball.
    """
    radius = max(min(width, height), 1.0) / 2.0
    px = (x - width / 2.0) / radius
    py = (height / 2.0 - y) / radius
    d2 = px * px + py * py
    pz = math.sqrt(1.0 - d2) if d2 <= 0.5 else 0.5 / math.sqrt(d2)
    v = np.array([px, py, pz])
    return v / np.linalg.norm(v)


def rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The 3x3 rotation that takes unit vector a to unit vector b (about a x b)."""
    axis = np.cross(a, b)
    s = float(np.linalg.norm(axis))
    c = float(np.clip(np.dot(a, b), -1.0, 1.0))
    if s < 1e-12:
        return np.eye(3)   # no motion (an opposite pair cannot come from one mouse step)
    k = axis / s
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * cross + (1.0 - c) * cross @ cross   # Rodrigues


def rotate(view: View, start: Tuple[float, float], end: Tuple[float, float],
           window_size: Tuple[float, float]) -> View:
    a = trackball_point(*start, *window_size)
    b = trackball_point(*end, *window_size)
    return view.rotated(rotation_between(a, b))


def zoom(view: View, clicks: float) -> View:
    """Scroll up (positive clicks) magnifies."""
    value = float(np.clip(view.zoom * ZOOM_STEP ** clicks, MIN_ZOOM, MAX_ZOOM))
    return replace(view, zoom=value)


def pan(view: View, dx: float, dy: float, pan_per_unit: float) -> View:
    """Move by (dx, dy) window units; `pan_per_unit` converts to View.pan units
    (the framed radius), so the molecule's centre follows the mouse."""
    x, y = view.pan
    return replace(view, pan=(x + dx * pan_per_unit, y - dy * pan_per_unit))


def pan_per_unit(viewport_height: float, framed_radius: float, window_height: float) -> float:
    """View.pan units per window unit: the view-space height seen at the molecule's
    centre spread over the window's height, in framed radii."""
    return viewport_height / max(framed_radius, 1e-9) / max(window_height, 1.0)


def toggle_orthographic(view: View, style_orthographic: bool) -> View:
    current = style_orthographic if view.orthographic is None else view.orthographic
    return replace(view, orthographic=not current)


# -- drags ---------------------------------------------------------------------------

@dataclass
class Drag:
    mode: str
    last: Tuple[float, float]


class Controls:
    """Holds the View and the drag in progress; each input returns True if the view changed."""

    def __init__(self, view: View = View()):
        self.home = view
        self.view = view
        self.drag: Optional[Drag] = None

    def press(self, button: str, shift: bool, position: Tuple[float, float]) -> None:
        """button: "left", "right" or "middle"."""
        mode = ROTATE if button == "left" and not shift else PAN
        self.drag = Drag(mode, tuple(position))

    def release(self) -> None:
        self.drag = None

    def move(self, position: Tuple[float, float], window_size: Tuple[float, float],
             pan_scale: float) -> bool:
        if self.drag is None or tuple(position) == self.drag.last:
            return False
        last, self.drag.last = self.drag.last, tuple(position)
        if self.drag.mode == ROTATE:
            self.view = rotate(self.view, last, position, window_size)
        else:
            self.view = pan(self.view, position[0] - last[0], position[1] - last[1], pan_scale)
        return True

    def scroll(self, clicks: float) -> bool:
        before = self.view.zoom
        self.view = zoom(self.view, clicks)
        return self.view.zoom != before

    def reset(self) -> bool:
        """Back to the starting rotation, zoom and pan; the projection chosen with O stays."""
        self.view = replace(self.home, orthographic=self.view.orthographic)
        return True

    def toggle_orthographic(self, style_orthographic: bool) -> bool:
        self.view = toggle_orthographic(self.view, style_orthographic)
        return True
