"""The editor panel in the real window under Xvfb: simulated input (xdotool) on a
slider and a combo changes the picture, Ctrl+Z restores it exactly, Ctrl+S saves
a file that validates and renders headless what the window showed, an edit from
outside reloads the panel, and a light handle drags the light."""
import io
import json

import numpy as np
import pytest

from molstyle.cli.main import main as molview
from molstyle.editor import widgets
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from molstyle.window.app import Window
from molstyle.window.styles import StyleSet
from tests.window.files import save
from tests.window.test_window import FORMALDEHYDE, step_until, x_window_id, xdotool

SIZE = (900, 420)   # the panel covers the right 380: the molecule's centre stays in view
SHEET = """{
  "camera": { "bgcolor": [255, 255, 255] },
  "shaders": [
    { "name": "look", "shader": "toon", "properties": { "steps": 4 } },
    { "name": "plain", "shader": "default" }
  ],
  "mapping": { "atom": "look", "connector": "look" },
  "lights": [ { "type": "directional", "position": [0, 0, 10], "movable": true } ]
}
"""


@pytest.fixture
def sheet(tmp_path):
    path = tmp_path / "look.json"
    path.write_text(SHEET)
    return path


def open_editor(xvfb, spec, tmp_path):
    win = Window(FORMALDEHYDE, StyleSet([str(spec)]), size=SIZE, screenshot_dir=tmp_path,
                 out=io.StringIO(), err=io.StringIO())
    win.step()
    xdotool("windowfocus", "--sync", x_window_id(win))
    xdotool("key", "e")
    assert step_until(win, lambda: win.editor is not None and "mapping.atom" in widgets.RECTS), win.err.getvalue()
    return win


@pytest.fixture
def window(xvfb, sheet, tmp_path):
    widgets.RECTS.clear()
    win = open_editor(xvfb, sheet, tmp_path)
    yield win
    win.close()


def scene(win) -> np.ndarray:
    """The molecule as rendered (the panel is drawn over the screen, not into it)."""
    win.draw()
    return win.renderer.read_pixels(win._texture)


def click(win, x, y):
    xdotool("mousemove", "--window", x_window_id(win), int(x), int(y), "click", 1)


def settle(win, steps=10):
    for _ in range(steps):
        win.step(0.01)


def test_a_click_on_a_slider_changes_the_picture_and_ctrl_z_restores_it(window):
    before = scene(window)
    x0, y0, x1, y1 = widgets.RECTS["shaders.look.properties.steps"]
    click(window, x0 + (x1 - x0) * 0.05, (y0 + y1) / 2)   # near the left end: steps 1 or 2
    assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] < 4)
    steps = window.renderer.style.shaders["look"].properties["steps"]
    assert 1 <= steps <= 3
    assert window.styles.current.style is window.renderer.style   # the live-reload path
    assert (scene(window) != before).any()
    xdotool("key", "ctrl+z")
    assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] == 4)
    np.testing.assert_array_equal(scene(window), before)
    xdotool("key", "ctrl+shift+z")
    assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] == steps)


def test_a_combo_picks_the_shader_that_draws_the_atoms(window):
    before = scene(window)
    x0, y0, x1, y1 = widgets.RECTS["mapping.atom"]
    click(window, x0 + 20, (y0 + y1) / 2)
    assert step_until(window, lambda: "mapping.atom=plain" in widgets.RECTS)
    settle(window)
    x0, y0, x1, y1 = widgets.RECTS["mapping.atom=plain"]
    click(window, (x0 + x1) / 2, (y0 + y1) / 2)
    assert step_until(window, lambda: window.renderer.style.mapping.atom == "plain")
    assert (scene(window) != before).any()
    xdotool("key", "ctrl+z")
    assert step_until(window, lambda: window.renderer.style.mapping.atom == "look")
    np.testing.assert_array_equal(scene(window), before)


def test_ctrl_s_saves_the_file_that_renders_what_the_window_showed(window, sheet, gl_ctx, capsys):
    x0, y0, x1, y1 = widgets.RECTS["shaders.look.properties.steps"]
    click(window, x0 + (x1 - x0) * 0.05, (y0 + y1) / 2)
    assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] < 4)
    steps = window.renderer.style.shaders["look"].properties["steps"]
    xdotool("key", "ctrl+s")
    assert step_until(window, lambda: not window.editor.document.modified)
    # only the value that changed moved in the text
    assert sheet.read_text() == SHEET.replace('"steps": 4', f'"steps": {steps}')
    assert molview(["validate", str(sheet)]) == 0
    shown, size = scene(window), window.fb_size
    settle(window)
    assert window.styles.current.error is None
    window.close()
    with gl_ctx:
        # FXAA on, as the window's first frame and `molview render` (issue #13)
        expected = render_array(FORMALDEHYDE, load_style(sheet), size=size, ctx=gl_ctx, antialias=True)
    np.testing.assert_array_equal(shown, expected)


