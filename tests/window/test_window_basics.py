"""The window basics under Xvfb: picking with the real mouse (xdotool), the on-screen
help, fullscreen, Esc and Q, the title, and starting from a broken stylesheet."""
import io
import json
from dataclasses import replace

import numpy as np
import pytest

from molstyle.window.app import Window
from molstyle.window.banner import PAPER as BANNER_PAPER
from molstyle.window.overlay import HELP_PAPER, LABEL_PAPER
from molstyle.window.styles import StyleSet
from tests.scenes import molecule
from tests.window.conftest import SCREEN
from tests.window.test_window import step_until, xdotool

SIZE = (200, 150)
# three atoms well apart, with PDB-style names so the label has every part
ATOMS = replace(molecule(["C", "O", "N"], [[0, 0, 0], [2.6, 0.9, 0], [-2.4, -1.2, 0.5]], [(0, 1)]),
                atom_names=np.array(["CA", "OG", "N"]), residue_names=np.array(["SER", "SER", "GLY"]),
                residue_numbers=np.array([12, 12, 13]), chains=np.array(["A", "A", "B"]))


def sheet(path, bgcolor=(255, 255, 255)):
    path.write_text(json.dumps({"camera": {"bgcolor": list(bgcolor)},
                                "shaders": [{"name": "s", "shader": "default"}],
                                "mapping": {"atom": "s", "connector": "s"}}))
    return path


@pytest.fixture
def window(xvfb, tmp_path):
    with Window(ATOMS, StyleSet([str(sheet(tmp_path / "plain.json"))]), size=SIZE, out=io.StringIO(),
                err=io.StringIO(), screenshot_dir=tmp_path) as win:
        win.step()
        yield win


def projected(win, index):
    """Where atom `index` shows in the window (window units, y down)."""
    cam = win.renderer.camera()
    clip = cam.projection @ cam.view @ np.append(win.molecule.positions(0)[index], 1.0)
    ndc = clip[:2] / clip[3]
    width, height = win.glfw.get_window_size(win.handle)
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def mouse_to(win, index, *then):
    x, y = projected(win, index)
    xdotool("mousemove", "--window", win.glfw.get_x11_window(win.handle), round(x), round(y), *then)


def count(image, color) -> int:
    return int((image == np.array(color, np.uint8)).all(axis=2).sum())


