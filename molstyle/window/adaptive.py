"""Adaptive resolution: fewer pixels while the view moves, one full frame when it rests.

On a CPU renderer a frame's cost is mostly fill (pixels times shading, and every
post effect is a full-screen pass), so while the user drags the window renders
at a reduced internal size (Renderer.set_render_scale; present() upscales) chosen
to hold a frame-time budget, and once the view has been still for `settle`
seconds it draws one frame at full quality. Pure Python, given a clock, so the
policy is unit-tested without a window.

The scale follows the measured frame time: cost ~ fixed + fill * scale^2, so the
next scale is the last times sqrt(budget / time) (damped, in steps of 1/10 so the
G-buffer is not reallocated every frame for a tiny change). A reduced frame is
drawn only where it pays: where the last full-size frame met the budget, or was
no dearer than a reduced one (a scene bound by vertex work, where the upscale
costs more than the pixels save), the view moves at full size.
"""
import math
from typing import Optional

BUDGET_S = 1.0 / 30.0        # interactive frame budget (issue 15: 30 FPS while moving)
SETTLE_S = 0.25              # still this long: the full-quality frame
# Not below 0.6 (issue 15: the moving picture at a scale of at least 0.6 on 4HHB,
# 0.5 on 9BHH; one floor for both): below it the picture turns to a mosaic, and a
# frame's fixed cost (vertex work, shadow maps, the full-size present) is most of
# it anyway: 4HHB `default` drew in 44 ms at 0.25 and 45 ms at 0.05 (llvmpipe, one
# run). Where the machine cannot hold the budget at 0.6 the frames are slower,
# not coarser.
MIN_SCALE, MAX_SCALE = 0.6, 1.0
FIRST_SCALE = MIN_SCALE      # the first moving frame, before anything is measured
STEP = 0.1
# a full-size frame this close to a reduced one's time (or cheaper) is drawn
# instead: the reduction does not pay for its upscale
REDUCTION_PAYS = 0.95


def quantize(scale: float) -> float:
    return min(MAX_SCALE, max(MIN_SCALE, round(round(scale / STEP) * STEP, 6)))


class AdaptiveResolution:
    def __init__(self, budget_s: float = BUDGET_S, settle_s: float = SETTLE_S, enabled: bool = True):
        self.budget_s, self.settle_s, self.enabled = budget_s, settle_s, enabled
        self.interactive_scale = FIRST_SCALE
        self._estimate = FIRST_SCALE             # the scale the budget asks for, before quantizing
        self._moved_at: Optional[float] = None   # last view change not yet drawn at full quality
        self.last_scale = 1.0                    # what the last frame was drawn at
        self._full_s: Optional[float] = None     # the last full-size frame's time
        self._reduced_s: Optional[float] = None  # the last reduced frame's time

    def view_changed(self, now: float) -> None:
        self._moved_at = now

    def moving(self, now: float) -> bool:
        return self._moved_at is not None and now - self._moved_at < self.settle_s

    def scale_for_frame(self, now: float) -> float:
        """The render scale for a frame drawn now."""
        if not self.enabled or not self.moving(now) or self._full_size_pays():
            return 1.0
        return self.interactive_scale

    def _full_size_pays(self) -> bool:
        if self._full_s is None:
            return False
        return self._full_s <= self.budget_s or (
            self._reduced_s is not None and self._full_s <= REDUCTION_PAYS * self._reduced_s)

    def frame_done(self, scale: float, seconds: float, now: float) -> None:
        """Learn from a frame: a moving frame sets the next moving frame's scale."""
        self.last_scale = scale
        if scale >= 1.0:
            self._full_s = seconds
            if not self.moving(now):
                self._moved_at = None    # the full-quality frame is on screen
            return
        self._reduced_s = seconds
        wanted = scale * math.sqrt(self.budget_s / max(seconds, 1e-4))
        # damped: halfway in the log, so one slow frame (a hiccup) does not halve it;
        # the estimate is kept unquantized, so a need smaller than a step still adds up
        estimate = math.sqrt(self._estimate * wanted)
        self._estimate = min(MAX_SCALE, max(MIN_SCALE, estimate))
        self.interactive_scale = quantize(self._estimate)

    def full_frame_due(self, now: float) -> bool:
        """The view has come to rest after frames drawn at a reduced scale."""
        return self.last_scale < 1.0 and not self.moving(now)

    def wait_s(self, now: float) -> Optional[float]:
        """Seconds until the full-quality frame is due (None: none pending)."""
        if self.last_scale >= 1.0 or self._moved_at is None:
            return None
        return max(0.0, self._moved_at + self.settle_s - now)
