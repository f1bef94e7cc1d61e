"""bench/scaling.py with a style that does not load: one line naming it, exit 2, no traceback."""
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_an_unknown_style_is_one_line_and_exit_2():
    done = subprocess.run([sys.executable, str(REPO / "bench" / "scaling.py"), "--atoms", "1000",
                           "--geometry", "impostor", "--style", "no-such-style", "--frames", "1"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "no-such-style" in lines[0] and "Traceback" not in done.stderr
