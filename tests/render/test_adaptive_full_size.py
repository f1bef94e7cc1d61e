"""A reduced moving frame only where it pays (issue 15, interaction): a scene whose
full-size frame meets the budget, or costs no more than a reduced one (a scene
bound by vertex work pays the upscale and saves little fill), moves at full size;
one that is over budget and cheaper reduced stays reduced."""
from molstyle.window.adaptive import FIRST_SCALE, AdaptiveResolution

BUDGET = 1.0 / 30.0


def dragged(adaptive, cost, frames=8):
    """The scales of `frames` moving frames, each costing cost(scale) seconds."""
    scales = []
    for _ in range(frames):
        adaptive.view_changed(0.0)
        scale = adaptive.scale_for_frame(0.0)
        adaptive.frame_done(scale, cost(scale), 0.0)
        scales.append(scale)
    return scales


def test_a_scene_whose_full_frame_meets_the_budget_moves_at_full_size():
    adaptive = AdaptiveResolution(budget_s=BUDGET, settle_s=10.0)
    adaptive.frame_done(1.0, 0.8 * BUDGET, 0.0)       # the still frame the window drew first
    assert dragged(adaptive, lambda s: 0.8 * BUDGET) == [1.0] * 8


def test_where_the_reduction_does_not_pay_the_view_moves_at_full_size():
    # over budget at any scale, and the reduced frame dearer than the full one
    cost = lambda s: 0.0317 if s >= 1.0 else 0.0376
    adaptive = AdaptiveResolution(budget_s=0.02, settle_s=10.0)
    adaptive.frame_done(1.0, cost(1.0), 0.0)          # the still frame, over budget
    scales = dragged(adaptive, cost)
    assert scales[0] == FIRST_SCALE                   # tried reduced: nothing known of it yet
    assert scales[1:] == [1.0] * 7                    # measured dearer: back to full size


def test_a_fill_bound_scene_over_budget_stays_reduced():
    cost = lambda s: 0.010 + 0.080 * s ** 2           # 90 ms at full size, 39 ms at 0.6
    adaptive = AdaptiveResolution(budget_s=0.05, settle_s=10.0)
    adaptive.frame_done(1.0, cost(1.0), 0.0)
    scales = dragged(adaptive, cost, frames=20)
    assert max(scales) < 1.0 and abs(scales[-1] - 0.71) <= 0.1


def test_a_full_size_frame_that_turned_slow_sends_the_drag_back_to_reduced():
    adaptive = AdaptiveResolution(budget_s=BUDGET, settle_s=10.0)
    adaptive.frame_done(1.0, 0.5 * BUDGET, 0.0)       # a cheap still frame
    cost = lambda s: 3.0 * BUDGET * s ** 2            # moving frames are dear (shadow maps)
    scales = dragged(adaptive, cost)
    assert scales[0] == 1.0 and scales[1] < 1.0 and scales[-1] < 1.0
