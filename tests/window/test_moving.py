"""While the view moves the window tells the renderer (Frame.interacting: the
effects' moving variants) and draws no FXAA on the reduced frames (the upscale
anti-aliases their silhouettes); the frame when the view rests is full quality."""
import time

from tests.window.test_window import drag, sheets, window  # noqa: F401 (fixtures)


def test_a_drag_draws_interacting_frames_then_a_still_full_one(window):  # noqa: F811
    drawn = []
    render_frame = window.renderer.render_frame

    def recording():
        color = render_frame()
        frame = window.renderer.last_frame
        drawn.append((frame.interacting, window.renderer.antialias, frame.render_scale))
        return color
    window.renderer.render_frame = recording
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
