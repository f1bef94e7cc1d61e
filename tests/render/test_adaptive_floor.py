"""The moving picture keeps half the resolution at least (issue 15: no mosaic):
however slow the frames, the adaptive scale stops at 0.5."""
from molstyle.window.adaptive import AdaptiveResolution


def test_slow_frames_stop_at_half_the_resolution():
    adaptive = AdaptiveResolution(budget_s=1.0 / 30.0)
    now = 0.0
    for _ in range(20):
        adaptive.view_changed(now)
        scale = adaptive.scale_for_frame(now)
        adaptive.frame_done(scale, 1.0, now)     # one second a frame: far over budget
        now += 0.01
    assert adaptive.scale_for_frame(now) == 0.5
