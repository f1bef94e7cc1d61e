"""MDL molfile / SDF, V2000 and V3000: atoms, bonds with orders, formal charges.

An SDF holds records separated by '$$$$' lines; the first one is read and the
count of all is kept (Molecule.records, and a warning when there are several).
Bonds come from the bond block; a record with none (and several atoms) gets
perceived bonds, since a viewer should still show its structure.
"""
import re

import numpy as np

from molstyle.molecule.bonds import normalize_bonds, perceive_bonds
from molstyle.molecule.elements import DUMMY, symbols as element_symbols
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers.common import (
    MAX_ATOMS, MAX_COUNT_DIGITS, atomic_numbers, check_positions, count, fail, quoted, split_lines)

HEADER_LINES = 3
# V2000 atom-block charge codes (0 and 4, a radical, mean no charge).
_CHARGE_CODES = {1: 3, 2: 2, 3: 1, 5: -1, 6: -2, 7: -3}
# Bond types 1-3 are orders, 4 aromatic; query and special types count as single.
_ORDERS = {1: 1, 2: 2, 3: 3, 4: 4}
_INTEGER = re.compile(r"[+-]?\d{1,3}")
# Pseudo-atoms (R-groups, query atoms, dummies, lone pairs), read as the dummy atom,
# as RDKit and Open Babel do.
_PSEUDO_ATOM = re.compile(r"R\d*[#']*|[AQ*XML]H?|DU|LP", re.I)


class _Table:
    """Atoms and bonds of one record, as lists, with the line of each atom."""

    def __init__(self):
        self.symbols, self.positions, self.charges, self.lines = [], [], [], []
        self.bonds, self.orders = [], []


def read(text: str, source: str, frame_policy: str = "all") -> Molecule:
    lines = split_lines(text)
    records = _record_count(lines)
    end = next((k for k, line in enumerate(lines) if line.strip() == "$$$$"), len(lines))
    table = _read_record(lines[:end], source)
    molecule = _molecule(table, source)
    molecule.records = records
    if records > 1:
        molecule.warnings.append(f"{records} records in the file; showing the first")
    return molecule


def _record_count(lines) -> int:
    count, content = 0, False
    for line in lines:
        if line.strip() == "$$$$":
            count += content
            content = False
        elif line.strip():
            content = True
    return count + content


def _read_record(lines, source) -> _Table:
    if len(lines) <= HEADER_LINES:
        raise fail(source, "no counts line: a molfile has 3 header lines, then the counts line "
                           "(truncated?)")
    counts = lines[HEADER_LINES]
    if "V3000" in counts.upper():
        return _V3000(lines, source).read()
    return _read_v2000(lines, source)


def _read_v2000(lines, source) -> _Table:
    n_atoms, n_bonds = _v2000_counts(lines[HEADER_LINES], source)
    first_atom = HEADER_LINES + 1
    first_bond = first_atom + n_atoms
    if len(lines) < first_bond + n_bonds:
        raise fail(source, f"the file ends inside the atom or bond block ({n_atoms} atoms and "
                           f"{n_bonds} bonds announced at line {HEADER_LINES + 1}; truncated?)")
    table = _Table()
    for k in range(first_atom, first_bond):
        _v2000_atom(lines[k], k + 1, table, source)
    for k in range(first_bond, first_bond + n_bonds):
        _v2000_bond(lines[k], k + 1, n_atoms, table, source)
    _v2000_properties(lines[first_bond + n_bonds:], first_bond + n_bonds, table, source)
    return table


def _v2000_counts(line, source):
    try:
        n_atoms, n_bonds = int(line[0:3]), int(line[3:6])
    except ValueError:
        fields = line.split()
        if len(fields) < 2 or not (fields[0].isdecimal() and fields[1].isdecimal()):
            raise fail(source, f"expected the counts line 'aaabbb ... V2000', found {quoted(line)}",
                       HEADER_LINES + 1) from None
        n_atoms = count(fields[0], source, "atoms", HEADER_LINES + 1)
        n_bonds = count(fields[1], source, "bonds", HEADER_LINES + 1)
    if n_atoms <= 0 or n_bonds < 0:
        raise fail(source, f"the counts line announces {n_atoms} atoms", HEADER_LINES + 1)
    _check_size(n_atoms, n_bonds, source, HEADER_LINES + 1)
    return n_atoms, n_bonds


def _check_size(n_atoms, n_bonds, source, line):
    if n_atoms > MAX_ATOMS:
        raise fail(source, f"{n_atoms} atoms: more than {MAX_ATOMS}, the most molstyle reads", line)


