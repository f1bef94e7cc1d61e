"""While the view moves the window tells the renderer (Frame.interacting: the
effects' moving variants) and draws no FXAA on the reduced frames (the upscale
anti-aliases their silhouettes); the frame when the view rests is full quality."""
import time

from tests.window.test_window import drag, sheets, window  # noqa: F401 (fixtures)


def recorded(window):
    """(interacting, FXAA, render scale) of every frame the window draws from now on."""
    drawn = []
    render_frame = window.renderer.render_frame

    def recording():
        color = render_frame()
        frame = window.renderer.last_frame
        drawn.append((frame.interacting, window.renderer.antialias, frame.render_scale))
        return color
    window.renderer.render_frame = recording
    return drawn


def test_a_drag_draws_interacting_frames_then_a_still_full_one(window):  # noqa: F811
    drawn = recorded(window)
    window.adaptive.budget_s = 1e-9   # no full-size frame meets it: the drag draws reduced
    window.step()
    drag(window, (60, 60), (90, 60))
    window.step()
    moving = len(drawn) - 1
    assert drawn[moving][0] is True and drawn[moving][2] < 1.0, drawn     # reduced, interacting
    assert drawn[moving][1] is False, "no FXAA on a reduced frame"
    time.sleep(window.adaptive.settle_s + 0.05)
    window.step()
    # at rest: full quality, still, FXAA (the refinement's jittered frames follow)
    assert drawn[moving + 1] == (False, True, 1.0), drawn


def test_a_scene_drawn_within_the_budget_moves_at_full_size(window):  # noqa: F811
    # a budget every full frame meets (a fast machine's 1/30 s): reducing would only add the upscale
    drawn = recorded(window)
    window.adaptive.budget_s = 10.0
    window.step()
    assert drawn and drawn[-1][2] == 1.0
    drag(window, (60, 60), (90, 60))
    window.step()
    assert drawn[-1] == (False, True, 1.0), drawn
