"""The real window under Xvfb: it draws the headless renderer's pixels, takes input
(xdotool through the X server, or the callbacks it registered with glfw), switches
and reloads stylesheets live, and says plainly when there is no display."""
import gc
import io
import json
import os
import subprocess
import sys
import time
import tracemalloc
from dataclasses import replace

import numpy as np
import pytest
from PIL import Image

from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.window.app import Window
from molstyle.window.fpsmeter import MARGIN, PAPER
from molstyle.window.styles import StyleSet
from molstyle.window.watcher import POLL_INTERVAL
from tests.scenes import foreground, molecule
from tests.window.files import save
from tests.window.glcount import GLObjectCounter

SIZE = (160, 120)
WHITE, NAVY, AMBER = (255, 255, 255), (20, 40, 80), (250, 200, 0)
# formaldehyde: a few atoms and bonds, drawn in a few milliseconds
FORMALDEHYDE = molecule(["C", "O", "H", "H"], [[0, 0, 0], [1.21, 0, 0], [-0.55, 0.94, 0], [-0.55, -0.94, 0]],
                        [(0, 1), (0, 2), (0, 3)])


def stylesheet(bgcolor=WHITE, shader="toon", post=("edgePost",), steps=4) -> str:
    properties = {"steps": steps} if shader == "toon" else {}
    shaders = [{"name": "look", "shader": shader, "properties": properties}]
    shaders += [{"name": f"post{i}", "shader": name} for i, name in enumerate(post)]
    mapping = {"atom": "look", "connector": "look", "post_effects": [f"post{i}" for i in range(len(post))]}
    return json.dumps({"camera": {"bgcolor": list(bgcolor)}, "shaders": shaders, "mapping": mapping})


@pytest.fixture
def sheets(tmp_path):
    comic, plain = tmp_path / "comic.json", tmp_path / "plain.json"
    comic.write_text(stylesheet())
    plain.write_text(stylesheet(NAVY, "default", ()))
    return comic, plain


def open_window(molecule, specs, tmp_path, **options):
    options = {"size": SIZE, "screenshot_dir": tmp_path, "out": io.StringIO(), "err": io.StringIO(), **options}
    return Window(molecule, StyleSet([str(s) for s in specs]), **options)


@pytest.fixture
def window(xvfb, sheets, tmp_path):
    win = open_window(FORMALDEHYDE, sheets, tmp_path)
    assert win.step(), "the first step draws"
    yield win
    win.close()


def shown(win) -> np.ndarray:
    """What the window's framebuffer holds after drawing the current state."""
    image = win.draw(capture=True)
    mask = foreground(image, win.renderer.style.camera.bgcolor)
    assert mask.any() and not mask.all(), "blank window"
    return image


def background(image) -> tuple:
    return tuple(int(v) for v in image[0, 0])


def drag(win, start, end, button=None):
    """A drag (left button unless told) through the handlers the window registered with glfw."""
    button = win.glfw.MOUSE_BUTTON_LEFT if button is None else button
    on_button = registered(win, win.glfw.set_mouse_button_callback)
    on_move = registered(win, win.glfw.set_cursor_pos_callback)
    on_move(win.handle, *start)
    on_button(win.handle, button, win.glfw.PRESS, 0)
    on_move(win.handle, *end)
    on_button(win.handle, button, win.glfw.RELEASE, 0)


def registered(win, setter):
    """The handler the window registered with glfw for this kind of event."""
    handler = setter(win.handle, None)
    setter(win.handle, handler)
    assert handler is not None
    return handler


def settle(win):
    """Let a resting view finish refining (render/accumulate.py): then an idle
    window draws nothing until something changes."""
    for _ in range(64):
        if not win.refining():
            return
        win.step()
    raise AssertionError("the accumulation never ends")


def press(win, key, mods=0):
    registered(win, win.glfw.set_key_callback)(win.handle, key, 0, win.glfw.PRESS, mods)


def xdotool(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True, capture_output=True, timeout=10)


def x_window_id(win) -> int:
    return win.glfw.get_x11_window(win.handle)


def step_until(win, condition, steps=300):
    for _ in range(steps):
        win.step(0.01)
        if condition():
            return True
    return False


def title(win) -> str:
    win.step()
    return win.glfw.get_window_title(win.handle)


# -- drawing --------------------------------------------------------------------------

def test_the_window_draws_the_molecule(window):
    image = shown(window)
    assert image.shape == (SIZE[1], SIZE[0], 3)
    assert background(image) == WHITE
    assert window.glfw.get_window_title(window.handle).startswith("test \u2014 comic (1/2) \u2014 ")


