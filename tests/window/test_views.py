"""The window's views under Xvfb: V saves a view that `molview render --view-file`
redraws pixel for pixel, shift+S saves a still, the framing holds while turning,
and frames are counted from 1 in the title, the view file and --frame."""
import io
import json
import shlex

import numpy as np
import pytest
from PIL import Image

from molstyle.cli.main import main
from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.window.app import Window
from molstyle.window.styles import StyleSet
from tests.conftest import REPO
from tests.window.test_window import drag, press, registered, shown, stylesheet

SIZE = (160, 120)
CAFFEINE = REPO / "molecules" / "caffeine.xyz"
TRAJECTORY = REPO / "molecules" / "water_trajectory.xyz.gz"


@pytest.fixture
def comic(tmp_path):
    path = tmp_path / "comic.json"
    path.write_text(stylesheet())
    return path


def open_window(path, sheet, tmp_path, **options):
    options = {"size": SIZE, "screenshot_dir": tmp_path, "out": io.StringIO(), "err": io.StringIO(), **options}
    return Window(read_molecule(path), StyleSet([str(sheet)]), **options)


def pan(win, start, end):
    drag(win, start, end, button=win.glfw.MOUSE_BUTTON_RIGHT)


def test_v_saves_a_view_that_render_redraws_exactly(xvfb, comic, tmp_path, gl_ctx, monkeypatch):
    win = open_window(CAFFEINE, comic, tmp_path)
    try:
        first = shown(win)
        drag(win, (80, 60), (115, 35))                                   # turn
        registered(win, win.glfw.set_scroll_callback)(win.handle, 0, 3)  # zoom in
        pan(win, (80, 60), (62, 70))                                     # pan
        image = shown(win)
        press(win, win.glfw.KEY_V)
        lines = win.out.getvalue().splitlines()
    finally:
        win.close()
    assert (image != first).any()
    path, command = tmp_path / lines[-2], lines[-1]
    assert path.name == "caffeine-comic-001.view.json" and path.exists()
    saved = json.loads(path.read_text())
    assert saved["zoom"] > 1.3 and saved["pan"][0] < 0 and saved["frame"] == 1
    assert saved["size"] == list(SIZE) and saved["projection"] == "perspective"
    assert not np.allclose(saved["rotation"], np.eye(3)) and len(saved["center"]) == 3
    words = shlex.split(command)
    assert words[:3] == ["molview", "render", str(CAFFEINE)] and "--view-file" in words
    monkeypatch.chdir(tmp_path)
    with gl_ctx:
        assert main(words[1:]) == 0
    output = tmp_path / words[words.index("-o") + 1]
    np.testing.assert_array_equal(np.asarray(Image.open(output).convert("RGB")), image)


def test_the_framing_holds_while_turning(xvfb, comic, tmp_path):
    win = open_window(CAFFEINE, comic, tmp_path)
    try:
        extent, center = win.controls.view.extent, win.controls.view.center
        assert extent is not None and center is not None   # fitted once, when the window opened
        drag(win, (80, 60), (140, 20))
        camera = win.renderer.camera()
        assert win.controls.view.extent == extent and camera.resolved.extent == extent
        press(win, win.glfw.KEY_R)
        assert win.controls.view.center == center
    finally:
        win.close()


def test_shift_s_saves_a_still_at_the_chosen_size(xvfb, comic, tmp_path, gl_ctx):
    win = open_window(CAFFEINE, comic, tmp_path)
    win.still_size, win.still_supersample = (96, 72), 2
    try:
        drag(win, (80, 60), (100, 40))
        view, style = win.controls.view, win.renderer.style
        before = shown(win)
        press(win, win.glfw.KEY_S, win.glfw.MOD_SHIFT)
        err, out = win.err.getvalue(), win.out.getvalue().strip()
        assert win.step(), "the window draws again after the still"
        np.testing.assert_array_equal(shown(win), before)   # and the same picture
    finally:
        win.close()
    assert "rendering a 96x72 still (supersample 2: 192x144 pixels)" in err and "still saved in" in err
    still = np.asarray(Image.open(tmp_path / out).convert("RGB"))
    assert still.shape == (72, 96, 3)
    with gl_ctx:
        # FXAA on: the still is what the printed `molview render` line makes (issue #13)
        expected = render_array(read_molecule(CAFFEINE), style, size=(96, 72), view=view, supersample=2,
                                ctx=gl_ctx, antialias=True)
    np.testing.assert_array_equal(still, expected)


def test_frames_count_from_1_in_the_title_the_view_and_render(xvfb, comic, tmp_path, gl_ctx, capsys):
    molecule = read_molecule(TRAJECTORY)
    n = molecule.n_frames
    win = open_window(TRAJECTORY, comic, tmp_path, frame=1)   # the second frame, index 1
    try:
        win.step()
        assert f"[frame 2/{n}]" in win.glfw.get_window_title(win.handle)
        image = shown(win)
        press(win, win.glfw.KEY_V)
        path = tmp_path / win.out.getvalue().splitlines()[-2]
    finally:
        win.close()
    assert json.loads(path.read_text())["frame"] == 2
    with gl_ctx:
        out = tmp_path / "second.png"
        assert main(["render", str(TRAJECTORY), "--style", str(comic), "--view-file", str(path), "-o", str(out)]) == 0
        np.testing.assert_array_equal(np.asarray(Image.open(out).convert("RGB")), image)
        assert main(["render", str(TRAJECTORY), "--frame", str(n + 1), "-o", str(out)]) == 2
    assert f"--frame {n + 1}: {TRAJECTORY} has frames 1 to {n} (counted from 1)" in capsys.readouterr().err


def test_the_key_list_names_v_and_shift_s():
    from molstyle.window.controls import key_help
    text = key_help()
    assert "shift + S" in text and "poster still" in text and "V " in text and ".view.json" in text


def test_a_still_is_twice_the_window_by_default(xvfb, comic, tmp_path):
    win = open_window(CAFFEINE, comic, tmp_path)
    try:
        press(win, win.glfw.KEY_S, win.glfw.MOD_SHIFT)
        path = tmp_path / win.out.getvalue().strip()
    finally:
        win.close()
    assert path.name == "caffeine-comic-001.png"
    assert Image.open(path).size == (2 * SIZE[0], 2 * SIZE[1])
    assert "supersample 2: 640x480 pixels" in win.err.getvalue()
