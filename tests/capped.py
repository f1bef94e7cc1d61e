"""Running an attack in its own process: a wall-clock timeout and, where GL is not
involved, a memory cap, so a regression fails the test instead of the machine."""
import os
import resource
import subprocess
import sys

from tests.conftest import REPO

GiB = 1 << 30


def run(args, timeout: float, memory: int = 0, **options) -> subprocess.CompletedProcess:
    """`python args...` (or `python -c CODE` with args=["-c", CODE]) from the repository root.

    memory: address-space cap in bytes (0: none; EGL maps far more than it uses)."""
    def cap():
        if memory:
            resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    env = {**os.environ, "PYTHONPATH": str(REPO), **options.pop("env", {})}
    options.setdefault("stdout", subprocess.PIPE)
    return subprocess.run([sys.executable, *args], cwd=options.pop("cwd", REPO), stderr=subprocess.PIPE,
                          timeout=timeout, preexec_fn=cap, env=env, **options)


def molview(*args, timeout: float = 120, memory: int = 0, **options) -> subprocess.CompletedProcess:
    return run(["-m", "molstyle", *map(str, args)], timeout, memory, **options)


def one_clean_line(result: subprocess.CompletedProcess) -> str:
    """The stderr of a refused command: one line, no traceback, exit status 2."""
    err = result.stderr.decode("utf-8", "replace") if isinstance(result.stderr, bytes) else result.stderr
    assert result.returncode == 2, err
    assert "Traceback" not in err and err.count("\n") == 1, err
    return err
