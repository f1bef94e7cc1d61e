"""What every reader shares: file bytes to text, one-line errors, checks on the result."""
import codecs
import gzip
import io
import os
import re
import stat
import zlib
from pathlib import Path

import numpy as np

from molstyle.errors import MolstyleError
from molstyle.molecule import elements

GZIP_MAGIC = b"\x1f\x8b"
# The most a molecule file may hold: read raw, and once gunzipped. Larger files
# are refused before they fill memory (a gzip bomb stops at the cap).
MAX_FILE_BYTES = 512 << 20
MAX_TEXT_BYTES = 512 << 20
# The most atoms (per frame) a file may hold: several times the largest PDB entries.
MAX_ATOMS = 4_000_000
# Beyond this many ångström a coordinate is corrupt data, not a molecule (and the
# bond grid's cell keys stay far from int64 overflow).
MAX_COORDINATE = 1.0e5
# Counts in a file (atoms, bonds) longer than this are refused before int() sees
# them: no real count needs 10 digits, and int() refuses more than 4300.
MAX_COUNT_DIGITS = 9
_LINE_END = re.compile(r"\r\n|\r|\n")
_BOMS = ((codecs.BOM_UTF8, "utf-8-sig"), (codecs.BOM_UTF16_LE, "utf-16"), (codecs.BOM_UTF16_BE, "utf-16"))
_CHUNK = 1 << 20


def fail(source: str, message: str, line: int = None, column: int = None) -> MolstyleError:
    """The error for bad input at `source` (and `line`, `column`, counted from 1)."""
    where = f"{source}: line {line}" if line else source
    if line and column:
        where += f", column {column}"
    return MolstyleError(f"{where}: {message}")


def quoted(text, most: int = 80) -> str:
    """Text from a file as a message quotes it: a plain str's repr (never a numpy repr), cut short."""
    text = " ".join(map(str, text)) if isinstance(text, (list, tuple)) else str(text).strip()
    return repr(text if len(text) <= most else text[:most] + "...")


def count(text: str, source: str, what: str, line: int = None) -> int:
    """A non-negative count written in a file ('24'); anything else is one clear error."""
    text = text.strip()
    if not text.isdecimal():
        raise fail(source, f"expected the number of {what}, found {quoted(text, 40)}", line)
    digits = text.lstrip("0") or "0"   # int() refuses 4300 digits, leading zeros too
    if len(digits) > MAX_COUNT_DIGITS:
        raise fail(source, f"{what}: {text[:20]}... ({len(text)} digits) is too large", line)
    return int(digits)


def read_text(path: Path) -> str:
    """The file's text: gunzipped if it is gzip data, checked to be UTF-8 (or UTF-16) text."""
    source = str(path)
    raw = _read_bytes(path, source)
    if raw.startswith(GZIP_MAGIC):
        raw = _gunzip(raw, source)
    if not raw.strip():
        raise fail(source, "the file is empty")
    return _decode(raw, source)


def _read_bytes(path: Path, source: str) -> bytes:
    """At most MAX_FILE_BYTES of a regular file; a FIFO or device is refused, never waited on."""
    try:
        # O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer.
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise fail(source, "no such file") from None
    except IsADirectoryError:
        raise fail(source, "is a directory, not a molecule file") from None
    except OSError as error:
        raise fail(source, f"cannot read the file ({error.strerror or error})") from None
    mode = os.fstat(descriptor).st_mode
    if not stat.S_ISREG(mode):
        os.close(descriptor)
        if stat.S_ISDIR(mode):
            raise fail(source, "is a directory, not a molecule file")
        raise fail(source, f"is {_KINDS.get(stat.S_IFMT(mode), 'not a regular file')}, "
                           "not a molecule file")
    with open(descriptor, "rb") as stream:
        size = os.fstat(stream.fileno()).st_size
        try:
            raw = None if size > MAX_FILE_BYTES else _read_at_most(stream, MAX_FILE_BYTES, size)
        except OSError as error:
            raise fail(source, f"cannot read the file ({error.strerror or error})") from None
    if raw is None:
        raise fail(source, f"larger than {MAX_FILE_BYTES >> 20} MiB, the most a molecule file may be")
    return raw


def _read_at_most(stream, most: int, expected: int = 0) -> bytes:
    """All of `stream`, or None when it holds more than `most` bytes. Read in pieces:
    read(most + 1) would reserve the whole cap up front. `expected` sizes the first piece."""
    chunks, size = [], 0
    piece = min(max(expected + 1, _CHUNK), most + 1)
    while size <= most:
        chunk = stream.read(min(piece, most + 1 - size))
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        size += len(chunk)
        piece = _CHUNK
    return None


_KINDS = {stat.S_IFIFO: "a FIFO (named pipe)", stat.S_IFCHR: "a character device",
          stat.S_IFBLK: "a block device", stat.S_IFSOCK: "a socket"}


def _gunzip(raw: bytes, source: str) -> bytes:
    """The gunzipped data, streamed: decompression stops at MAX_TEXT_BYTES."""
    try:
        with gzip.GzipFile(fileobj=io.BytesIO(raw)) as stream:
            text = _read_at_most(stream, MAX_TEXT_BYTES)
    except (OSError, EOFError, zlib.error) as error:
        raise fail(source, f"corrupt gzip data ({error})") from None
    if text is None:
        raise fail(source, f"holds more than {MAX_TEXT_BYTES >> 20} MiB once gunzipped, "
                           "the most a molecule file may be")
    return text


def _decode(raw: bytes, source: str) -> str:
    """UTF-8 text; UTF-16 too, found by its byte-order mark or by NULs in every other byte."""
    encoding = next((name for bom, name in _BOMS if raw.startswith(bom)), None) or _bomless_utf16(raw)
    if encoding and encoding != "utf-8-sig":
        try:
            text = raw.decode(encoding)
        except UnicodeDecodeError as error:
            raise fail(source, f"not valid UTF-16 text ({error.reason} at byte {error.start})") from None
        if "\0" in text:
            raise fail(source, "binary data, not a molecule text file", text.count("\n", 0, text.index("\0")) + 1)
        return text
    if b"\0" in raw:
        raise fail(source, "binary data, not a molecule text file",
                   raw.count(b"\n", 0, raw.index(b"\0")) + 1)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw.count(b"\n", 0, error.start) + 1
        raise fail(source, f"not UTF-8 text (byte 0x{raw[error.start]:02x})", line) from None


def _bomless_utf16(raw: bytes):
    """'utf-16-le' / 'utf-16-be' when the start is ASCII text with a NUL in every other byte."""
    head = raw[:4096 - 4096 % 2]
    if len(head) < 4 or b"\0" not in head:
        return None
    for name, text, zeros in (("utf-16-le", head[0::2], head[1::2]), ("utf-16-be", head[1::2], head[0::2])):
        if not zeros.strip(b"\0") and b"\0" not in text and text.isascii():
            return name
    return None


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
        raise fail(source, f"unknown element {quoted(symbols[atom])}", line)
    return numbers[inverse.reshape(-1)]


def _number(text: str) -> int:
    if text.isdecimal():
        number = int(text) if len(text) <= MAX_COUNT_DIGITS else 0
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
