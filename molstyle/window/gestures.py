"""Clicks, double-clicks and fullscreen: what glfw leaves to the application.

glfw reports presses and releases only; a click is a press and release with
(almost) no motion between, a double-click two clicks close in time and place.
Pure Python, so the timing rules are unit-tested without a display.
"""
from typing import Optional, Tuple

CLICK_SLOP = 4.0          # window units the pointer may move and still click
DOUBLE_CLICK_S = 0.4      # the common desktop default
CLICK, DOUBLE = "click", "double"


class ClickTracker:
    def __init__(self, slop: float = CLICK_SLOP, interval: float = DOUBLE_CLICK_S):
        self.slop, self.interval = slop, interval
        self._down: Optional[Tuple[float, float]] = None
        self._last_click: Optional[Tuple[float, Tuple[float, float]]] = None

    def press(self, position) -> None:
        self._down = tuple(position)

    def release(self, position, now: float) -> Optional[str]:
        """CLICK, DOUBLE (the second click of a pair) or None (a drag)."""
        down, self._down = self._down, None
        if down is None or _distance(down, position) > self.slop:
            return None
        last = self._last_click
        if last is not None and now - last[0] <= self.interval and _distance(last[1], position) <= self.slop:
            self._last_click = None
            return DOUBLE
        self._last_click = (now, tuple(position))
        return CLICK


def _distance(a, b) -> float:
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5


class Fullscreen:
    """F11: the window fills the monitor it is on; again (or Esc) brings it back."""

    def __init__(self, glfw, handle):
        self.glfw, self.handle = glfw, handle
        self._windowed = None   # (x, y, width, height) to come back to

    @property
    def active(self) -> bool:
        return self._windowed is not None

    def toggle(self) -> None:
        self.leave() if self.active else self.enter()

    def enter(self) -> None:
        g = self.glfw
        monitor = g.get_primary_monitor()
        if self.active or not monitor:
            return
        mode = g.get_video_mode(monitor)
        self._windowed = (*g.get_window_pos(self.handle), *g.get_window_size(self.handle))
        g.set_window_monitor(self.handle, monitor, 0, 0, mode.size.width, mode.size.height,
                             mode.refresh_rate)

    def leave(self) -> bool:
        """True when it was fullscreen."""
        if not self.active:
            return False
        x, y, width, height = self._windowed
        self._windowed = None
        self.glfw.set_window_monitor(self.handle, None, x, y, width, height, 0)
        return True