def _v2000_atom(line, number, table, source):
    """'xxxxx.xxxxyyyyy.yyyyzzzzz.zzzz aaaddcccsss...' (fixed columns, or space-separated)."""
    try:
        position = [float(line[0:10]), float(line[10:20]), float(line[20:30])]
        symbol = line[31:34].strip()
        code = line[36:39].strip()
    except ValueError:
        fields = line.split()
        try:
            position = [float(v) for v in fields[0:3]]
            symbol, code = fields[3], (fields[5] if len(fields) > 5 else "0")
        except (ValueError, IndexError):
            raise fail(source, f"expected an atom line 'x y z symbol ...', found {quoted(line)}",
                       number) from None
    if len(position) != 3 or not symbol:
        raise fail(source, f"expected an atom line 'x y z symbol ...', found {quoted(line)}", number)
    table.symbols.append(symbol)
    table.positions.append(position)
    table.charges.append(_CHARGE_CODES.get(int(code), 0) if code.isdecimal() and len(code) <= 3 else 0)
    table.lines.append(number)


def _v2000_bond(line, number, n_atoms, table, source):
    """'111222ttt...': the two atoms (counted from 1) and the bond type."""
    try:
        first, second, kind = int(line[0:3]), int(line[3:6]), int(line[6:9])
    except ValueError:
        fields = line.split()
        if len(fields) < 3 or not all(f.isdecimal() for f in fields[:3]):
            raise fail(source, f"expected a bond line 'atom atom type', found {quoted(line)}",
                       number) from None
        first, second, kind = (count(f, source, "a bond's fields", number) for f in fields[:3])
    _add_bond(table, first - 1, second - 1, kind, n_atoms, number, source)


def _v2000_properties(lines, offset, table, source):
    """'M  CHG' lines replace the atom block's charges; reading stops at 'M  END'."""
    charges = None
    for k, line in enumerate(lines):
        if line.startswith("M  END"):
            break
        if line.startswith("M  CHG"):
            charges = [0] * len(table.symbols) if charges is None else charges
            for atom, value in _charge_pairs(line, len(charges), source, offset + k + 1):
                charges[atom - 1] = value
    if charges is not None:
        table.charges = charges


def _charge_pairs(line, n_atoms, source, number):
    """'M  CHGnn8 aaa vvv ...': nn (1-8) pairs of atom and charge, every pair complete."""
    fields = line[6:].split()
    numbers = all(_INTEGER.fullmatch(f) for f in fields)
    entries = int(fields[0]) if numbers and fields and fields[0].isdecimal() else 0
    if not numbers or not 1 <= entries <= 8 or len(fields) != 1 + 2 * entries:
        found = (len(fields) - 1) / 2 if fields else 0
        raise fail(source, f"bad charge line {quoted(line)}: it must announce 1-8 atom/charge pairs "
                           f"and hold that many (found {found:g} pairs)", number)
    pairs = [(int(a), int(v)) for a, v in zip(fields[1::2], fields[2::2])]
    if any(not 1 <= a <= n_atoms or abs(v) > 15 for a, v in pairs):
        raise fail(source, f"bad charge line {quoted(line)}: an atom outside 1-{n_atoms} "
                           "or a charge beyond ±15", number)
    return pairs


