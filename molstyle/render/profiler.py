"""GPU time per pass from GL timer queries, for the benchmark (off by default).

GL forbids nested GL_TIME_ELAPSED queries, yet a pass may well sit inside another
(a hull pass inside the scene pass). So each pass is timed in segments: opening
an inner pass closes the outer one's running query and reopens a fresh one when
the inner pass ends. A pass's time is the sum of its segments, i.e. exclusive of
the passes nested in it, and the passes of a frame add up to the frame's GPU time.

Queries come from a pool made once (grown on first use) and reused every frame.
The results are read after the frame (`results_ms`); read them after
`ctx.finish()` (as the benchmark does) and they cost no stall.

moderngl reads query results into 32 bits, which GL clamps at 4.29 s; a slow pass
on llvmpipe passes that. Where the context is EGL (headless: the benchmark), the
queries are made and read through the GL entry points directly, in 64 bits.
"""
import ctypes
from contextlib import contextmanager, nullcontext
from typing import Dict, List, Optional, Tuple

import moderngl

GL_TIME_ELAPSED = 0x88BF
GL_QUERY_RESULT = 0x8866
_CLAMPED_32 = 0xFFFFFFFF   # a 32-bit result at its limit: no valid time


class _ModernglQueries:
    """Queries through moderngl (any context), results clamped to 32 bits."""

    def __init__(self, ctx):
        self.ctx = ctx
        self._queries = []

    def grow(self) -> None:
        self._queries.append(self.ctx.query(time=True))

    def begin(self, index: int) -> None:
        self._queries[index].mglo.begin()

    def end(self, index: int) -> None:
        self._queries[index].mglo.end()

    def result_ns(self, index: int) -> Optional[int]:
        elapsed = self._queries[index].elapsed
        return None if elapsed == _CLAMPED_32 else elapsed

    def release(self) -> None:
        self._queries.clear()   # moderngl 5.x queries have no release(); GL frees them with the context


class _EglQueries:
    """The same through glGenQueries / glGetQueryObjectui64v of the current EGL context."""

    def __init__(self):
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetCurrentContext.restype = ctypes.c_void_p
        if not egl.eglGetCurrentContext():
            raise OSError("no current EGL context")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]

        def entry(name, *args):
            pointer = egl.eglGetProcAddress(name.encode())
            if not pointer:
                raise OSError(f"no {name}")
            return ctypes.CFUNCTYPE(None, *args)(pointer)

        uint = ctypes.c_uint
        self._gen = entry("glGenQueries", ctypes.c_int, ctypes.POINTER(uint))
        self._delete = entry("glDeleteQueries", ctypes.c_int, ctypes.POINTER(uint))
        self._begin = entry("glBeginQuery", uint, uint)
        self._end = entry("glEndQuery", uint)
        self._get = entry("glGetQueryObjectui64v", uint, uint, ctypes.POINTER(ctypes.c_uint64))
        self._names: List[int] = []

    def grow(self) -> None:
        name = ctypes.c_uint(0)
        self._gen(1, ctypes.byref(name))
        self._names.append(name.value)

    def begin(self, index: int) -> None:
        self._begin(GL_TIME_ELAPSED, self._names[index])

    def end(self, index: int) -> None:
        self._end(GL_TIME_ELAPSED)

    def result_ns(self, index: int) -> Optional[int]:
        value = ctypes.c_uint64(0)
        self._get(self._names[index], GL_QUERY_RESULT, ctypes.byref(value))
        return value.value

    def release(self) -> None:
        if self._names:
            names = (ctypes.c_uint * len(self._names))(*self._names)
            self._delete(len(self._names), names)
        self._names = []


def _queries(ctx):
    try:
        return _EglQueries()
    except (OSError, AttributeError):
        return _ModernglQueries(ctx)


class PassTimer:
    def __init__(self, ctx: moderngl.Context, enabled: bool = False):
        self.ctx = ctx
        self.enabled = enabled
        self._pool = _queries(ctx) if enabled else None
        self._size = 0                                  # queries made so far
        self._segments: List[Tuple[str, int]] = []      # this frame: (pass, query index)
        self._open: List[str] = []                      # stack of running passes
        self._running: Optional[int] = None

    def measure(self, name: str):
        if not self.enabled:
            return nullcontext()
        return self._measure(name)

    @contextmanager
    def _measure(self, name: str):
        self._pause()
        self._open.append(name)
        self._resume()
        try:
            yield
        finally:
            self._pause()
            self._open.pop()
            self._resume()

    def _pause(self) -> None:
        if self._running is not None:
            self._pool.end(self._running)
            self._running = None

    def _resume(self) -> None:
        if not self._open:
            return
        index = len(self._segments)
        if index == self._size:
            self._pool.grow()
            self._size += 1
        self._segments.append((self._open[-1], index))
        self._pool.begin(index)
        self._running = index

    def results_ms(self) -> Dict[str, Optional[float]]:
        """Milliseconds per pass of the last frame, in first-use order (waits for the GPU).

        A pass whose query gave no valid result maps to None.
        """
        totals: Dict[str, Optional[float]] = {}
        for name, index in self._segments:
            elapsed = self._pool.result_ns(index)
            if name in totals and totals[name] is None:
                continue
            totals[name] = None if elapsed is None else totals.get(name, 0.0) + elapsed / 1e6
        return totals

    def start_frame(self) -> None:
        if self.enabled:
            self._pause()
        self._open = []
        self._segments = []

    def release(self) -> None:
        if self._pool is not None:
            self._pause()
            self._pool.release()
            self._pool = None
        self._size = 0
        self._segments = []
