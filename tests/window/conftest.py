"""A real X server for the window tests: Xvfb, started once per session.

Xvfb picks a free display number itself (-displayfd), so parallel runs do not
collide. A missing Xvfb is a failure, not a skip: the window is tested for real.
"""
import os
import select
import shutil
import subprocess

import pytest

SCREEN = "1280x1024x24"
START_TIMEOUT = 20.0   # seconds


def _start_xvfb():
    executable = shutil.which("Xvfb")
    if executable is None:
        pytest.fail("Xvfb is not installed (Debian: apt-get install xvfb); the window tests need it")
    read_end, write_end = os.pipe()
    process = subprocess.Popen([executable, "-displayfd", str(write_end), "-screen", "0", SCREEN,
                                "-nolisten", "tcp", "-noreset"],
                               pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(write_end)
    number = _read_line(read_end)
    if not number:
        process.kill()
        error = process.stderr.read().decode(errors="replace")[-500:]
        pytest.fail(f"Xvfb did not start within {START_TIMEOUT:.0f} s: {error}")
    # the pipe stays open while the server runs: Xvfb exits if a write to it fails
    return process, f":{number}", read_end


def _read_line(fd) -> str:
    """The display number Xvfb writes once it accepts connections (maybe in pieces)."""
    data = b""
    while not data.endswith(b"\n"):
        ready, _, _ = select.select([fd], [], [], START_TIMEOUT)
        chunk = os.read(fd, 64) if ready else b""
        if not chunk:
            break
        data += chunk
    return data.decode().strip()


@pytest.fixture(scope="session")
def xvfb():
    """The display name; DISPLAY points at it (and WAYLAND_DISPLAY is unset) for the session."""
    process, display, pipe = _start_xvfb()
    saved = {name: os.environ.get(name) for name in ("DISPLAY", "WAYLAND_DISPLAY")}
    os.environ["DISPLAY"] = display
    os.environ.pop("WAYLAND_DISPLAY", None)
    yield display
    for name, value in saved.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value
    process.terminate()
    try:
        process.wait(timeout=5)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
    os.close(pipe)
