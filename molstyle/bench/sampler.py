"""The measuring loop: the styles of one molecule interleaved, frame after frame.

One Renderer per style stays alive; each round renders the same view in every
style (A B C D A B C D ...), so drift of the machine (other work, clocks, heat)
hits all styles alike. A frame's time is render_frame() plus ctx.finish(), wall
clock, so it is the GPU's (llvmpipe's) time as well as ours. No GL timer queries:
they cost a few per cent on effect-heavy styles, so per-pass times are the
separate tool's (bench/passes.py), never taken in the frames timed here.
"""
import time
import weakref
from dataclasses import dataclass, field, replace
from typing import Callable, Dict, List, Optional

import moderngl
import numpy as np

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer


@dataclass
class StyleSamples:
    """What one style of one molecule measured; `error` set if it could not render."""
    style: str
    frame_ms: List[float] = field(default_factory=list)
    error: Optional[str] = None


@dataclass(frozen=True)
class Schedule:
    frames: int = 100
    warmup: int = 3
    step_degrees: float = 2.0
    # seconds for the measured rounds of one molecule (all styles); None: no limit.
    # A slow molecule then measures fewer rounds, never fewer than min_frames.
    budget_s: Optional[float] = None
    min_frames: int = 5

    def rounds(self, round_s: float) -> int:
        if self.budget_s is None or round_s <= 0:
            return self.frames
        return int(min(self.frames, max(self.min_frames, self.budget_s // round_s)))


def view_for(index: int, step_degrees: float) -> View:
    return View(rotation=rotation_matrix(0, index * step_degrees, 0))


_HOMES: "weakref.WeakKeyDictionary[Renderer, View]" = weakref.WeakKeyDictionary()


def framed(renderer: Renderer, view: View) -> View:
    """`view`'s turn on the framing the renderer's first view was fitted to, as the
    window keeps it: turning between frames refits nothing (a fit is not a frame's work)."""
    home = _HOMES.get(renderer)
    if home is None:
        home = _HOMES[renderer] = renderer.resolved_view(View())
    return replace(home, rotation=np.asarray(view.rotation) @ home.rotation)


def measure_styles(ctx: moderngl.Context, molecule, styles: Dict[str, object], size,
                   schedule: Schedule, tick: Callable[[str, int], None] = lambda style, left: None
                   ) -> Dict[str, StyleSamples]:
    """Frame times of `molecule` in each style (name -> Style), interleaved per round.

    `tick(style, frames_left)` is called after every frame (for a progress bar).
    A style that fails to build or render is kept with its error and dropped
    from the rounds.
    """
    samples = {name: StyleSamples(name) for name in styles}
    renderers = {}
    try:
        for name, style in styles.items():
            renderer = _build(ctx, molecule, style, size, samples[name])
            if renderer is not None:
                renderers[name] = renderer
        total = schedule.warmup + schedule.frames
        index = 0
        while index < total:
            view = view_for(index, schedule.step_degrees)
            round_ms = 0.0
            for name in list(renderers):
                try:
                    ms = _timed_frame(ctx, renderers[name], view)
                except Exception as error:  # noqa: BLE001 -- an unfinished effect, say
                    samples[name].error = _describe(error)
                    renderers.pop(name).release()
                    continue
                round_ms += ms
                if index >= schedule.warmup:
                    samples[name].frame_ms.append(ms)
                tick(name, (total - index - 1) * len(renderers))
            if index == max(0, schedule.warmup - 1):   # the last warm-up round sets the pace
                total = schedule.warmup + schedule.rounds(round_ms / 1000.0)
            index += 1
    finally:
        for renderer in renderers.values():
            renderer.release()
    return samples


def timed_rounds(ctx: moderngl.Context, renderers: Dict[str, Renderer], frames: int,
                 warmup: int = 3, step_degrees: float = 2.0) -> Dict[str, List[float]]:
    """Wall-clock ms per frame of each renderer (a variant of one scene), interleaved
    round by round on the same views: what bench/fixed_cost.py and frame_floor.py compare."""
    return interleaved(renderers, lambda _label, renderer, view: _timed_frame(ctx, renderer, view),
                       frames, warmup, step_degrees)


def _build(ctx, molecule, style, size, sample) -> Optional[Renderer]:
    try:
        return Renderer(ctx, molecule, style, size=size, profile=False)
    except Exception as error:  # noqa: BLE001
        sample.error = _describe(error)
        return None


def _timed_frame(ctx, renderer: Renderer, view: View) -> float:
    renderer.set_view(framed(renderer, view))
    start = time.perf_counter()
    renderer.render_frame()
    ctx.finish()
    return (time.perf_counter() - start) * 1000.0


def _describe(error: Exception) -> str:
    return f"{type(error).__name__}: {' '.join(str(error).split())}"


def round_ratios(samples: StyleSamples, reference: StyleSamples) -> List[float]:
    """Per-round frame-time ratios style/reference (same view, same moment)."""
    return [a / b for a, b in zip(samples.frame_ms, reference.frame_ms) if b > 0]


def interleaved(renderers: Dict[str, Renderer], frame: Callable[[str, Renderer, View], float],
                frames: int, warmup: int = 1, step_degrees: float = 2.0,
                budget_s: Optional[float] = None, min_frames: int = 1) -> Dict[str, List[float]]:
    """`frame(label, renderer, view)` -> ms for every variant, round by round (A B A B ...)
    on the same views, as measure_styles does for styles: what compares variants (mesh
    and impostor, culling on and off, styles' passes) sees the machine's drift alike.
    With `budget_s` the measured rounds stop at what fits (never fewer than min_frames)."""
    times: Dict[str, List[float]] = {label: [] for label in renderers}
    total, index = warmup + frames, 0
    while index < total:
        view = view_for(index, step_degrees)
        round_ms = 0.0
        for label, renderer in renderers.items():
            ms = frame(label, renderer, framed(renderer, view))   # one framing: no fit per frame
            round_ms += ms
            if index >= warmup:
                times[label].append(ms)
        if index == max(0, warmup - 1) and budget_s is not None:
            total = warmup + Schedule(frames, warmup, step_degrees, budget_s, min_frames).rounds(round_ms / 1000.0)
        index += 1
    return times
