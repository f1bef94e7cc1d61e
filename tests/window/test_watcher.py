"""File watching and live stylesheets, on real files (no window, no GL)."""
import json
import os

import pytest

from molstyle.errors import MolstyleError
from molstyle.style.loader import load_style
from molstyle.window.styles import BROKEN, RELOADED, LiveStyle, StyleSet
from molstyle.window.watcher import FileWatcher
from tests.window.files import save


class FakeClock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now




@pytest.fixture
def file(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("one")
    return path


def test_no_change_is_no_change(file):
    watcher = FileWatcher([file], interval=0.0)
    assert not watcher.poll() and not watcher.poll()


def test_a_save_in_place_of_the_same_size_is_seen(file):
    watcher = FileWatcher([file], interval=0.0)
    save(file, "two")
    assert watcher.poll()
    assert not watcher.poll()


def test_a_save_that_changes_the_size_is_seen_at_once(file):
    watcher = FileWatcher([file], interval=0.0)
    file.write_text("three")
    assert watcher.poll()


def test_a_new_file_renamed_over_the_old_one_is_seen(file, tmp_path):
    watcher = FileWatcher([file], interval=0.0)
    new = tmp_path / "a.txt.tmp"
    new.write_text("one")
    st = os.stat(file)
    os.utime(new, ns=(st.st_atime_ns, st.st_mtime_ns))   # same size, same mtime: only the inode differs
    os.replace(new, file)
    assert watcher.poll()


def test_deletion_and_return_are_both_seen(file):
    watcher = FileWatcher([file], interval=0.0)
    file.unlink()
    assert watcher.poll()
    assert not watcher.poll()
    file.write_text("one")
    assert watcher.poll()


def test_polls_wait_for_the_interval(file):
    clock = FakeClock()
    watcher = FileWatcher([file], interval=0.05, clock=clock)
    file.write_text("changed")
    assert watcher.next_poll_in() == pytest.approx(0.05)
    clock.now += 0.049
    assert not watcher.poll()
    clock.now += 0.001
    assert watcher.next_poll_in() == 0.0 and watcher.poll()
    assert watcher.next_poll_in() == pytest.approx(0.05)


def test_rewatching_keeps_what_was_seen(file, tmp_path):
    other = tmp_path / "b.txt"
    other.write_text("b")
    watcher = FileWatcher([file], interval=0.0)
    file.write_text("changed before the set changes")
    watcher.watch([file, other])
    assert watcher.poll(), "a save made while the watched set changed was lost"
    assert set(watcher.paths) == {file, other}


# -- live stylesheets ----------------------------------------------------------------

def stylesheet(bgcolor=(255, 255, 255), steps=4, extends=None):
    data = {"camera": {"bgcolor": list(bgcolor)},
            "shaders": [{"name": "s", "shader": "toon", "properties": {"steps": steps}}],
            "mapping": {"atom": "s", "connector": "s"}}
    if extends:
        data = {"extends": extends, "camera": {"bgcolor": list(bgcolor)}}
    return json.dumps(data, indent=2)


@pytest.fixture
def sheet(tmp_path):
    path = tmp_path / "look.json"
    path.write_text(stylesheet())
    return path


def test_a_good_save_reloads(sheet):
    live = LiveStyle(str(sheet), interval=0.0)
    assert live.poll() is None
    save(sheet, stylesheet(steps=7))
    assert live.poll() == RELOADED
    assert live.style.shaders["s"].properties["steps"] == 7 and live.error is None


def test_a_broken_save_keeps_the_last_good_style_until_fixed(sheet):
    live = LiveStyle(str(sheet), interval=0.0)
    good = live.style
    save(sheet, stylesheet(steps=7)[:-10])   # cut short: bad JSON
    assert live.poll() == BROKEN
    assert live.style is good
    assert "look.json" in live.error and "\n" not in live.error
    save(sheet, stylesheet(steps=99))        # schema error: a different message
    assert live.poll() == BROKEN and "steps" in live.error
    save(sheet, stylesheet(steps=99) + " ")  # the same error again: nothing new to show
    assert live.poll() is None
    save(sheet, stylesheet(steps=5))
    assert live.poll() == RELOADED and live.error is None
    assert live.style.shaders["s"].properties["steps"] == 5


def test_a_deleted_stylesheet_is_an_error_and_its_return_reloads(sheet):
    live = LiveStyle(str(sheet), interval=0.0)
    sheet.unlink()
    assert live.poll() == BROKEN and live.error
    sheet.write_text(stylesheet(steps=3))
    assert live.poll() == RELOADED and live.style.shaders["s"].properties["steps"] == 3


def test_the_files_a_stylesheet_extends_are_watched(tmp_path):
    parent, child = tmp_path / "parent.json", tmp_path / "child.json"
    parent.write_text(stylesheet(steps=2))
    child.write_text(stylesheet(bgcolor=(0, 0, 0), extends="parent.json"))
    live = LiveStyle(str(child), interval=0.0)
    assert live.style.camera.bgcolor == (0, 0, 0)
    save(parent, stylesheet(steps=6))
    assert live.poll() == RELOADED
    assert live.style.shaders["s"].properties["steps"] == 6 and live.style.camera.bgcolor == (0, 0, 0)


def test_the_watched_set_follows_edits_to_extends(tmp_path):
    first, second, child = (tmp_path / n for n in ("first.json", "second.json", "child.json"))
    first.write_text(stylesheet(steps=2))
    second.write_text(stylesheet(steps=3))
    child.write_text(stylesheet(extends="first.json"))
    live = LiveStyle(str(child), interval=0.0)
    save(child, stylesheet(extends="second.json"))
    assert live.poll() == RELOADED and live.style.shaders["s"].properties["steps"] == 3
    save(first, stylesheet(steps=9))
    assert live.poll() is None, "the old parent is still watched"
    save(second, stylesheet(steps=8))
    assert live.poll() == RELOADED and live.style.shaders["s"].properties["steps"] == 8


def test_a_stylesheet_broken_from_the_start_shows_the_neutral_style_and_its_error(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    live = LiveStyle(str(bad), interval=0.0)
    assert live.style == load_style("default") and not live.loaded and live.name == "bad"
    assert "bad.json" in live.error and "neutral 'default' style" in live.error_line()
    save(bad, stylesheet(steps=3))
    assert live.poll() == RELOADED and live.loaded and live.error is None
    assert live.style.shaders["s"].properties["steps"] == 3 and live.name == "bad"


def test_without_a_neutral_style_or_a_file_the_first_load_is_an_error(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(MolstyleError, match="bad.json"):
        LiveStyle(str(bad), neutral=None)
    with pytest.raises(MolstyleError, match="no such file"):
        LiveStyle(str(tmp_path / "missing.json"))


def test_the_error_line_names_whichever_stylesheet_failed(tmp_path):
    good, bad = tmp_path / "good.json", tmp_path / "bad.json"
    good.write_text(stylesheet(steps=2))
    bad.write_text('{"camera": {"bgcolor": 3}}')
    styles = StyleSet([str(good), str(bad)], interval=0.0)
    line = styles.error_line()
    assert line.startswith("STYLE 2 (bad): STYLE ERROR: ") and "bad.json" in line
    styles.select(1)
    assert styles.error_line().startswith("STYLE ERROR: ") and "bgcolor" in styles.error_line()
    save(bad, stylesheet(steps=4))
    assert styles.poll() == [(1, RELOADED)] and styles.error_line() is None


def test_style_set_selects_and_cycles(tmp_path):
    paths = []
    for i in range(3):
        paths.append(tmp_path / f"s{i}.json")
        paths[-1].write_text(stylesheet(steps=i + 2))
    styles = StyleSet([str(p) for p in paths], interval=0.0)
    assert styles.index == 0 and styles.current.name == "s0"
    assert styles.select(2) and styles.current.name == "s2"
    assert not styles.select(2) and not styles.select(3) and styles.index == 2
    assert styles.cycle() and styles.index == 0
    assert styles.cycle(-1) and styles.index == 2


def test_style_set_reports_which_stylesheet_changed(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(stylesheet())
    b.write_text(stylesheet())
    styles = StyleSet([str(a), str(b)], interval=0.0)
    save(b, "{")
    assert styles.poll() == [(1, BROKEN)]
    save(b, stylesheet(steps=3))
    save(a, stylesheet(steps=5))
    assert styles.poll() == [(0, RELOADED), (1, RELOADED)]
    assert styles.poll() == []
