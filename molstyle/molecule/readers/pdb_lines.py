"""Checks on a PDB file's own ATOM/HETATM lines, before gemmi reads them.

gemmi reads a coordinate field as far as it looks like a number ('17.0x7' is
17.0, 'abc.de' and a blank field 0.0), and guesses a missing element from the
first letters of the name alone (SOD becomes sulphur). So the coordinate
columns are checked strictly here, and blank element columns are filled in with
names.guess_element before gemmi sees the text. Both work on the text's bytes
(gemmi's columns are bytes too) as numpy arrays; only the rare odd field goes
through float(), and only a bad file goes line by line to name the place.
"""
import re

import numpy as np

from molstyle.molecule.readers.common import fail, quoted
from molstyle.molecule.readers.names import guess_element

_RECORDS = (b"ATOM  ", b"HETATM")
_FIRST_COLUMN = 31   # of x; y and z follow at 39 and 47, 8 columns each
_LAST_COLUMN = 54
_ELEMENT_COLUMN = 77  # and 78
_AXES = "xyz"
_EXAMPLES = 6        # guesses named in the warning
_SPACE = ord(" ")
# Byte masks for the coordinate check, 8 bytes at a time.
_HIGH, _LOW7 = np.uint64(0x8080808080808080), np.uint64(0x7F7F7F7F7F7F7F7F)
_BYTE, _ONE = np.uint64(8), np.uint64(1)
_REPEAT = [np.uint64(0x0101010101010101 * c) for c in range(128)]
_NUMBER = re.compile(r" *[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)? *")
_NO_ELEMENT = re.compile(r"^(?:ATOM  |HETATM)(?![^\r\n]{70}[^\r\n ]|[^\r\n]{71}[^\r\n ])[^\r\n]*", re.M)


