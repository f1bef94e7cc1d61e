"""Molecule libraries one record at a time: an SDF is streamed from its file handle.

A 10^6-record SDF is never loaded whole: `iter_records` (a path, gunzipped on
the fly) or `read_records` (an open binary stream) reads lines and yields each
record's text, which the SDF reader's own text parser turns into a Molecule
(`parse_record`). A record that is not UTF-8 comes
out as a Record with an `error`, so one bad record never stops a library.
Errors name the library file and its line, not the line inside the record.
"""
import gzip
import re
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO, Iterator, Optional

from molstyle.errors import MolstyleError
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers import READERS, detect_format, sdf
from molstyle.molecule.readers.common import GZIP_MAGIC, fail

SDF_SUFFIXES = (".sdf", ".sd", ".mol")
_END = b"$$$$"
_BLOCK = 1 << 20


@dataclass(frozen=True)
class Record:
    """One molecule's text in a library: its number (from 1) and first line in the file."""
    number: int
    line: int
    text: str
    error: Optional[str] = None   # the record could not even be decoded

    @property
    def title(self) -> str:
        """The molfile's first line (the molecule's name, where the file gives one)."""
        return self.text.split("\n", 1)[0].strip()


def is_sdf(path) -> bool:
    name = str(path).lower()
    name = name[:-3] if name.endswith(".gz") else name
    return name.endswith(SDF_SUFFIXES)


def open_binary(path) -> BinaryIO:
    """The file's bytes as a stream, gunzipped where it is gzip data."""
    path = Path(path)
    if path.is_dir():
        raise fail(str(path), "is a directory, not a molecule file")
    try:
        handle = open(path, "rb")
    except FileNotFoundError:
        raise fail(str(path), "no such file") from None
    except OSError as error:
        raise fail(str(path), f"cannot read the file ({error.strerror or error})") from None
    if handle.peek(2)[:2] == GZIP_MAGIC:
        return gzip.GzipFile(fileobj=handle, mode="rb")
    return handle


def iter_records(path) -> Iterator[Record]:
    """Every record of an SDF (or a single MOL file), in order, without reading the file whole."""
    with open_binary(path) as handle:
        yield from read_records(handle, str(path))


def read_records(handle: BinaryIO, source: str) -> Iterator[Record]:
    """The records of an open binary stream (a file, a pipe, a socket), one at a time."""
    lines, first, number, bad = [], 1, 0, None
    try:
        for k, raw in enumerate(handle, start=1):
            line, bad = _decode(raw, k, source, bad)
            if line.strip() == "$$$$":
                if any(l.strip() for l in lines):
                    number += 1
                    yield _record(number, first, lines, bad)
                lines, first, bad = [], k + 1, None
            else:
                lines.append(line)
    except (OSError, EOFError) as error:   # a truncated or corrupt .gz
        raise fail(source, f"cannot read the file ({error})") from None
    if any(l.strip() for l in lines):
        yield _record(number + 1, first, lines, bad)


def _decode(raw: bytes, k: int, source: str, bad: Optional[str]):
    try:
        text = raw.decode("utf-8-sig" if k == 1 else "utf-8")
    except UnicodeDecodeError as error:
        return "", bad or f"{source}: line {k}: not UTF-8 text (byte 0x{raw[error.start]:02x})"
    return text.rstrip("\r\n"), bad


def _record(number, first, lines, bad) -> Record:
    return Record(number, first, "\n".join(lines) + "\n", bad)


def count_records(path) -> int:
    """How many records `iter_records` will yield (a fast pass for a progress bar's total)."""
    ends, content, carry = 0, False, b""
    with open_binary(path) as handle:
        while True:
            block = handle.read(_BLOCK)
            if not block:
                break
            lines = (carry + block).split(b"\n")
            carry = lines.pop()
            for line in lines:
                stripped = line.strip()
                if stripped == _END:
                    ends += content
                    content = False
                elif stripped:
                    content = True
    return ends + (content or bool(carry.strip() and carry.strip() != _END))


def parse_record(record: Record, source: str) -> Molecule:
    """The molecule in one SDF record; a bad one raises one line naming the file's line."""
    if record.error:
        raise MolstyleError(record.error)
    label = f"{source} record {record.number}"
    try:
        molecule = sdf.read(record.text, label, "first")
    except MolstyleError as error:
        raise MolstyleError(_in_file(str(error), label, source, record)) from None
    molecule.source = source
    return molecule


def _in_file(message: str, label: str, source: str, record: Record) -> str:
    """'lib.sdf record 3: line 4: ...' -> 'lib.sdf: line 27: record 3: ...'."""
    match = re.match(re.escape(label) + r": line (\d+): (.*)", message)
    if match:
        line = record.line + int(match.group(1)) - 1
        return f"{source}: line {line}: record {record.number}: {match.group(2)}"
    rest = message[len(label) + 2:] if message.startswith(label + ": ") else message
    return f"{source}: line {record.line}: record {record.number}: {rest}"


def parse_text(text: str, filename: str, source: str) -> Molecule:
    """A whole molecule file's text (any supported format), its first frame only."""
    kind = detect_format(filename, text)
    if kind is None:
        raise fail(source, "unknown molecule format (expected XYZ, PDB, mmCIF/CIF or SDF/MOL)")
    molecule = READERS[kind](text, source, "first")
    molecule.source = source
    return molecule