class _V3000:
    """The V3000 connection table: 'M  V30' lines, '-' at a line's end continues it."""

    def __init__(self, lines, source):
        self.source = source
        self.entries = self._entries(lines)

    @staticmethod
    def _entries(lines):
        """(line number, text after 'M  V30 ') for each logical V30 line."""
        entries, pending, start = [], "", None
        for k, line in enumerate(lines[HEADER_LINES + 1:], start=HEADER_LINES + 2):
            if line.startswith("M  END"):
                break
            if not line.startswith("M  V30"):
                continue
            text = line[6:].strip()
            start = k if start is None else start
            if text.endswith("-"):
                pending += text[:-1]
                continue
            entries.append((start, pending + text))
            pending, start = "", None
        return entries

    def read(self) -> _Table:
        table = _Table()
        n_atoms, n_bonds, ids = None, None, {}
        section = None
        for number, text in self.entries:
            words = text.split()
            if not words:
                continue
            if words[0] == "COUNTS":
                n_atoms, n_bonds = self._counts(words, number)
                counts_line = number
            elif words[0] in ("BEGIN", "END"):
                section = words[1] if words[0] == "BEGIN" and len(words) > 1 else None
            elif section == "ATOM":
                self._atom(words, number, table, ids)
            elif section == "BOND":
                self._bond(words, number, table, ids)
        if n_atoms is None:
            raise fail(self.source, "V3000 record without 'M  V30 COUNTS' (truncated?)")
        if len(table.symbols) != n_atoms or len(table.bonds) != n_bonds:
            raise fail(self.source, f"COUNTS announces {n_atoms} atoms and {n_bonds} bonds, the "
                                    f"blocks hold {len(table.symbols)} and {len(table.bonds)} "
                                    f"(truncated?)", counts_line)
        return table

    def _counts(self, words, number):
        if len(words) < 3 or not (words[1].isdecimal() and words[2].isdecimal()):
            raise fail(self.source, f"bad COUNTS line {quoted(words)}", number)
        n_atoms = count(words[1], self.source, "atoms", number)
        n_bonds = count(words[2], self.source, "bonds", number)
        if n_atoms == 0:
            raise fail(self.source, f"bad COUNTS line {quoted(words)}", number)
        _check_size(n_atoms, n_bonds, self.source, number)
        return n_atoms, n_bonds

    def _atom(self, words, number, table, ids):
        """'index type x y z aamap [CHG=n ...]'"""
        index = None
        try:
            index, symbol = int(words[0][:MAX_COUNT_DIGITS + 1]), words[1]
            position = [float(v) for v in words[2:5]]
        except (ValueError, IndexError):
            position = []
        if len(position) != 3 or index in ids or len(words[0]) > MAX_COUNT_DIGITS:
            raise fail(self.source, f"bad V3000 atom line {quoted(words)}", number)
        options = dict(w.split("=", 1) for w in words[6:] if "=" in w)
        charge = options.get("CHG", "0")
        if not _INTEGER.fullmatch(charge) or abs(int(charge)) > 15:
            raise fail(self.source, f"bad charge {quoted(charge)}", number)
        ids[index] = len(table.symbols)
        table.symbols.append(symbol)
        table.positions.append(position)
        table.charges.append(int(charge))
        table.lines.append(number)

    def _bond(self, words, number, table, ids):
        """'index type atom1 atom2 [...]'"""
        if len(words) < 4 or not all(w.isdecimal() for w in words[1:4]):
            raise fail(self.source, f"bad V3000 bond line {quoted(words)}", number)
        kind, first, second = (count(w, self.source, "a bond's fields", number) for w in words[1:4])
        if first not in ids or second not in ids:
            raise fail(self.source, f"bond to an atom that is not in the atom block "
                                    f"({quoted(words)})", number)
        _add_bond(table, ids[first], ids[second], kind, len(ids), number, self.source)


def _add_bond(table, first, second, kind, n_atoms, number, source):
    if not (0 <= first < n_atoms and 0 <= second < n_atoms) or first == second:
        raise fail(source, f"bond between atoms {first + 1} and {second + 1} of {n_atoms}", number)
    table.bonds.append((first, second))
    table.orders.append(_ORDERS.get(kind, 1))


def _molecule(table: _Table, source: str) -> Molecule:
    warnings = []
    pseudo = sorted({s for s in table.symbols if _PSEUDO_ATOM.fullmatch(s)})
    symbols = ["Du" if _PSEUDO_ATOM.fullmatch(s) else s for s in table.symbols] if pseudo else table.symbols
    numbers = atomic_numbers(symbols, source, table.lines)
    positions = np.array(table.positions, dtype=np.float64).reshape(-1, 3)
    check_positions(positions, source, table.lines)
    if table.bonds or len(numbers) < 2:
        bonds, orders = normalize_bonds(np.array(table.bonds).reshape(-1, 2), table.orders)
        bond_source = "file"
    else:
        bonds, orders = perceive_bonds(positions, numbers, warnings=warnings)
        bond_source = "perceived"
    if pseudo:
        dummies = int((numbers == DUMMY).sum())
        read_as = "dummy atoms" if dummies > 1 else "a dummy atom"
        warnings.append(f"{dummies} pseudo-atom{'s' * (dummies > 1)} ({', '.join(pseudo)}) read as {read_as} (Du)")
    return Molecule(
        elements=element_symbols(numbers), numbers=numbers,
        frames=positions[None].astype(np.float32), bonds=bonds, bond_orders=orders,
        format="sdf", charges=np.array(table.charges, dtype=np.int8), bond_source=bond_source,
        warnings=warnings,
    )
