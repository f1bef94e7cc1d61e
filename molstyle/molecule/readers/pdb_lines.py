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

_RECORDS = (np.frombuffer(b"ATOM  ", np.uint8), np.frombuffer(b"HETATM", np.uint8))
_FIRST_COLUMN = 31   # of x; y and z follow at 39 and 47, 8 columns each
_LAST_COLUMN = 54
_ELEMENT_COLUMN = 77  # and 78
_AXES = "xyz"
_EXAMPLES = 6        # guesses named in the warning
_SPACE = ord(" ")
# Byte classes for the coordinate check: one bit each.
_DIGIT_CLASS, _DOT_CLASS, _SIGN_CLASS, _SPACE_CLASS, _OTHER_CLASS = 1, 2, 4, 8, 16
_LOW_BITS = np.uint64(0x0101010101010101)
_CLASS = np.full(256, _OTHER_CLASS, np.uint8)
_CLASS[np.frombuffer(b"0123456789", np.uint8)] = _DIGIT_CLASS
_CLASS[ord(".")], _CLASS[ord("-")], _CLASS[ord("+")], _CLASS[_SPACE] = (
    _DOT_CLASS, _SIGN_CLASS, _SIGN_CLASS, _SPACE_CLASS)
_NO_ELEMENT = re.compile(r"^(?:ATOM  |HETATM)(?![^\r\n]{70}[^\r\n ]|[^\r\n]{71}[^\r\n ])[^\r\n]*", re.M)


class AtomLines:
    """Where the ATOM/HETATM lines are in the text's UTF-8 bytes: start and length of each."""

    def __init__(self, text: str):
        self.text = text
        self.data = np.frombuffer(text.encode("utf-8", "surrogateescape"), np.uint8)
        ends = np.flatnonzero(self.data == ord("\n"))
        starts = np.concatenate([[0], ends + 1])
        ends = np.append(ends, len(self.data))
        keep = starts + 6 <= ends
        starts, ends = starts[keep], ends[keep]
        head = self.data[starts[:, None] + np.arange(6)]
        atom = (head == _RECORDS[0]).all(axis=1) | (head == _RECORDS[1]).all(axis=1)
        self.starts, ends = starts[atom], ends[atom]
        carriage = self.data[np.maximum(ends - 1, 0)] == ord("\r")
        self.lengths = ends - self.starts - carriage

    def columns(self, first: int, last: int, fill: int = _SPACE) -> np.ndarray:
        """(N, last - first + 1) bytes of columns first..last (from 1) of every atom line, padded."""
        offsets = np.arange(first - 1, last)
        if self.lengths.min() >= last:
            return self.data[self.starts[:, None] + offsets]
        inside = offsets < self.lengths[:, None]
        index = np.where(inside, self.starts[:, None] + offsets, 0)
        return np.where(inside, self.data[index], np.uint8(fill))

    def line_number(self, atom: int) -> int:
        return int(np.count_nonzero(self.data[:self.starts[atom]] == ord("\n"))) + 1


def check_coordinates(lines: AtomLines, source: str) -> None:
    """Every x, y, z field (columns 31-54) must be a number; else the line and column."""
    if not len(lines.starts):
        return
    short = np.flatnonzero(lines.lengths < _LAST_COLUMN)
    if len(short):
        raise fail(source, "record too short: x, y and z take columns 31-54",
                   lines.line_number(short[0]), int(lines.lengths[short[0]]) + 1)
    fields = lines.columns(_FIRST_COLUMN, _LAST_COLUMN).reshape(-1, 3, 8)
    odd = np.argwhere(~_plain_numbers(fields))
    for atom, axis in odd:   # an exponent, or not a number: float() decides
        value = fields[atom, axis].tobytes().decode("utf-8", "replace")
        if not _is_number(value):
            column = _FIRST_COLUMN + 8 * int(axis)
            what = "blank" if not value.strip() else f"{quoted(value)}, not a number"
            raise fail(source, f"{_AXES[axis]} coordinate (columns {column}-{column + 7}) is {what}",
                       lines.line_number(atom), column)


def _plain_numbers(fields: np.ndarray) -> np.ndarray:
    """(M, 3, 8) bytes -> (M, 3) bool: right-justified [sign] digits with at most one '.'.

    Such a field is always a valid float; anything else (an exponent, trailing
    spaces, junk) is looked at closer. Each byte becomes one class bit (a table
    lookup), and each field's 8 class bytes one little-endian uint64, so that
    every rule is a few whole-array bit operations (byte i+1 >> 8 is byte i).
    """
    kind = np.ascontiguousarray(_CLASS.take(fields)).view("<u8").reshape(fields.shape[:-1])
    digits, dots, signs, spaces = ((kind >> shift) & _LOW_BITS for shift in range(4))
    others = (kind >> 4) & _LOW_BITS
    solid = ~spaces & _LOW_BITS
    return ((others == 0) & (digits != 0)
            & (solid & (spaces >> 8) == 0)          # no space after the number starts
            & (solid & (signs >> 8) == 0)           # a sign only where the number starts
            & (dots & (dots - 1) == 0))             # at most one '.'


def _is_number(value: str) -> bool:
    try:
        float(value)
        return True
    except ValueError:
        return False


def fill_elements(lines: AtomLines, source: str, warnings: list) -> str:
    """The text with every blank element column filled in from the atom and residue names.

    One warning (appended to `warnings`) says how many elements were guessed, with examples.
    """
    text = lines.text
    if not len(lines.starts) or (lines.columns(_ELEMENT_COLUMN, _ELEMENT_COLUMN + 1) != _SPACE).any(axis=1).all():
        return text
    guesses, unknown = {}, []

    def filled(match):
        line = match.group(0)
        key = (line[12:16].strip(), line[17:20].strip())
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
