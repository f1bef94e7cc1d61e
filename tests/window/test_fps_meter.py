"""The FPS meter counts real renders: a window at rest that presents its finished
frame again under the meter does not report those copies as frames per second,
and once nothing has rendered for a while it shows the last render's time."""
from molstyle.window.fpsmeter import FpsCounter, fps_text
from tests.window.test_window import FORMALDEHYDE, open_window, press, settle, sheets, title  # noqa: F401 (fixture)

RENDER_S = 0.05     # each render takes 50 ms on the window's clock; presenting takes none


def slow_renders(win, now):
    render = win.renderer.render_frame

    def timed():
        now[0] += RENDER_S
        return render()
    win.renderer.render_frame = timed


def test_frames_presented_again_are_not_counted(xvfb, sheets, tmp_path):
    now = [0.0]
    with open_window(FORMALDEHYDE, sheets, tmp_path, clock=lambda: now[0]) as win:
        slow_renders(win, now)
        press(win, win.glfw.KEY_F)
        settle(win)                      # the accumulation is done: no more renders
        for _ in range(30):
            assert win.step(), "the meter keeps the window drawing"
        assert round(win.fps.fps) == 20, "renders of 50 ms: 20 per second, not the copies' rate"
        assert win.overlay._text == fps_text(20.0) and title(win).split(" \u2014 ")[-1] == "20 fps"
        now[0] += 2.0                    # nothing rendered for two seconds
        win.step()
        assert win.overlay._text == "   50 ms"
        assert title(win).split(" \u2014 ")[-1] == "at rest (50 ms a frame)"


def test_the_counter_reports_at_rest_after_its_span():
    counter = FpsCounter(span=1.0)
    counter.frame(0.0, 0.02)
    assert not counter.resting(0.5) and counter.resting(1.5)
    assert round(counter.last_ms) == 20 and fps_text(None, 20.0) == "   20 ms"
