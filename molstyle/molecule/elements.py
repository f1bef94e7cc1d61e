"""Element data, elements 1-118, looked up by atomic number in numpy tables.

The values live in elements.json beside this module:
- colours: the Jmol CPK palette (https://jmol.sourceforge.net/jscolors/), 0-255 RGB;
- covalent radii: Cordero et al., "Covalent radii revisited", Dalton Trans. 2008,
  2832-2838 (carbon sp3; Mn, Fe, Co low spin);
- van der Waals radii: Alvarez, "A cartography of the van der Waals territories",
  Dalton Trans. 2013, 42, 8617-8636.
Where a source has no value, a radius is taken from the element above in the same
group (Fr from Cs), or within the lanthanides and actinides from the nearest
lighter one; a colour from the nearest lighter element (the JSON marks each such
field). Number 0, symbol "X", is "unknown". Number 119, symbol "Du", is the dummy
atom a molfile's pseudo-atoms (R#, *, Q ...) become: a row of the same tables
(small radii, neutral grey), so the renderer draws it like any element.
"""
import json
from functools import lru_cache
from pathlib import Path

import numpy as np

UNKNOWN = 0
MAX_NUMBER = 118   # the last real element; numbers 1..MAX_NUMBER bond by distance
DUMMY = 119        # the dummy atom, the tables' last row
# Isotope symbols files use for hydrogen (PDB, SDF).
_ALIASES = {"d": 1, "t": 1}


@lru_cache(maxsize=None)
def _table() -> dict:
    rows = json.loads((Path(__file__).with_name("elements.json")).read_text("utf-8"))["elements"]
    rows.sort(key=lambda row: row["number"])
    assert [row["number"] for row in rows] == list(range(DUMMY + 1))
    table = {
        "symbols": [row["symbol"] for row in rows],
        "colors": np.array([row["color"] for row in rows], dtype=np.uint8),
        "covalent": np.array([row["covalent_radius"] for row in rows], dtype=np.float32),
        "vdw": np.array([row["vdw_radius"] for row in rows], dtype=np.float32),
    }
    table["by_symbol"] = {s.lower(): z for z, s in enumerate(table["symbols"]) if z}
    table["by_symbol"].update(_ALIASES)
    for name in ("colors", "covalent", "vdw"):
        table[name].flags.writeable = False
    return table


def normalize_symbol(text: str) -> str:
    """'FE' -> 'Fe', ' c ' -> 'C': the periodic-table spelling of a symbol."""
    text = str(text).strip()
    return text[:1].upper() + text[1:].lower()


def atomic_number(symbol: str) -> int:
    """Atomic number of an element symbol, any case; 0 for an unknown symbol."""
    return _table()["by_symbol"].get(str(symbol).strip().lower(), UNKNOWN)


def atomic_numbers(symbols) -> np.ndarray:
    """(N,) int16 atomic numbers for a sequence of symbols (0 where unknown)."""
    symbols = np.asarray(symbols, dtype=str)
    unique, inverse = np.unique(symbols, return_inverse=True)
    numbers = np.array([atomic_number(s) for s in unique], dtype=np.int16)
    return numbers[inverse.reshape(-1)] if len(unique) else np.zeros(0, np.int16)


def symbol(number: int) -> str:
    """Element symbol of an atomic number ('Du' for DUMMY); 'X' outside the table."""
    number = int(number)
    return _table()["symbols"][number] if 0 < number <= DUMMY else "X"


def symbols(numbers) -> np.ndarray:
    """(N,) str symbols for atomic numbers."""
    table = np.array(_table()["symbols"])
    return table[_index(numbers)]


def _index(numbers) -> np.ndarray:
    """Atomic numbers as table indices, anything out of range mapped to 'unknown'."""
    numbers = np.asarray(numbers, dtype=np.int64).reshape(-1)
    return np.where((numbers >= 0) & (numbers <= DUMMY), numbers, UNKNOWN)


def element_colors(numbers) -> np.ndarray:
    """(N, 3) uint8 Jmol colours."""
    return _table()["colors"][_index(numbers)]


def covalent_radii(numbers) -> np.ndarray:
    """(N,) float32 covalent radii in ångström (Cordero 2008)."""
    return _table()["covalent"][_index(numbers)]


def vdw_radii(numbers) -> np.ndarray:
    """(N,) float32 van der Waals radii in ångström (Alvarez 2013)."""
    return _table()["vdw"][_index(numbers)]
