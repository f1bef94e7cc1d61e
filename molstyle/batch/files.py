"""Atomic output files: written beside their place under a temporary name, then renamed.

A reader (a browser, a resumed run, a killed run's successor) sees a file
whole or not at all. Temporary files live in DIR/.tmp, on the same file
system as their targets, so the rename is atomic.
"""
import contextlib
import os
import shutil
import tempfile
from pathlib import Path

TMP = ".tmp"


def _file_mode() -> int:
    """What open() would give a new file (mkstemp's own 0600 would hide images from a web server)."""
    umask = os.umask(0o022)
    os.umask(umask)
    return 0o666 & ~umask


def temp_dir(out_dir: Path) -> Path:
    """DIR/.tmp, emptied: what a killed run left there is partial by definition."""
    folder = Path(out_dir) / TMP
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    return folder


def write_bytes(path: Path, data: bytes, tmp: Path) -> None:
    with replacing(path, tmp, "wb") as handle:
        handle.write(data)


@contextlib.contextmanager
def replacing(path: Path, tmp: Path, mode: str = "w"):
    """A handle on a temporary file that becomes `path` when the block ends without error."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    descriptor, name = tempfile.mkstemp(dir=tmp, suffix=path.suffix)
    kwargs = {} if "b" in mode else {"encoding": "utf-8", "newline": ""}
    try:
        with os.fdopen(descriptor, mode, **kwargs) as handle:
            yield handle
        os.chmod(name, _file_mode())
        os.replace(name, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(name)
        raise
