"""Checks on a PDB file's own ATOM/HETATM lines, before gemmi reads them.

gemmi reads a coordinate field as far as it looks like a number ('17.0x7' is
17.0, 'abc.de' and a blank field 0.0), and guesses a missing element from the
first letters of the name alone (SOD becomes sulphur). So the coordinate
columns are parsed strictly here, and blank element columns are filled in with
names.guess_element before gemmi sees the text. Both are whole-text regex and
numpy passes; only a bad file goes line by line, to name the place.
"""
import re

import numpy as np

from molstyle.molecule.readers.common import fail, quoted
from molstyle.molecule.readers.names import guess_element

_COORDINATES = re.compile(r"^(?:ATOM  |HETATM)[^\n]{24}([^\r\n]{0,24})", re.M)
# ATOM/HETATM lines with nothing in the element columns 77-78.
_NO_ELEMENT = re.compile(r"^(?:ATOM  |HETATM)(?![^\r\n]{70}[^\r\n ]|[^\r\n]{71}[^\r\n ])[^\r\n]*", re.M)
_AXES = "xyz"
_FIRST_COLUMN = 31   # of x; y and z follow at 39 and 47, 8 columns each
_EXAMPLES = 6        # guesses named in the warning


def check_coordinates(text: str, source: str) -> None:
    """Every x, y, z field (columns 31-54) must be a number; else the line and column."""
    fields = _COORDINATES.findall(text)
    if not fields:
        return
    table = np.array(fields, dtype="U24").view("U8").reshape(-1, 3)
    try:
        table.astype(np.float64)
        return
    except ValueError:
        pass
    for match in _COORDINATES.finditer(text):
        field = match.group(1)
        if len(field) < 24:
            line = text.count("\n", 0, match.start()) + 1
            raise fail(source, "record too short: x, y and z take columns 31-54", line, 31 + len(field))
        for axis in range(3):
            value = field[8 * axis:8 * axis + 8]
            if not _is_number(value):
                line = text.count("\n", 0, match.start()) + 1
                what = "blank" if not value.strip() else f"{quoted(value)}, not a number"
                raise fail(source, f"{_AXES[axis]} coordinate (columns {_FIRST_COLUMN + 8 * axis}-"
                                   f"{_FIRST_COLUMN + 8 * axis + 7}) is {what}", line,
                           _FIRST_COLUMN + 8 * axis)


def _is_number(value: str) -> bool:
    try:
        float(value)
        return True
    except ValueError:
        return False


def fill_elements(text: str, source: str, warnings: list) -> str:
    """The text with every blank element column filled in from the atom and residue names.

    One warning (appended to `warnings`) says how many elements were guessed, with examples.
    """
    if not _NO_ELEMENT.search(text):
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