def label_shown(win) -> int:
    """Pixels of the label box in the window's top-right quarter."""
    image = win.draw(capture=True)
    return count(image[: image.shape[0] // 2, image.shape[1] // 2:], LABEL_PAPER)


# -- picking --------------------------------------------------------------------------

def test_hovering_an_atom_shows_its_label(window):
    assert label_shown(window) == 0
    mouse_to(window, 1)
    assert step_until(window, lambda: window.pointer.hovered == 1), "the oxygen is under the pointer"
    assert label_shown(window) > 200
    assert window.texts.label._key[0] == ("O OG SER12 chain A atom 2",)
    mouse_to(window, 2)
    assert step_until(window, lambda: window.pointer.hovered == 2)
    assert window.texts.label._key[0] == ("N GLY13 chain B atom 3",)
    xdotool("mousemove", "--window", window.glfw.get_x11_window(window.handle), 3, SIZE[1] - 3)
    assert step_until(window, lambda: window.pointer.hovered is None)
    assert label_shown(window) == 0, "empty space: no label"


def test_clicking_an_atom_prints_it(window):
    mouse_to(window, 2, "click", 1)
    assert step_until(window, lambda: "atom:" in window.out.getvalue())
    line = window.out.getvalue().strip()
    assert line == "atom: N GLY13 chain B atom 3 at (-2.400, -1.200, 0.500)"
    assert window.pointer.selected == 2


def test_double_clicking_an_atom_centres_the_view_on_it(window):
    # zoom 1.1: under the tight framing (api) the oxygen stays inside the window, away from the centre
    window.controls.view = replace(window.controls.view, zoom=1.1)
    window._set_view()
    window.step()
    before = projected(window, 1)
    mouse_to(window, 1, "click", "--repeat", 2, "--delay", 80, 1)
    assert step_until(window, lambda: window.controls.view.pan != (0.0, 0.0))
    x, y = projected(window, 1)
    width, height = window.glfw.get_window_size(window.handle)
    assert abs(before[0] - width / 2) > 20, "the oxygen started away from the centre"
    assert (x, y) == (pytest.approx(width / 2, abs=1e-6), pytest.approx(height / 2, abs=1e-6))
    window.pointer.hovered = window.pointer.selected = None   # no label over the picture
    image = window.draw(capture=True)
    red, green, blue = image[height // 2, width // 2].astype(int)
    assert red > 150 and green < 100 and blue < 100, "the oxygen's red is at the centre"
    assert window.controls.view.zoom == 1.1


def test_a_hidden_atom_is_not_picked(xvfb, tmp_path):
    path = tmp_path / "hide.json"
    path.write_text(json.dumps({"shaders": [{"name": "s", "shader": "default"}],
                                "mapping": {"atom": "s", "connector": "s"},
                                "rules": [{"select": {"element": ["O"]}, "visible": False}]}))
    with Window(ATOMS, StyleSet([str(path)]), size=SIZE, out=io.StringIO(), err=io.StringIO()) as win:
        win.step()
        assert win.atom_at(projected(win, 1)) is None
        assert win.atom_at(projected(win, 2)) == 2


# -- keys -----------------------------------------------------------------------------

def press(win, key, mods=0):
    win.on_key(win.handle, key, 0, win.glfw.PRESS, mods)


def test_h_shows_the_keys_over_the_picture_and_esc_closes_them(window):
    assert count(window.draw(capture=True), HELP_PAPER) == 0
    xdotool("windowfocus", "--sync", window.glfw.get_x11_window(window.handle))
    xdotool("key", "h")
    assert step_until(window, lambda: window.show_help)
    image = window.draw(capture=True)
    assert count(image, HELP_PAPER) > image.shape[0] * image.shape[1] // 4, "a box over the picture"
    assert "rotate" in window.out.getvalue()
    press(window, window.glfw.KEY_ESCAPE)
    assert not window.show_help and not window.should_close
    assert count(window.draw(capture=True), HELP_PAPER) == 0


def test_f11_fills_the_screen_and_esc_brings_the_window_back(window):
    screen = tuple(int(v) for v in SCREEN.split("x")[:2])
    press(window, window.glfw.KEY_F11)
    assert step_until(window, lambda: window.fb_size == screen)
    assert window.renderer.size == screen and window.draw(capture=True).shape[:2] == screen[::-1]
    press(window, window.glfw.KEY_ESCAPE)
    assert step_until(window, lambda: window.fb_size == SIZE)
    assert not window.should_close
    press(window, window.glfw.KEY_F11)
    assert step_until(window, lambda: window.fb_size == screen)
    press(window, window.glfw.KEY_F11)
    assert step_until(window, lambda: window.fb_size == SIZE)


def test_the_title_shows_the_projection_and_the_frame(xvfb, tmp_path):
    moved = replace(ATOMS, frames=np.concatenate([ATOMS.frames, ATOMS.frames + 0.5]))
    with Window(moved, StyleSet([str(sheet(tmp_path / "plain.json"))]), size=SIZE, out=io.StringIO(),
                err=io.StringIO()) as win:
        win.step()
        assert win.glfw.get_window_title(win.handle).startswith(
            "test [frame 1/2] \u2014 plain \u2014 perspective \u2014 ")
        press(win, win.glfw.KEY_O)
        press(win, win.glfw.KEY_RIGHT)
        win.step()
        assert win.glfw.get_window_title(win.handle).startswith(
            "test [frame 2/2] \u2014 plain \u2014 orthographic \u2014 ")


# -- a broken stylesheet at the start -------------------------------------------------

def banner_pixels(image) -> int:
    return count(image[-40:], BANNER_PAPER)


def test_a_broken_stylesheet_opens_with_a_neutral_style_and_its_error(xvfb, tmp_path):
    broken = tmp_path / "half.json"
    broken.write_text('{"camera": {"bgcolor": [10, 20, 30]},\n  "shaders": [')
    with Window(ATOMS, StyleSet([str(broken)]), size=SIZE, out=io.StringIO(), err=io.StringIO()) as win:
        win.step()
        image = win.draw(capture=True)
        assert tuple(image[0, 0]) == (255, 255, 255), "the neutral default style's background"
        assert banner_pixels(image) > 500
        assert "half.json" in win.styles.error_line() and "neutral" in win.styles.error_line()
        assert "STYLE ERROR" in win.glfw.get_window_title(win.handle)
        sheet(broken, (10, 20, 30))   # the edit completes: the live reload takes it
        assert step_until(win, lambda: win.styles.current.error is None)
        image = win.draw(capture=True)
        assert tuple(image[0, 0]) == (10, 20, 30) and banner_pixels(image) == 0


def test_the_error_strip_shows_for_whichever_style_failed(xvfb, tmp_path):
    good, bad = sheet(tmp_path / "good.json"), tmp_path / "bad.json"
    bad.write_text("{")
    with Window(ATOMS, StyleSet([str(good), str(bad)]), size=SIZE, out=io.StringIO(),
                err=io.StringIO()) as win:
        win.step()
        assert win.styles.index == 0 and banner_pixels(win.draw(capture=True)) > 500
        assert win.styles.error_line().startswith("STYLE 2 (bad): ")
        press(win, win.glfw.KEY_2)
        assert win.styles.index == 1 and banner_pixels(win.draw(capture=True)) > 500


def test_molview_with_a_half_written_stylesheet_opens_the_window(xvfb, tmp_path):
    """The command line: the error is printed, and the window opens instead of exit 2."""
    import os
    import subprocess
    import sys
    import time
    broken = tmp_path / "half.json"
    broken.write_text('{"shaders": [')
    process = subprocess.Popen([sys.executable, "-m", "molstyle", "--style", str(broken), "--size", "64x48",
                                "water"], stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True,
                               env={**os.environ, "DISPLAY": xvfb}, cwd=tmp_path)
    try:
        first = process.stderr.readline()
        assert first.startswith("molview: error: ") and "half.json" in first
        assert "showing a neutral style until it loads" in first
        time.sleep(1.0)
        assert process.poll() is None, "the window stays open for live editing"
    finally:
        process.terminate()
        process.wait(timeout=10)