def test_an_edit_from_outside_reloads_the_panel(window, sheet):
    data = json.loads(SHEET)
    data["shaders"][0]["properties"]["steps"] = 7
    save(sheet, json.dumps(data, indent=2))
    assert step_until(window, lambda: window.editor.document.style.shaders["look"].properties["steps"] == 7)
    assert window.renderer.style.shaders["look"].properties["steps"] == 7
    assert "reloaded" in window.editor.status
    save(sheet, "{ broken")
    assert step_until(window, lambda: window.editor.document.error is not None)
    assert window.editor.document.style.shaders["look"].properties["steps"] == 7   # kept, not crashed
    window.draw()


def test_a_value_the_loader_refuses_shows_in_the_panel_and_changes_nothing(window):
    document = window.editor.document
    style = window.renderer.style
    assert not document.set(("mapping", "atom"), "nowhere")
    assert "nowhere" in document.error
    window.editor._sync()
    settle(window)
    assert window.renderer.style == style


def test_dragging_a_light_handle_moves_the_light(window):
    settle(window)
    (index, x, y), = window.editor._handles
    wid = x_window_id(window)
    xdotool("mousemove", "--window", wid, int(x), int(y), "mousedown", 1,
            "mousemove", "--window", wid, int(x) - 60, int(y) - 40, "mouseup", 1)
    assert step_until(window, lambda: window.renderer.style.lights[0].position != (0.0, 0.0, 10.0))
    px, py, pz = window.renderer.style.lights[0].position
    assert px < 0 < py, "dragged left and up"
    assert np.isclose(np.linalg.norm([px, py, pz]), 10.0, atol=0.01), "a directional light keeps its distance"
    assert np.allclose(window.controls.view.rotation, np.eye(3)), "the drag did not turn the molecule"


def test_a_built_in_style_is_saved_as_a_new_file(xvfb, tmp_path):
    widgets.RECTS.clear()
    win = open_editor(xvfb, "education", tmp_path)
    try:
        document = win.editor.document
        assert document.builtin
        xdotool("key", "ctrl+s")
        settle(win)
        assert win.editor.popup == "save as"
        target = tmp_path / "mine.json"
        assert win.editor.save_as(str(target))
        assert molview(["validate", str(target)]) == 0
        assert win.styles.current.spec == str(target)
        assert load_style(target).shaders == win.renderer.style.shaders
    finally:
        win.close()


def test_a_fault_in_the_panel_hides_it_and_the_window_stays_up(window, monkeypatch):
    def broken(groups):
        window.editor.imgui.begin("half a window")   # left open: ImGui must recover
        raise RuntimeError("a bug")
    monkeypatch.setattr(window.editor.sections, "draw", broken)
    window.draw()
    assert not window.editor.visible and "the style editor stopped (RuntimeError: a bug)" in window.err.getvalue()
    monkeypatch.undo()
    xdotool("key", "e")
    assert step_until(window, lambda: window.editor.visible)
    settle(window)
    window.draw()
    assert window.editor.visible


def test_a_property_change_from_the_panel_is_uniforms_only(window):
    from tests.window.glcount import GLObjectCounter
    settle(window)
    before = scene(window)
    x0, y0, x1, y1 = widgets.RECTS["shaders.look.properties.steps"]
    with GLObjectCounter(window.ctx) as counter:
        click(window, x0 + (x1 - x0) * 0.05, (y0 + y1) / 2)
        assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] < 4)
        settle(window)
        changed = scene(window)
    assert (changed != before).any()
    assert set(counter.total) == set(), "a property change made GL objects"


def test_each_style_keeps_its_unsaved_edits_while_another_is_shown(xvfb, sheet, tmp_path):
    other = tmp_path / "other.json"
    other.write_text('{ "camera": { "bgcolor": [20, 40, 80] } }\n')
    win = Window(FORMALDEHYDE, StyleSet([str(sheet), str(other)]), size=SIZE, out=io.StringIO(), err=io.StringIO())
    try:
        win.step()
        win.toggle_editor()
        settle(win)
        win.editor.document.set(("shaders", "look", "properties", "steps"), 2)
        win.editor._sync()
        xdotool("windowfocus", "--sync", x_window_id(win))
        xdotool("key", "Tab")
        assert step_until(win, lambda: win.editor.document is not None and win.editor.document.path == other)
        assert win.renderer.style.camera.bgcolor == (20, 40, 80)
        xdotool("key", "Tab")
        assert step_until(win, lambda: win.editor.document.path == sheet)
        assert win.renderer.style.shaders["look"].properties["steps"] == 2 and win.editor.document.modified
        xdotool("key", "ctrl+z")
        assert step_until(win, lambda: win.renderer.style.shaders["look"].properties["steps"] == 4)
    finally:
        win.close()


