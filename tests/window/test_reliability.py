"""The real window (Xvfb) under saves and screenshots that go wrong: it reports,
keeps its last good style and keeps running; a screenshot never lands outside
its folder nor leaves a broken file."""
import errno
import json
import os
import shutil
import time

import numpy as np
import pytest
from PIL import Image

from molstyle.window.watcher import POLL_INTERVAL
from tests.window.files import save
from tests.window.test_window import AMBER, FORMALDEHYDE, NAVY, WHITE, background, open_window, press, shown, \
    stylesheet, title


def saved_and_stepped(win, path, text):
    save(path, text)
    time.sleep(POLL_INTERVAL)
    win.step()
    assert not win.should_close


@pytest.fixture
def family(xvfb, tmp_path):
    """A window on child.json, which extends parent.json (navy, the default shader)."""
    parent, child = tmp_path / "parent.json", tmp_path / "child.json"
    parent.write_text(stylesheet(NAVY, "default", ()))
    child.write_text(json.dumps({"extends": "parent.json"}))
    win = open_window(FORMALDEHYDE, [child], tmp_path)
    win.step()
    assert background(shown(win)) == NAVY
    yield win, parent, child
    win.close()


# -- extends that does not resolve (point 15) --------------------------------------------------

@pytest.mark.parametrize("value, words", [("parnet.json", 'no file "parnet.json"'),
                                          ("eduction", 'did you mean "education"'),
                                          ("/etc/passwd.json", "absolute path"),
                                          ("../x.json", "leads outside")])
def test_a_save_whose_extends_does_not_resolve_keeps_the_last_good_style(family, value, words):
    win, parent, child = family
    saved_and_stepped(win, child, json.dumps({"extends": value}))
    assert words in win.styles.current.error
    assert background(shown(win)) == NAVY
    assert "STYLE ERROR" in title(win) and words in win.err.getvalue()
    saved_and_stepped(win, child, json.dumps({"extends": "parent.json", "camera": {"bgcolor": list(AMBER)}}))
    assert win.styles.current.error is None and background(shown(win)) == AMBER


def test_a_deleted_parent_keeps_the_last_good_style_until_it_returns(family):
    win, parent, child = family
    parent.unlink()
    time.sleep(POLL_INTERVAL)
    win.step()
    assert 'no file "parent.json"' in win.styles.current.error and background(shown(win)) == NAVY
    saved_and_stepped(win, parent, stylesheet(AMBER, "default", ()))   # back: the child is not touched
    assert win.styles.current.error is None and background(shown(win)) == AMBER


def test_an_editor_that_renames_the_parent_away_while_saving(family):
    win, parent, child = family
    backup = parent.with_name("parent.json~")
    os.rename(parent, backup)   # vim: the old file becomes the backup ...
    time.sleep(POLL_INTERVAL)
    win.step()
    assert win.styles.current.error and not win.should_close
    saved_and_stepped(win, parent, stylesheet(WHITE, "default", ()))   # ... then the new text is written
    backup.unlink()
    assert win.styles.current.error is None and background(shown(win)) == WHITE


# -- text that is not UTF-8 (point 17) -----------------------------------------------------------

def test_a_lone_surrogate_in_a_saved_value_shows_escaped(family):
    win, parent, child = family
    saved_and_stepped(win, child, '{"extends": "parent.json", "lights": [{"shadow": "\\ud800"}]}')
    assert "\\ud800" in win.styles.current.error
    name = title(win)
    assert "STYLE ERROR" in name and "\\ud800" in name
    assert background(shown(win)) == NAVY   # the error strip drew too


def test_a_stylesheet_whose_name_is_not_utf8(xvfb, tmp_path):
    sheet = tmp_path / os.fsdecode(b"style\xff.json")
    sheet.write_text(stylesheet(NAVY, "default", ()))
    win = open_window(FORMALDEHYDE, [sheet], tmp_path)
    try:
        win.step()
        assert "style\\udcff" in title(win)
        saved_and_stepped(win, sheet, '{"camera": ')
        assert "STYLE ERROR" in title(win) and "style\\udcff" in win.styles.current.error
        press(win, win.glfw.KEY_S)
        shot = win.out.getvalue().strip()
        # naming.py (#17): the odd character becomes "-" in the file name, so the path prints as it is
        assert shot.endswith("-style-001.png") and os.path.isfile(shot)
    finally:
        win.close()


# -- screenshots (points 6, 14, 18) ---------------------------------------------------------------

@pytest.fixture
def plain(xvfb, tmp_path):
    sheet = tmp_path / "plain.json"
    sheet.write_text(stylesheet(NAVY, "default", ()))
    shots = tmp_path / "shots"
    shots.mkdir()
    win = open_window(FORMALDEHYDE, [sheet], tmp_path, screenshot_dir=shots)
    win.step()
    yield win, shots
    win.close()


def test_a_planted_dangling_link_is_never_followed(plain, tmp_path):
    win, shots = plain
    target = tmp_path / "elsewhere" / "owned.png"
    target.parent.mkdir()
    (shots / "test-plain-001.png").symlink_to(target)
    press(win, win.glfw.KEY_S)
    assert not target.exists()
    assert win.out.getvalue().strip() == str(shots / "test-plain-002.png")
    assert (shots / "test-plain-001.png").is_symlink() and not (shots / "test-plain-002.png").is_symlink()


def test_a_screenshot_that_cannot_be_encoded_leaves_no_file(plain, monkeypatch):
    win, shots = plain

    def encode(image, handle, filename):
        handle.write(b"\x89PNG partial")
        raise OSError(errno.ENOSPC, "No space left on device")
    Image.init()
    monkeypatch.setitem(Image.SAVE, "PNG", encode)
    press(win, win.glfw.KEY_S)
    assert list(shots.iterdir()) == [], "no empty or partial file"
    assert "screenshot not saved" in win.err.getvalue() and "No space left on device" in win.err.getvalue()
    assert not win.should_close and win.step(0.0) is not None
    monkeypatch.undo()
    press(win, win.glfw.KEY_S)
    assert [p.name for p in shots.iterdir()] == ["test-plain-001.png"]


def test_a_deleted_screenshot_folder_is_reported_and_the_window_goes_on(plain):
    win, shots = plain
    shutil.rmtree(shots)
    press(win, win.glfw.KEY_S)
    assert "screenshot not saved" in win.err.getvalue() and not win.should_close
    image = shown(win)
    shots.mkdir()
    press(win, win.glfw.KEY_S)
    saved = shots / "test-plain-001.png"
    np.testing.assert_array_equal(np.asarray(Image.open(saved).convert("RGB")), image)
