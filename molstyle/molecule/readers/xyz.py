"""XYZ and extended XYZ: frames of 'count / comment / symbol x y z' blocks.

Extended XYZ puts key=value pairs in the comment line: `Lattice="ax ay az bx by bz
cx cy cz"` (the cell) and `Properties=species:S:1:pos:R:3:...`, which says in
which columns the symbol and the position sit when there are extra columns.
"""
import re

import numpy as np

from molstyle.molecule.bonds import perceive_bonds
from molstyle.molecule.elements import symbols as element_symbols
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers.common import (
    MAX_ATOMS, MAX_COUNT_DIGITS, atomic_numbers, check_positions, count, fail, quoted, split_lines)

# key=value pairs, in time linear in the comment's length: a key starts only where
# a word starts, (?=(\w+))\1 takes the whole word without backtracking into it, and
# an unclosed quote runs to the end instead of being retried from later keys.
_KEY_VALUE = re.compile(r"""(?<!\w)(?=(\w+))\1\s*=\s*("[^"]*"?|'[^']*'?|\S+)""")
_PROPERTY_WIDTH = {"S": 1, "R": 1, "I": 1, "L": 1}


class _Frame:
    """One frame: its header line number, comment and atoms."""

    def __init__(self, header_line, comment, symbols, positions, atom_lines):
        self.header_line = header_line
        self.comment = comment
        self.symbols = symbols
        self.positions = positions
        self.atom_lines = atom_lines


def read(text: str, source: str, frame_policy: str = "all") -> Molecule:
    lines = split_lines(text)
    frames = []
    at = 0
    while at < len(lines):
        if not lines[at].strip():
            at += 1
            continue
        previous = frames[-1] if frames else None
        frame, at = _read_frame(lines, at, source, previous)
        frames.append(frame)
        if frame_policy == "first":
            break
    if not frames:
        raise fail(source, "no atoms in the file")
    first = frames[0]
    numbers = atomic_numbers(first.symbols, source, first.atom_lines)
    kept, warnings = _consistent_frames(frames)
    bonds, orders = perceive_bonds(first.positions, numbers, warnings=warnings)
    keys = _comment_keys(first.comment)
    return Molecule(
        elements=element_symbols(numbers), numbers=numbers,
        frames=np.stack([f.positions for f in kept]).astype(np.float32),
        bonds=bonds, bond_orders=orders,
        format="extxyz" if {"Lattice", "Properties"} & keys.keys() else "xyz",
        cell=_lattice(keys, source, first.header_line + 1),
        warnings=warnings, bond_source="perceived",
    )


def _read_frame(lines, at, source, previous):
    """The frame whose count line is lines[at]; returns it and the index after it."""
    header_line = at + 1
    n_atoms = _atom_count(lines[at], source, header_line, previous)
    comment = lines[at + 1] if at + 1 < len(lines) else None
    body = lines[at + 2:at + 2 + n_atoms]
    if comment is None or len(body) < n_atoms:
        found = max(0, len(lines) - at - 2)
        raise fail(source, f"the file ends after {found} of the {n_atoms} atoms that the "
                           f"header at line {header_line} announces (truncated?)")
    species, pos = _columns(_comment_keys(comment), source, header_line + 1)
    first_atom_line = header_line + 2
    rows = [line.split() for line in body]
    width = max(species, pos + 2) + 1
    for k, row in enumerate(rows):
        if len(row) < width:
            raise fail(source, f"expected an atom line 'symbol x y z', found {quoted(body[k])}",
                       first_atom_line + k)
    positions = _floats([row[pos:pos + 3] for row in rows], body, source, first_atom_line)
    atom_lines = np.arange(first_atom_line, first_atom_line + n_atoms)
    check_positions(positions, source, atom_lines)
    frame = _Frame(header_line, comment, [row[species] for row in rows], positions, atom_lines)
    return frame, at + 2 + n_atoms


def _atom_count(line, source, number, previous) -> int:
    text = line.strip()
    if not text.isdecimal() and previous is not None and len(text.split()) >= 4:
        raise fail(source, f"more atom lines than the {len(previous.symbols)} that the header "
                           f"at line {previous.header_line} announces", number)
    atoms = count(text, source, "atoms", number)
    if atoms == 0:
        raise fail(source, "a frame with 0 atoms", number)
    if atoms > MAX_ATOMS:
        raise fail(source, f"{atoms} atoms: more than {MAX_ATOMS}, the most molstyle reads", number)
    return atoms


def _floats(table, body, source, first_line) -> np.ndarray:
    """(N, 3) float64 positions; a bad number is reported with its line."""
    try:
        return np.array(table, dtype=np.float64)
    except ValueError:
        pass
    rows = []
    for k, row in enumerate(table):
        try:
            rows.append([float(v) for v in row])
        except ValueError:
            raise fail(source, f"bad coordinate in {quoted(body[k])}", first_line + k) from None
    return np.array(rows, dtype=np.float64)


def _comment_keys(comment: str) -> dict:
    return {key: value.strip("\"'") for key, value in _KEY_VALUE.findall(comment or "")}


def _columns(keys: dict, source: str, line: int):
    """Columns of the symbol and of x in an atom line (from Properties= if given)."""
    if "Properties" not in keys:
        return 0, 1
    fields = keys["Properties"].split(":")
    if len(fields) % 3:
        raise fail(source, f"Properties= needs name:type:count triples, found {quoted(keys['Properties'])}", line)
    columns, at = {}, 0
    for name, kind, width in zip(fields[0::3], fields[1::3], fields[2::3]):
        if not width.isdecimal() or len(width) > MAX_COUNT_DIGITS or kind.upper() not in _PROPERTY_WIDTH:
            raise fail(source, f"bad Properties= entry {name}:{kind}:{width[:20]}", line)
        columns[name] = (at, kind.upper(), int(width))
        at += int(width)
    species, pos = columns.get("species"), columns.get("pos")
    if species is None or pos is None or species[1:] != ("S", 1) or pos[1:] != ("R", 3):
        raise fail(source, "Properties= must have species:S:1 and pos:R:3", line)
    return species[0], pos[0]


def _lattice(keys: dict, source: str, line: int):
    """(3, 3) lattice vectors as rows, from Lattice=, or None."""
    if "Lattice" not in keys:
        return None
    try:
        values = [float(v) for v in keys["Lattice"].split()]
    except ValueError:
        values = []
    if len(values) != 9 or not np.all(np.isfinite(values)):
        raise fail(source, f"Lattice= needs 9 numbers, found {quoted(keys['Lattice'])}", line)
    return np.array(values, dtype=np.float64).reshape(3, 3)


def _consistent_frames(frames):
    """All frames if they hold the same atoms as the first; else the first, with a warning."""
    first = frames[0]
    for frame in frames[1:]:
        if frame.symbols != first.symbols:
            warning = (f"frame at line {frame.header_line} has different atoms from the first "
                       f"frame; showing the first frame only (of {len(frames)})")
            return [first], [warning]
    return frames, []
