"""The window's stylesheets: each `--style` kept live, with its last good Style.

A save reloads the stylesheet; a broken save keeps the last good Style and
records the error until a later save loads again. A stylesheet that is broken
from the start shows a neutral style (the built-in `default`) with its error, so
live editing can begin from a half-written file. The files a stylesheet
`extends` are watched too, and the watched set follows edits to `extends`.
"""
import time
from pathlib import Path
from typing import Callable, List, Optional, Sequence, Tuple

from molstyle.errors import MolstyleError
from molstyle.style.loader import load_style, style_files
from molstyle.style.model import Style
from molstyle.window.watcher import POLL_INTERVAL, FileWatcher

RELOADED, BROKEN = "reloaded", "broken"
NEUTRAL_STYLE = "default"


def neutral_style() -> Style:
    return load_style(NEUTRAL_STYLE)


class LiveStyle:
    """One `--style` argument. A file that does not load yet shows `neutral()`'s
    style with its error; without `neutral`, or when the argument names no file
    and no built-in style at all, the first load raises MolstyleError."""

    def __init__(self, spec: str, load: Callable[[str], Style] = load_style,
                 files: Callable[[str], list] = style_files, interval: float = POLL_INTERVAL,
                 clock: Callable[[], float] = time.monotonic,
                 neutral: Optional[Callable[[], Style]] = neutral_style):
        self.spec = spec
        self._load, self._files = load, files
        self.error: Optional[str] = None
        self.loaded = True      # False until the stylesheet has loaded once
        watched = files(spec)   # raises when there is nothing to watch: a typo, not an edit
        try:
            self.style: Style = load(spec)
        except MolstyleError as error:
            if neutral is None:
                raise
            self.style, self.error, self.loaded = neutral(), str(error), False
        self.reloads = 0
        self.watcher = FileWatcher(watched, interval, clock)

    @property
    def name(self) -> str:
        return self.style.name if self.loaded else Path(self.spec).stem

    def error_line(self) -> Optional[str]:
        """The error strip's text, or None."""
        if not self.error:
            return None
        showing = "the last good style" if self.loaded else f"the neutral '{NEUTRAL_STYLE}' style"
        return f"STYLE ERROR: {self.error} (showing {showing} until the next good save)"

    def poll(self) -> Optional[str]:
        """RELOADED, BROKEN (a new error) or None, when no watched file changed."""
        if not self.watcher.poll():
            return None
        return self.reload()

    def reload(self) -> Optional[str]:
        try:
            style = self._load(self.spec)
        except MolstyleError as error:
            message = str(error)
            news = message != self.error
            self.error = message
            self._rewatch()
            return BROKEN if news else None
        self._rewatch()
        if style == self.style and self.error is None:
            return None   # saved unchanged, or a save seen twice (mid-write, then complete)
        self.style, self.error, self.loaded = style, None, True
        self.reloads += 1
        return RELOADED

    def _rewatch(self) -> None:
        try:
            self.watcher.watch(self._files(self.spec))
        except MolstyleError:
            pass   # the file is gone: keep watching the old set, its return is noticed


class StyleSet:
    """The `--style` arguments in order, one of them current (keys 1-9 and Tab)."""

    def __init__(self, specs: Sequence[str], **live_options):
        if not specs:
            raise MolstyleError("no stylesheet given")
        self.styles: List[LiveStyle] = [LiveStyle(s, **live_options) for s in specs]
        self.index = 0

    @property
    def current(self) -> LiveStyle:
        return self.styles[self.index]

    def __len__(self) -> int:
        return len(self.styles)

    def select(self, index: int) -> bool:
        """True when the current style changed (an index past the end is ignored)."""
        if 0 <= index < len(self.styles) and index != self.index:
            self.index = index
            return True
        return False

    def cycle(self, step: int = 1) -> bool:
        return self.select((self.index + step) % len(self.styles))

    def poll(self) -> List[Tuple[int, str]]:
        """(index, RELOADED or BROKEN) for each stylesheet whose files changed."""
        events = []
        for i, live in enumerate(self.styles):
            event = live.poll()
            if event:
                events.append((i, event))
        return events

    def error_line(self) -> Optional[str]:
        """The current style's error, else the first other stylesheet's, naming it."""
        if self.current.error:
            return self.current.error_line()
        for i, live in enumerate(self.styles):
            if live.error:
                return f"STYLE {i + 1} ({live.name}): {live.error_line()}"
        return None

    def next_poll_in(self) -> float:
        return min(live.watcher.next_poll_in() for live in self.styles)
