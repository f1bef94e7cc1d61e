"""Writing output files so that nothing already on disk is lost or reached through a link.

Every file is written to a temporary file in its own folder and only then put in
place: a full disk or a failing encoder leaves the old file as it was. `replace`
renames over the old name (a link there is replaced, never written through);
`create_new` publishes with a hard link, which fails on any existing name, a
dangling symlink included, so a new file never lands outside its folder.
"""
import errno
import os
import secrets
import shutil
from pathlib import Path
from typing import BinaryIO, Callable, Iterable, Optional

from molstyle.errors import MolstyleError

Writer = Callable[[BinaryIO], None]
_NEW = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)


def _temporary(path: Path, write: Writer) -> Path:
    """A hidden temporary file beside `path` holding what `write` wrote (synced to disk)."""
    for _ in range(100):
        temp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
        try:
            fd = os.open(temp, _NEW, 0o666)   # the umask applies, as for any new file
        except FileExistsError:
            continue
        try:
            with os.fdopen(fd, "wb") as handle:
                write(handle)
                handle.flush()
                os.fsync(handle.fileno())
        except BaseException:
            _remove(temp)
            raise
        return temp
    raise FileExistsError(errno.EEXIST, "no free temporary name", str(path.parent))


def _remove(path: Path) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def replace(path, write: Writer) -> None:
    """Write `path` whole or not at all (OSError; the old file stays)."""
    path = Path(path)
    temp = _temporary(path, write)
    try:
        os.replace(temp, path)
    except BaseException:
        _remove(temp)
        raise


def create_new(path, write: Writer) -> None:
    """Write a new file at `path`; FileExistsError if the name is taken in any way."""
    path = Path(path)
    temp = _temporary(path, write)
    try:
        try:
            os.link(temp, path, follow_symlinks=False)
        except OSError as error:
            if error.errno in (errno.EEXIST, errno.ENOENT, errno.ENOSPC, errno.EACCES, errno.EROFS):
                raise
            _copy_new(temp, path)   # a file system without hard links: exclusive, if not atomic
    finally:
        _remove(temp)


def _copy_new(source: Path, path: Path) -> None:
    fd = os.open(path, _NEW, 0o666)
    try:
        with os.fdopen(fd, "wb") as out, open(source, "rb") as data:
            shutil.copyfileobj(data, out)
    except BaseException:
        _remove(path)
        raise


def create_numbered(folder, stem: str, suffix: str, write: Writer, limit: int = 100000) -> Path:
    """The first free `stem-001.suffix`, `stem-002.suffix`, ... in folder, written new."""
    for n in range(1, limit):
        path = Path(folder) / f"{stem}-{n:03d}{suffix}"
        if os.path.lexists(path):
            continue
        try:
            create_new(path, write)
            return path
        except FileExistsError:
            continue   # taken since the check: the next number
    raise FileExistsError(errno.EEXIST, f"no free name for {stem}-NNN{suffix}", str(folder))


def replace_text(path, text: str) -> None:
    replace(path, lambda handle: handle.write(text.encode("utf-8")))


def reason(error: OSError) -> str:
    return error.strerror or str(error)


def check_folder(folder, what: str, make: bool = True) -> Path:
    """A folder that exists (made if `make`) and takes new files, or a MolstyleError saying why not."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise MolstyleError(f"{what}: not a folder")
    try:
        if make:
            folder.mkdir(parents=True, exist_ok=True)
        elif not folder.is_dir():
            raise MolstyleError(f"{what}: folder {folder} does not exist")
        _remove(_temporary(folder / "write-test", lambda handle: None))
    except OSError as error:
        raise MolstyleError(f"{what}: cannot write files in {folder} ({reason(error)})") from None
    return folder


def same_file(a, b) -> bool:
    """True when both paths name one existing file (links, hard links and `..` included)."""
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return False


def refuse_inputs(outputs: Iterable, inputs: Iterable, what: Optional[str] = None) -> None:
    """MolstyleError if an output would overwrite one of the inputs."""
    inputs = [i for i in inputs if i is not None]
    for output in outputs:
        for given in inputs:
            if same_file(output, given):
                raise MolstyleError(f"{what or output}: this is the input file {given}; "
                                    "writing there would overwrite it (choose another output)")
