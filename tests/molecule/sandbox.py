"""Run `molview info` on a file in a child process with a wall-clock timeout and a memory cap.

An attack that regresses (a hang, a quadratic parse, a reader that eats memory)
then fails its test -- the child is killed at the timeout, or gets MemoryError
at the cap -- instead of hanging CI or swapping the machine.
"""
import os
import resource
import subprocess
import sys
from pathlib import Path

MEMORY_CAP = 2 << 30   # bytes of address space for the child (numpy and gemmi alone need ~0.5 GiB)
REPOSITORY = Path(__file__).resolve().parents[2]


def _limits(memory: int):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def molview_info(path, timeout: float, memory: int = MEMORY_CAP, setup: str = ""):
    """CompletedProcess of `molview info --json PATH` (stdout, stderr as text).

    `setup` is Python run first in the child (to lower a limit constant, say).
    Raises subprocess.TimeoutExpired (after killing the child) when it runs past `timeout`.
    """
    code = (f"import sys\n{setup}\nfrom molstyle.cli.main import main\n"
            f"sys.exit(main(['info', '--json', sys.argv[1]]))")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    return subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True, text=True,
                          timeout=timeout, preexec_fn=_limits(memory), cwd=REPOSITORY, env=env)


def assert_one_line_error(result, path, words: str):
    """Exit status 2, nothing on stdout, one line on stderr naming the file, holding `words`."""
    assert "Traceback" not in result.stderr, result.stderr[-2000:]
    assert result.returncode == 2 and result.stdout == "", result.stderr[-2000:]
    assert result.stderr.count("\n") == 1, result.stderr[-2000:]
    assert result.stderr.startswith(f"molview: error: {path}: "), result.stderr
    assert words in result.stderr, result.stderr