class AtomLines:
    """Where the ATOM/HETATM lines are in the text's UTF-8 bytes: start and length of each.

    Files whose lines all have one width (wwPDB pads to 80) are a 2-D byte array
    as they stand, so nothing is searched or gathered line by line.
    """

    def __init__(self, text: str):
        self.text = text
        self.data = np.frombuffer(text.encode("utf-8", "surrogateescape"), np.uint8)
        self.width = _line_width(self.data)
        if self.width:
            starts = np.arange(0, len(self.data), self.width)
            ends = np.minimum(starts + self.width - 1, len(self.data))
        else:
            ends = np.flatnonzero(self.data == ord("\n"))
            starts = np.concatenate([[0], ends + 1])
            ends = np.append(ends, len(self.data))
        keep = np.flatnonzero(starts + 6 <= ends)
        atom = np.zeros(len(starts), bool)
        for record in _RECORDS:   # byte by byte, on ever fewer candidates
            candidate = keep[self.data[starts[keep]] == record[0]]
            for k in range(1, 6):
                candidate = candidate[self.data[starts[candidate] + k] == record[k]]
            atom[candidate] = True
        self.index = np.flatnonzero(atom)   # line numbers from 0
        self.starts, ends = starts[atom], ends[atom]
        carriage = self.data[np.maximum(ends - 1, 0)] == ord("\r")
        self.lengths = ends - self.starts - carriage

    def column(self, number: int, fill: int = _SPACE) -> np.ndarray:
        """(N,) bytes of column `number` (from 1) of every atom line, `fill` past a line's end."""
        inside = self.lengths >= number
        return np.where(inside, self.data[np.where(inside, self.starts + number - 1, 0)], np.uint8(fill))

    def fields(self, first: int, count: int) -> np.ndarray:
        """(N, count) little-endian uint64: the bytes of `count` 8-column fields from column
        `first` of every atom line (each line must be long enough)."""
        if self.width:
            table = self.data[:len(self.data) // self.width * self.width].reshape(-1, self.width)
            full = self.index < len(table)
            if full.all():
                raw = table[self.index, first - 1:first - 1 + 8 * count]
                return np.ascontiguousarray(raw).view("<u8")
        columns = self.starts[:, None] + np.arange(first - 1, first - 1 + 8 * count)
        return self.data[columns].view("<u8")

    def line_number(self, atom: int) -> int:
        if self.width:
            return int(self.index[atom]) + 1
        return int(np.count_nonzero(self.data[:self.starts[atom]] == ord("\n"))) + 1


def _line_width(data: np.ndarray) -> int:
    """The width of every line (newline included) when all are equally wide, else 0."""
    first = np.flatnonzero(data[:4096] == ord("\n"))
    width = int(first[0]) + 1 if len(first) else 0
    if width < 7 or len(data) % width not in (0, width - 1):
        return 0
    return width if (data[width - 1::width] == ord("\n")).all() else 0


def check_coordinates(lines: AtomLines, source: str) -> None:
    """Every x, y, z field (columns 31-54) must be a number; else the line and column."""
    if not len(lines.starts):
        return
    short = np.flatnonzero(lines.lengths < _LAST_COLUMN)
    if len(short):
        raise fail(source, "record too short: x, y and z take columns 31-54",
                   lines.line_number(short[0]), int(lines.lengths[short[0]]) + 1)
    fields = lines.fields(_FIRST_COLUMN, 3)
    odd = np.argwhere(~_plain_numbers(fields))
    for atom, axis in odd:   # an exponent, or not a number: the full pattern decides
        value = fields[atom, axis].tobytes().decode("utf-8", "replace")
        if not _is_number(value):
            column = _FIRST_COLUMN + 8 * int(axis)
            what = "blank" if not value.strip() else f"{quoted(value)}, not a number"
            raise fail(source, f"{_AXES[axis]} coordinate (columns {column}-{column + 7}) is {what}",
                       lines.line_number(atom), column)


def _plain_numbers(words: np.ndarray) -> np.ndarray:
    """uint64 fields of 8 bytes -> bool: right-justified [sign] digits with at most one '.'.

    Such a field is always a valid float; anything else (an exponent, trailing
    spaces, junk) is looked at closer. Byte classes are found for all 8 bytes at
    once (SWAR): each class is the high bit of its bytes; byte i+1 >> 8 is byte i.
    """
    ascii_ = ~words & _HIGH
    low = words & _LOW7
    digits = ascii_ & (low + _REPEAT[0x80 - ord("0")]) & ~(low + _REPEAT[0x80 - ord("9") - 1]) & _HIGH
    dots, spaces, minus, plus = (ascii_ & ~(((words ^ _REPEAT[ord(c)]) & _LOW7) + _LOW7) & _HIGH
                                 for c in ". -+")
    signs = minus | plus
    solid = ~spaces & _HIGH
    return (((digits | dots | signs | spaces) == _HIGH) & (digits != 0)
            & (solid & (spaces >> _BYTE) == 0)          # no space after the number starts
            & (solid & (signs >> _BYTE) == 0)           # a sign only where the number starts
            & (dots & (dots - _ONE) == 0))              # at most one '.'


def _is_number(value: str) -> bool:
    """A decimal number as gemmi reads it whole (float() would also take '1_0', 'nan', 'inf')."""
    return _NUMBER.fullmatch(value) is not None


def fill_elements(lines: AtomLines, source: str, warnings: list) -> str:
    """The text with every blank element column filled in from the atom and residue names.

    One warning (appended to `warnings`) says how many elements were guessed, with examples.
    """
    text = lines.text
    if not len(lines.starts):
        return text
    blank = (lines.column(_ELEMENT_COLUMN) == _SPACE) & (lines.column(_ELEMENT_COLUMN + 1) == _SPACE)
    if not blank.any():
        return text
    guesses, unknown = {}, []

    def filled(match):
        line = match.group(0)
        key = (line[12:16].strip(), line[17:21].strip())   # CHARMM residue names take 4 columns
        if key not in guesses:
            guesses[key] = guess_element(*key)
            if not guesses[key] and not unknown:
                unknown.append((key[0], text.count("\n", 0, match.start()) + 1))
        return line[:76].ljust(76) + guesses[key].upper().rjust(2) + line[78:]

    text = _NO_ELEMENT.sub(filled, text)
    if unknown:
        name, line = unknown[0]
        raise fail(source, f"no element column and no element to guess from the atom name {quoted(name)}", line)
    examples = ", ".join(f"{name} -> {symbol}" for (name, _), symbol in list(guesses.items())[:_EXAMPLES])
    more = ", ..." if len(guesses) > _EXAMPLES else ""
    warnings.append(f"no element columns: elements guessed from atom names ({examples}{more})")
    return text