def test_an_idle_window_draws_nothing_and_wakes_for_the_next_poll(window):
    # a resting view first refines its picture (render/accumulate.py), then sleeps
    from molstyle.render.accumulate import FRAMES
    drawn = [window.step() for _ in range(FRAMES + 5)]
    assert sum(drawn) <= FRAMES and not any(drawn[-5:])
    assert 0.0 < window.wait_time() <= POLL_INTERVAL


def test_the_window_shows_the_pixels_of_the_headless_render(window, gl_ctx):
    image, style, size = shown(window), window.styles.current.style, window.fb_size
    window.close()   # one context current at a time: the window's GLX, then EGL
    with gl_ctx:     # current again, whatever contexts came and went before
        expected = render_array(FORMALDEHYDE, style, size=size, ctx=gl_ctx, antialias=True)
    np.testing.assert_array_equal(image, expected)


def test_after_turning_zooming_and_o_the_pixels_still_match(window, gl_ctx):
    first = shown(window)
    drag(window, (80, 60), (110, 40))
    registered(window, window.glfw.set_scroll_callback)(window.handle, 0, 2)
    press(window, window.glfw.KEY_O)
    image, view, style = shown(window), window.controls.view, window.renderer.style
    assert view.orthographic is True and view.zoom > 1 and not np.allclose(view.rotation, np.eye(3))
    assert (image != first).any()
    window.close()
    with gl_ctx:
        renderer = Renderer(gl_ctx, FORMALDEHYDE, style, size=SIZE, antialias=True)
        renderer.set_view(view)
        expected = renderer.render_image()
        renderer.release()
    np.testing.assert_array_equal(image, expected)


def test_resizing_resizes_the_render_targets(window):
    window.glfw.set_window_size(window.handle, 200, 100)
    assert step_until(window, lambda: window.fb_size == (200, 100))
    image = shown(window)
    assert image.shape == (100, 200, 3) and window.renderer.size == (200, 100)


# -- input ----------------------------------------------------------------------------

def test_a_key_pressed_in_x_switches_style_without_a_restart(window):
    renderer = window.renderer
    xdotool("windowfocus", "--sync", x_window_id(window))
    xdotool("key", "2")
    assert step_until(window, lambda: window.styles.index == 1)
    assert background(shown(window)) == NAVY
    assert window.renderer is renderer
    xdotool("key", "Tab")
    assert step_until(window, lambda: window.styles.index == 0)
    assert background(shown(window)) == WHITE
    assert "comic (1/2)" in title(window)


def test_style_keys_past_the_last_stylesheet_do_nothing(window):
    settle(window)
    press(window, window.glfw.KEY_9)
    assert window.styles.index == 0 and not window.step()
    press(window, window.glfw.KEY_TAB, window.glfw.MOD_SHIFT)
    assert window.styles.index == 1


def test_a_mouse_drag_in_x_turns_the_molecule(window):
    before = shown(window)
    wid = x_window_id(window)
    xdotool("mousemove", "--window", wid, 80, 60, "mousedown", 1, "mousemove", "--window", wid, 120, 60,
            "mouseup", 1)
    assert step_until(window, lambda: not np.allclose(window.controls.view.rotation, np.eye(3)))
    front = window.controls.view.rotation @ [0, 0, 1]
    assert front[0] > 0.1, "a drag to the right turns the front to the right"
    assert (shown(window) != before).any()
    press(window, window.glfw.KEY_R)
    np.testing.assert_array_equal(shown(window), before)


def test_s_saves_a_screenshot_and_prints_its_path(window, tmp_path):
    # the screenshot is the picture alone: no atom label where the pointer was left by an earlier test
    window.pointer.hovered = window.pointer.selected = None
    image = shown(window)
    press(window, window.glfw.KEY_S)
    path = tmp_path / window.out.getvalue().strip()
    assert path.parent == tmp_path and path.name == "test-comic-001.png"
    np.testing.assert_array_equal(np.asarray(Image.open(path).convert("RGB")), image)
    press(window, window.glfw.KEY_S)
    assert (tmp_path / "test-comic-002.png").exists()


def test_f_shows_the_fps_meter_and_draws_continuously(window):
    press(window, window.glfw.KEY_F)
    assert window.step() and window.step()
    corner = (slice(MARGIN, MARGIN + 2), slice(MARGIN, MARGIN + 2))
    assert (shown(window)[corner] == PAPER).all(), "the meter sits in the top-left corner"
    assert title(window).endswith(" fps")
    press(window, window.glfw.KEY_F)
    assert (shown(window)[corner] == WHITE).all()
    settle(window)
    assert not window.step()


