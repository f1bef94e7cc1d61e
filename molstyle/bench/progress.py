"""A small progress bar on stderr (no dependency): done/total, what runs, time left."""
import sys
import time


class Progress:
    def __init__(self, total: int, enabled: bool = True, stream=None, width: int = 28):
        self.total = max(1, int(total))
        self.done = 0
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.width = width
        self.started = time.perf_counter()
        self._last_draw = 0.0
        self._interactive = hasattr(self.stream, "isatty") and self.stream.isatty()

    def advance(self, label: str = "", steps: int = 1) -> None:
        self.done = min(self.total, self.done + steps)
        self._draw_if_due(label)

    def shrink(self, steps: int) -> None:
        """Fewer steps to go than planned (a time budget cut a case short)."""
        self.total = max(self.done, self.total - max(0, steps))

    def _draw_if_due(self, label: str) -> None:
        now = time.perf_counter()
        # a terminal redraws in place a few times a second; a log gets a line every 10 s
        interval = 0.2 if self._interactive else 10.0
        if self.enabled and (now - self._last_draw >= interval or self.done == self.total):
            self._last_draw = now
            self._draw(label, now)

    def _draw(self, label: str, now: float) -> None:
        fraction = self.done / self.total
        filled = int(round(fraction * self.width))
        elapsed = now - self.started
        left = elapsed / fraction - elapsed if fraction > 0 else 0.0
        bar = "#" * filled + "." * (self.width - filled)
        text = f"[{bar}] {self.done}/{self.total} {label[:32]:32s} {_clock(elapsed)} (~{_clock(left)} left)"
        end = "\r" if self._interactive and self.done < self.total else "\n"
        self.stream.write(("\r" if self._interactive else "") + text + end)
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and self.done < self.total and self._interactive:
            self.stream.write("\n")
            self.stream.flush()


def _clock(seconds: float) -> str:
    seconds = int(max(0, seconds))
    return f"{seconds // 60:d}:{seconds % 60:02d}"
