"""`molview edit STYLESHEET MOLECULE`: the window with the panel open, plain errors."""
import os
import subprocess
import sys
import time

from tests.window.test_window import xdotool

MOLECULE = "molecules/caffeine.xyz"


def molview(*args, env=None, **options):
    return subprocess.run([sys.executable, "-m", "molstyle", *args], capture_output=True, text=True,
                          env={**os.environ, **(env or {})}, timeout=60, **options)


def test_without_a_display_it_says_so_in_one_line(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-m", "molstyle", "edit", "education", MOLECULE],
                            capture_output=True, text=True, env=env, timeout=60)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "no display" in result.stderr


def test_a_stylesheet_that_is_not_there_is_one_line(xvfb, tmp_path):
    result = molview("edit", "educaton", MOLECULE)
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert "did you mean" in result.stderr and "Traceback" not in result.stderr
    result = molview("edit", str(tmp_path / "nowhere" / "new.json"), MOLECULE)
    assert result.returncode == 2 and "no such folder" in result.stderr


def test_it_opens_the_panel_on_a_new_stylesheet_and_quits_with_q(xvfb, tmp_path):
    sheet = tmp_path / "new.json"
    process = subprocess.Popen([sys.executable, "-m", "molstyle", "edit", str(sheet), MOLECULE, "--size", "900x500"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _focus(_window_of(process))
        xdotool("key", "q")
        out, err = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 0, err
    assert sheet.read_text() == "{}\n"


def _focus(window: str) -> None:
    """Focus a window another process maps: under load it may be found a moment before
    it can take the focus, so retry for a while (a window that never can still fails)."""
    deadline = time.monotonic() + 30
    while True:
        try:
            return xdotool("windowfocus", "--sync", window)
        except subprocess.CalledProcessError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.2)


def _window_of(process) -> str:
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--pid", str(process.pid), "--name", "caffeine"],
                               capture_output=True, text=True)
        if found.stdout.strip():
            return found.stdout.split()[0]
        assert process.poll() is None, process.stderr.read()
        time.sleep(0.2)
    raise AssertionError("no molview window appeared")
