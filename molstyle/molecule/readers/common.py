"""What every reader shares: file bytes to text, one-line errors, checks on the result."""
import gzip
import re
import zlib
from pathlib import Path

import numpy as np

from molstyle.errors import MolstyleError
from molstyle.molecule import elements

GZIP_MAGIC = b"\x1f\x8b"
# Beyond this many ångström a coordinate is corrupt data, not a molecule (and the
# bond grid's cell keys stay far from int64 overflow).
MAX_COORDINATE = 1.0e5
_LINE_END = re.compile(r"\r\n|\r|\n")


def fail(source: str, message: str, line: int = None) -> MolstyleError:
    """The error for bad input at `source` (and `line`, counted from 1)."""
    where = f"{source}: line {line}" if line else source
    return MolstyleError(f"{where}: {message}")


def read_text(path: Path) -> str:
    """The file's text: gunzipped if it is gzip data, checked to be UTF-8 text."""
    source = str(path)
    if path.is_dir():
        raise fail(source, "is a directory, not a molecule file")
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise fail(source, "no such file") from None
    except OSError as error:
        raise fail(source, f"cannot read the file ({error.strerror or error})") from None
    if raw.startswith(GZIP_MAGIC):
        raw = _gunzip(raw, source)
    if not raw.strip():
        raise fail(source, "the file is empty")
    if b"\0" in raw:
        raise fail(source, "binary data, not a molecule text file",
                   raw.count(b"\n", 0, raw.index(b"\0")) + 1)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw.count(b"\n", 0, error.start) + 1
        raise fail(source, f"not UTF-8 text (byte 0x{raw[error.start]:02x})", line) from None


def _gunzip(raw: bytes, source: str) -> bytes:
    try:
        return gzip.decompress(raw)
    except (OSError, EOFError, zlib.error) as error:
        raise fail(source, f"corrupt gzip data ({error})") from None


def split_lines(text: str) -> list:
    """Lines as an editor counts them: str.splitlines() would also split at \\x1c, \\x85..."""
    lines = _LINE_END.split(text)
    return lines[:-1] if lines and lines[-1] == "" else lines


def atomic_numbers(symbols, source: str, lines=None) -> np.ndarray:
    """(N,) int16 atomic numbers of symbols ('C', 'FE', or '6'); unknown ones are an error.

    `lines` (N,) gives each atom's line number for the message, where there is one.
    """
    symbols = np.asarray(symbols, dtype=str)
    unique, first, inverse = np.unique(symbols, return_index=True, return_inverse=True)
    numbers = np.array([_number(s) for s in unique], dtype=np.int16)
    unknown = np.flatnonzero(numbers == 0)
    if len(unknown):
        atom = int(min(first[unknown]))
        line = None if lines is None else int(lines[atom])
        raise fail(source, f"unknown element {str(symbols[atom])!r}", line)
    return numbers[inverse.reshape(-1)]


def _number(text: str) -> int:
    if text.isdecimal():
        number = int(text)
        return number if 0 < number <= elements.MAX_NUMBER else 0
    return elements.atomic_number(text)


def check_positions(positions: np.ndarray, source: str, lines=None) -> None:
    """Coordinates must be finite and of a sane size; `lines` (N,) names an atom's line."""
    bad = ~np.isfinite(positions) | (np.abs(positions) > MAX_COORDINATE)
    if bad.any():
        atom = int(np.argwhere(bad.reshape(-1, positions.shape[-1]).any(axis=1))[0, 0])
        line = None if lines is None else int(lines[atom])
        value = positions.reshape(-1, positions.shape[-1])[atom].tolist()
        where = "" if line else f"atom {atom % positions.shape[-2] + 1}: "
        raise fail(source, f"{where}impossible coordinate {value} "
                           f"(|x| must be under {MAX_COORDINATE:g} Å)", line)
