"""Elapsed time on stderr for work that takes more than a second (a large render).

A background thread counts the seconds on one terminal line while the work runs
(redrawn in place; nothing until the first second, so quick renders stay silent)
and the last line says how long it took. Not on a terminal, only that last line.
GL calls may hold the interpreter lock: then the count pauses, the last line stays.
"""
import sys
import threading
import time

AFTER_S = 1.0      # quieter than this, nothing is shown
INTERVAL_S = 0.5


class Elapsed:
    def __init__(self, doing: str, done: str, enabled: bool = True, stream=None,
                 after: float = None, clock=time.monotonic):
        self.doing, self.done, self.enabled = doing, done, enabled
        self.stream = stream or sys.stderr
        self.after = AFTER_S if after is None else after
        self.clock = clock
        self._stop = threading.Event()
        self._thread = None
        self._drawn = False

    def __enter__(self) -> "Elapsed":
        self.start = self.clock()
        if self.enabled and _is_terminal(self.stream):
            self._thread = threading.Thread(target=self._count, daemon=True)
            self._thread.start()
        return self

    def _count(self) -> None:
        if self._stop.wait(self.after):
            return
        while not self._stop.is_set():
            self.stream.write(f"\rmolview: {self.doing} ... {self.clock() - self.start:.1f} s")
            self.stream.flush()
            self._drawn = True
            self._stop.wait(INTERVAL_S)

    def __exit__(self, kind, error, trace) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        seconds = self.clock() - self.start
        if not self.enabled:
            return
        if kind is not None:
            if self._drawn:
                self.stream.write("\n")   # the error line starts on a line of its own
        elif seconds >= self.after:
            over = ("\r", " " * 8) if self._drawn else ("", "")   # over the counter's line
            self.stream.write(f"{over[0]}molview: {self.done} in {seconds:.1f} s{over[1]}\n")
        self.stream.flush()


def _is_terminal(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
