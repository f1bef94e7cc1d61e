"""Watching files for saves by polling: no extra dependency, no threads.

A file's signature is (mtime in ns, size, inode): an editor that saves in place
changes the first two, one that writes a new file and renames it over the old
one changes the inode. A missing file (mid-save, or deleted) is a signature too,
so its return is noticed.
"""
import os
import time
from pathlib import Path
from typing import Callable, Dict, Iterable, Optional, Tuple

POLL_INTERVAL = 0.05   # seconds; a save shows within this plus one frame

Signature = Optional[Tuple[int, int, int]]


def signature(path: Path) -> Signature:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size, st.st_ino


class FileWatcher:
    """Polls a set of files at most every `interval` seconds."""

    def __init__(self, paths: Iterable[Path] = (), interval: float = POLL_INTERVAL,
                 clock: Callable[[], float] = time.monotonic):
        self.interval = interval
        self.clock = clock
        self._seen: Dict[Path, Signature] = {}
        self._last_poll = clock()
        self.watch(paths)

    @property
    def paths(self) -> Tuple[Path, ...]:
        return tuple(self._seen)

    def watch(self, paths: Iterable[Path]) -> None:
        """Replace the watched set; files already watched keep their last signature,
        so a save made while the set is being changed is not lost."""
        self._seen = {Path(p): self._seen.get(Path(p), signature(Path(p))) for p in paths}

    def next_poll_in(self) -> float:
        return max(0.0, self._last_poll + self.interval - self.clock())

    def poll(self) -> bool:
        """True when a watched file changed since the last poll; checks at most
        once per interval (earlier calls return False at the cost of a clock read)."""
        if self.next_poll_in() > 0.0:
            return False
        return self.check()

    def check(self) -> bool:
        """Compare signatures now, whatever the interval."""
        self._last_poll = self.clock()
        changed = False
        for path, seen in self._seen.items():
            now = signature(path)
            if now != seen:
                self._seen[path] = now
                changed = True
        return changed