def test_a_stylesheet_broken_when_the_panel_opens_shows_why_and_opens_once_fixed(xvfb, sheet, tmp_path):
    win = Window(FORMALDEHYDE, StyleSet([str(sheet)]), size=SIZE, out=io.StringIO(), err=io.StringIO())
    try:
        win.step()
        save(sheet, '{ "mapping": { "atom": "nowhere" } }')
        assert step_until(win, lambda: win.styles.current.error is not None)
        win.toggle_editor()
        settle(win)
        assert win.editor.document is None and "nowhere" in win.editor.load_error
        save(sheet, SHEET.replace('"steps": 4', '"steps": 6'))
        assert step_until(win, lambda: win.editor.document is not None)
        assert win.editor.document.style.shaders["look"].properties["steps"] == 6
        win.editor.document.set(("shaders", "look", "properties", "steps"), 5)
    finally:
        win.close()
    assert "changes to" in win.err.getvalue() and "were not saved" in win.err.getvalue()


def test_every_control_of_every_built_in_style_draws(xvfb, tmp_path, monkeypatch):
    """Every section, node and widget open at once, for each built-in style and a
    shader with the property kinds no built-in one has (an open range, a list of any length)."""
    from molstyle.shading import registry as registry_module
    from molstyle.shading.properties import FloatList, Int
    from molstyle.shading.registry import PostEffect
    from molstyle.style.schema import validator
    from molstyle.style.sources import builtin_names

    class Odd(PostEffect):
        glsl = ()
        count = Int(3, min=0, help="open-ended count")
        stops = FloatList((0.1, 0.5, 0.9), min=0.0, max=1.0, ascending=True, help="any number of stops")
    Odd.name = "oddPost"
    monkeypatch.setitem(registry_module._REGISTRY, "oddPost", Odd)
    validator.cache_clear()
    odd = tmp_path / "odd.json"
    odd.write_text(json.dumps({"extends": "ligand-spotlight", "shaders": [{"name": "o", "shader": "oddPost"}],
                               "representation": {"element_colors": {"C": [80, 80, 80]}, "element_radii": {"O": 1.2}},
                               "lights": [{"type": "point", "position": [0, 0, 12]}]}))
    specs = builtin_names() + [str(odd)]
    win = Window(FORMALDEHYDE, StyleSet(specs), size=SIZE, out=io.StringIO(), err=io.StringIO())
    try:
        win.toggle_editor()
        imgui = win.editor.imgui
        for name in ("collapsing_header", "tree_node", "tree_node_ex"):
            original = getattr(imgui, name)

            def opened(*args, _original=original, **kwargs):
                imgui.set_next_item_open(True)
                return _original(*args, **kwargs)
            monkeypatch.setattr(imgui, name, opened)
        for index, spec in enumerate(specs):
            win.select_style(index)
            settle(win, 4)
            win.draw()
            assert win.editor.visible, win.err.getvalue()
            assert win.editor.document is not None and win.editor.document.error is None, spec
        assert "shaders.o.properties.stops" in widgets.RECTS and "rules.2.select" in widgets.RECTS
    finally:
        win.close()
        validator.cache_clear()


def test_typing_in_a_text_field_goes_to_the_field_not_to_the_window_keys(window):
    x0, y0, x1, y1 = widgets.RECTS["header.Stylesheet"]
    click(window, x0 + 40, (y0 + y1) / 2)
    assert step_until(window, lambda: "header.Stylesheet" in widgets.RECTS and _description_field(window))
    settle(window)
    x0, y0, x1, y1 = _description_field(window)
    click(window, x0 + 10, (y0 + y1) / 2)
    settle(window)
    xdotool("type", "--delay", "30", "quiet sheet")   # q would quit, e would close the panel, s save a screenshot
    xdotool("key", "Return")
    assert step_until(window, lambda: window.editor.document.own.get("description") == "quiet sheet")
    assert not window.should_close and window.editor.visible and window.out.getvalue() == ""
    assert window.renderer.style.description == "quiet sheet"


def _description_field(win):
    return widgets.RECTS.get("description")


def test_a_drag_on_a_slider_moves_the_slider_not_the_molecule(window):
    x0, y0, x1, y1 = widgets.RECTS["shaders.look.properties.steps"]
    wid, y = x_window_id(window), int((y0 + y1) / 2)
    xdotool("mousemove", "--window", wid, int(x0 + (x1 - x0) * 0.1), y, "mousedown", 1)
    settle(window)
    xdotool("mousemove", "--window", wid, int(x0 + (x1 - x0) * 0.6), y)
    settle(window)
    xdotool("mousemove", "--window", wid, int(x0 + (x1 - x0) * 0.5), y, "mouseup", 1)
    assert step_until(window, lambda: window.renderer.style.shaders["look"].properties["steps"] > 10)
    settle(window)
    assert np.allclose(window.controls.view.rotation, np.eye(3)) and window.controls.view.pan == (0.0, 0.0)
    assert len(window.editor.document.undo_stack) == 1, "one drag, one undo step"