def test_h_prints_the_keys_esc_does_not_quit_and_q_does(window):
    press(window, window.glfw.KEY_H)
    assert "rotate" in window.out.getvalue()
    press(window, window.glfw.KEY_ESCAPE)   # closes the help
    press(window, window.glfw.KEY_ESCAPE)   # nothing left to close: a hint, no quit
    assert not window.should_close and "press Q to quit" in window.err.getvalue()
    press(window, window.glfw.KEY_Q)
    assert window.should_close


def test_space_plays_and_the_arrows_step_frames(xvfb, sheets, tmp_path):
    moved = FORMALDEHYDE.frames + np.array([0.0, 0.8, 0.0], np.float32)
    trajectory = replace(FORMALDEHYDE, frames=np.concatenate([FORMALDEHYDE.frames, moved]))
    now = [0.0]
    with open_window(trajectory, sheets, tmp_path, clock=lambda: now[0]) as win:
        first = shown(win)
        press(win, win.glfw.KEY_SPACE)
        assert win.playing and win.step() and win.renderer.frame_index == 1
        assert not win.step(), "the next frame waits for its time"
        now[0] += 1.0 / 15
        assert win.step() and win.renderer.frame_index == 0
        press(win, win.glfw.KEY_RIGHT)
        assert not win.playing and win.renderer.frame_index == 1
        assert (shown(win) != first).any()
        assert "[frame 2/2]" in win.title()
        press(win, win.glfw.KEY_LEFT)
        np.testing.assert_array_equal(shown(win), first)


# -- live reload ----------------------------------------------------------------------

def turn(win):
    drag(win, (60, 60), (90, 70))
    return win.controls.view


def test_a_saved_stylesheet_shows_at_the_first_step_after_the_poll_interval(window, sheets):
    view = turn(window)
    window.step()
    save(sheets[0], stylesheet(AMBER))
    time.sleep(POLL_INTERVAL)
    assert window.step(), "the save is drawn in this step"
    image = window.draw(capture=True)
    assert background(image) == AMBER
    assert window.controls.view is view and window.renderer.view is view, "the view is kept"
    assert "comic.json: reloaded" in window.err.getvalue()


def test_a_broken_save_keeps_the_old_style_and_shows_the_error(window, sheets):
    save(sheets[0], '{"camera": {"bgcolor": [1, 2, 3]},')
    time.sleep(POLL_INTERVAL)
    window.step()
    assert not window.should_close
    assert background(shown(window)) == WHITE
    name = title(window)
    assert "STYLE ERROR" in name and "comic.json" in name
    errors = window.err.getvalue().splitlines()
    assert len(errors) == 1 and "comic.json" in errors[0] and "last good style" in errors[0]
    save(sheets[0], stylesheet(AMBER))
    time.sleep(POLL_INTERVAL)
    window.step()
    assert background(shown(window)) == AMBER
    assert "STYLE ERROR" not in title(window)


def test_a_thousand_reloads_hold_no_gl_objects_or_memory(xvfb, tmp_path):
    sheet = tmp_path / "edited.json"
    versions = [stylesheet(steps=3),                       # new uniforms only
                stylesheet(steps=5),
                stylesheet(post=()),                       # post chain rebuilt
                stylesheet(shader="default"),              # geometry rebuilt too
                '{"camera": ']                             # broken: the last good style stays
    sheet.write_text(versions[-2])
    with open(os.devnull, "w") as quiet, \
            Window(FORMALDEHYDE, StyleSet([str(sheet)], interval=0.0), size=(64, 48), err=quiet) as win:
        live = win.styles.current

        def reload(times):
            for i in range(times):
                version = i % len(versions)
                save(sheet, versions[version])
                assert win.step(), "a good save draws its style, a broken one its error banner"
        with GLObjectCounter(win.ctx) as counter:
            tracemalloc.start()
            reload(20 * len(versions))   # every kind of change, 20 times: caches full, steady state
            gc.collect()
            objects, reloads = counter.live(), live.reloads
            before = tracemalloc.take_snapshot()
            reload(1000)
            gc.collect()
            live_after = counter.live()
            after = tracemalloc.take_snapshot()
            tracemalloc.stop()
        assert live.reloads - reloads == 800 and live.error is not None
        assert live_after == objects, f"GL objects grew over 1,000 reloads: {dict(objects)} -> {dict(live_after)}"
        assert sum(counter.total.values()) > 1000, "the reloads rebuilt nothing: counting saw nothing"
    growth = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    print(f"GL objects live: {dict(objects)}; made and released over the reloads: {dict(counter.total)}; "
          f"Python memory growth: {growth} bytes")
    # Bounded caches (json, jsonschema, numpy) still fill here: about 60 kB, less with every
    # further 1,000. A leaked Style, scene or GL wrapper per reload would be megabytes.
    assert growth < 256_000, f"Python memory grew by {growth} bytes over 1,000 reloads"


