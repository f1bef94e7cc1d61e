"""The moving picture keeps 0.6 of the resolution at least (issue 15: 4HHB moves
at a render scale of at least 0.6, no mosaic): however slow the frames, the
adaptive scale stops there, and the first moving frame starts there."""
from molstyle.window.adaptive import AdaptiveResolution


def test_slow_frames_stop_at_six_tenths_of_the_resolution():
    adaptive = AdaptiveResolution(budget_s=1.0 / 30.0)
    now, scales = 0.0, []
    for _ in range(20):
        adaptive.view_changed(now)
        scale = adaptive.scale_for_frame(now)
        scales.append(scale)
        adaptive.frame_done(scale, 1.0, now)     # one second a frame: far over budget
        now += 0.01
    assert adaptive.scale_for_frame(now) == 0.6
    assert min(scales) == 0.6


def test_the_first_moving_frame_is_drawn_at_the_floor_or_above():
    adaptive = AdaptiveResolution(budget_s=1.0 / 30.0)
    adaptive.view_changed(0.0)
    assert adaptive.scale_for_frame(0.0) >= 0.6


def test_a_need_smaller_than_a_step_still_moves_the_scale():
    # frames that meet the budget at 0.66: each step asks for less than the 0.1 of
    # a step from the floor, damped; the unquantized estimate adds them up
    adaptive = AdaptiveResolution(budget_s=1.0 / 30.0)
    adaptive.view_changed(0.0)
    for _ in range(12):
        scale = adaptive.scale_for_frame(0.0)
        adaptive.frame_done(scale, (1.0 / 30.0) * (scale / 0.66) ** 2, 0.0)
    assert adaptive.scale_for_frame(0.0) == 0.7
