"""Saving a file so that every save has its own modification time.

File systems stamp mtimes with a coarse clock (a few ms), so two quick saves of
the same size can look identical; tests save with explicit, increasing stamps.
"""
import itertools
import os
import time

_stamps = itertools.count(1)
_BASE = time.time_ns()


def save(path, text: str) -> None:
    path.write_text(text)
    stamp = _BASE + next(_stamps) * 1_000_000
    os.utime(path, ns=(stamp, stamp))