# -- no display -----------------------------------------------------------------------

@pytest.mark.parametrize("display", [None, ":65000"])
def test_without_a_display_one_line_and_exit_2(tmp_path, display):
    xyz = tmp_path / "water.xyz"
    xyz.write_text("3\nwater\nO 0 0 0\nH 0.96 0 0\nH -0.24 0.93 0\n")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    if display:
        env["DISPLAY"] = display   # set, but no X server there
    result = subprocess.run([sys.executable, "-m", "molstyle", "--style", "default", str(xyz)],
                            env=env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert result.stdout == "" and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "molview render" in lines[0] and "window" in lines[0]


def test_a_save_rebuilds_only_what_it_changes(xvfb, tmp_path):
    sheet = tmp_path / "edited.json"
    sheet.write_text(stylesheet(steps=3))
    with Window(FORMALDEHYDE, StyleSet([str(sheet)], interval=0.0), size=SIZE, err=io.StringIO()) as win:
        win.step()

        def made_by(text):
            before = win.draw(capture=True)
            with GLObjectCounter(win.ctx) as counter:
                save(sheet, text)
                assert win.step()
            assert (win.draw(capture=True) != before).any(), "the save changed nothing on screen"
            return set(counter.total)

        assert made_by(stylesheet(steps=5)) == set(), "a property change is uniforms only"
        assert "buffer" not in made_by(stylesheet(steps=5, post=())), "a post-list change rebuilt geometry"
        assert "buffer" in made_by(stylesheet(shader="default", post=()))


def test_a_hidpi_framebuffer_drives_the_render_targets(window, monkeypatch):
    # Xvfb has no HiDPI screens: report a framebuffer twice the window's size, as macOS would
    monkeypatch.setattr(window.glfw, "get_framebuffer_size", lambda handle: (2 * SIZE[0], 2 * SIZE[1]))
    registered(window, window.glfw.set_framebuffer_size_callback)(window.handle, 2 * SIZE[0], 2 * SIZE[1])
    assert window.fb_size == (320, 240) and window.pixel_ratio == 2.0
    assert window.renderer.size == (320, 240) and window.renderer.pixel_ratio == 2.0
    assert window.ctx.screen.viewport == (0, 0, 320, 240)
    assert window.renderer.render_image().shape == (240, 320, 3)


def test_a_minimised_window_neither_draws_nor_spins(window, monkeypatch):
    monkeypatch.setattr(window.glfw, "get_framebuffer_size", lambda handle: (0, 0))
    registered(window, window.glfw.set_framebuffer_size_callback)(window.handle, 0, 0)
    assert not window.step() and window.wait_time() > 0.0
    assert window.renderer.size == SIZE, "the targets stay for the window's return"


def test_a_broken_save_shows_its_error_on_screen_until_fixed(window, sheets):
    from molstyle.window.banner import PAPER
    def banner_pixels(image):
        return int((np.abs(image[-12:].astype(int) - PAPER).max(axis=2) < 8).sum())
    assert banner_pixels(shown(window)) == 0
    save(sheets[0], '{"camera": {"bgcolor": [1, 2, 3]},')
    time.sleep(POLL_INTERVAL)
    window.step()
    assert banner_pixels(shown(window)) > 100, "the error strip along the bottom"
    save(sheets[0], stylesheet(AMBER))
    time.sleep(POLL_INTERVAL)
    window.step()
    assert banner_pixels(shown(window)) == 0


def test_the_banner_text_is_drawn():
    from molstyle.window.banner import banner_image
    image = banner_image("STYLE ERROR: comic.json:1:2: bad", 320, 1)
    light = (image.astype(int).min(axis=2) > 180).sum()   # the text, however the font smooths it
    assert image.shape[1] == 320 and light > 50


def test_a_resting_view_refines_to_the_accumulated_mean(window, gl_ctx):
    from molstyle.render.accumulate import FRAMES
    from tests.scenes import sphere_view
    # the picture alone (no atom label where an earlier test left the pointer), at the
    # bounding-sphere framing the silhouettes' share below was set with
    window.pointer.hovered = window.pointer.selected = None
    window.controls.view = sphere_view(FORMALDEHYDE, window.renderer.style, SIZE[0] / SIZE[1])
    window.renderer.set_view(window.controls.view)
    first = shown(window)
    settle(window)
    assert window.accumulation.count == FRAMES
    refined = window.renderer.read_pixels(window._texture)
    # the mean differs from the single frame along the silhouettes only
    changed = np.abs(refined.astype(int) - first.astype(int)).max(axis=2) > 2
    assert 0 < changed.mean() < 0.1
    window.dirty = True            # any change starts the mean again
    window.step()
    assert window.accumulation.count == 1
