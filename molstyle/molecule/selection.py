"""Atom selections for style rules: a small JSON language evaluated as numpy masks.

A selection is an object whose keys all must hold (AND):
  element ["O", "N"] · residue ["HEM"] · chain ["A"] · atom_name ["CA"]
  residue_number [[1, 50], 72] · index [[0, 99], 120]   (inclusive ranges or single values)
  hetero / water / protein / nucleic / ligand  true|false   (ligand = hetero and not water)
  not {selection} · any [{selection}, ...] · all [{selection}, ...]
An empty object selects every atom. Fields a format lacks (a chain in an XYZ
file) select nothing rather than failing, so one stylesheet serves every file.

Evaluation is linear in atoms plus values, whatever a stylesheet lists: name keys
look their values up in each field's distinct names (computed once per molecule),
ranges become a sorted union searched per atom, never one pass per value.
"""
import difflib
import weakref
from typing import Callable, Dict, Tuple

import gemmi
import numpy as np

from molstyle.errors import MolstyleError
from molstyle.molecule.model import Molecule

WATER_NAMES = frozenset({"HOH", "WAT", "H2O", "DOD", "TIP", "TIP3", "TIP4", "SOL", "SPC"})
AMINO_ACIDS = frozenset({
    "ALA", "ARG", "ASN", "ASP", "CYS", "GLN", "GLU", "GLY", "HIS", "ILE", "LEU", "LYS", "MET",
    "PHE", "PRO", "SER", "THR", "TRP", "TYR", "VAL", "SEC", "PYL", "MSE", "HID", "HIE", "HIP",
    "HSD", "HSE", "HSP", "CYX", "ASH", "GLH", "LYN", "ACE", "NME", "UNK"})

# key -> (kind of value, help) — the loader derives the schema and "did you mean" from this
KEYS: Dict[str, tuple] = {
    "element": ("strings", "element symbols, e.g. [\"O\", \"N\"]"),
    "residue": ("strings", "residue names, e.g. [\"HEM\"]"),
    "chain": ("strings", "chain identifiers, e.g. [\"A\", \"B\"]"),
    "atom_name": ("strings", "atom names, e.g. [\"CA\"]"),
    "residue_number": ("ranges", "residue numbers: values or inclusive [first, last] ranges"),
    "index": ("ranges", "atom indices from 0 in file order: values or inclusive [first, last] ranges"),
    "hetero": ("flag", "HETATM records (ligands, waters, ions)"),
    "water": ("flag", "water molecules (HOH, WAT, ...)"),
    "protein": ("flag", "standard amino-acid residues"),
    "nucleic": ("flag", "DNA and RNA nucleotides: the residues gemmi tabulates as nucleic acids "
                        "(DA, DT, A, U, modified ones such as PSU; not free ATP or AMP)"),
    "ligand": ("flag", "hetero atoms that are not water"),
    "not": ("selection", "atoms the inner selection does not select"),
    "any": ("selections", "atoms any of the inner selections selects"),
    "all": ("selections", "atoms every inner selection selects"),
}


def select(molecule: Molecule, selection: dict) -> np.ndarray:
    """(N,) bool mask of the atoms the selection picks."""
    mask = np.ones(molecule.n_atoms, bool)
    for key, value in selection.items():
        evaluate = _EVALUATORS.get(key)
        if evaluate is None:
            close = difflib.get_close_matches(str(key), list(KEYS), n=1, cutoff=0.6)
            hint = f" (did you mean {close[0]!r}?)" if close else f" (known: {', '.join(KEYS)})"
            raise MolstyleError(f"selection: unknown key {key!r}{hint}")
        mask &= evaluate(molecule, value)
    return mask


def _field(molecule: Molecule, name: str, fill="") -> np.ndarray:
    values = getattr(molecule, name)
    return np.full(molecule.n_atoms, fill, dtype=object) if values is None else values


# molecule -> {field name: (distinct stripped names, each atom's index into them)}
_DISTINCT: "weakref.WeakKeyDictionary[Molecule, dict]" = weakref.WeakKeyDictionary()


def _distinct(molecule: Molecule, name: str) -> Tuple[np.ndarray, np.ndarray]:
    cache = _DISTINCT.setdefault(molecule, {})
    if name not in cache:
        values = np.char.strip(np.asarray(_field(molecule, name), dtype=str))
        names, index = np.unique(values, return_inverse=True)
        cache[name] = (names, index.reshape(-1))
    return cache[name]


def _in_field(molecule: Molecule, name: str, wanted) -> np.ndarray:
    names, index = _distinct(molecule, name)
    return np.isin(names, list(wanted))[index]


def _member(name: str, normalise: Callable = str.strip) -> Callable:
    def evaluate(molecule, wanted):
        return _in_field(molecule, name, {normalise(w) for w in wanted})
    return evaluate


_BOUND = 1 << 62   # past any atom index or residue number; keeps JSON's big integers in int64


def _ranges(values: np.ndarray, spec) -> np.ndarray:
    """Atoms whose value lies in any [first, last] of spec: one sort, one search."""
    pairs = [(item, item) if np.isscalar(item) else item for item in spec]
    if not pairs:
        return np.zeros(len(values), bool)
    bounds = np.array([[min(max(int(v), -_BOUND), _BOUND) for v in pair] for pair in pairs], np.int64)
    bounds = bounds[np.argsort(bounds[:, 0], kind="stable")]
    reach = np.maximum.accumulate(bounds[:, 1])   # the furthest last among ranges starting at or before
    at = np.searchsorted(bounds[:, 0], values, side="right") - 1
    return (at >= 0) & (reach[np.maximum(at, 0)] >= values)


def _residue_numbers(molecule, spec):
    if molecule.residue_numbers is None:
        return np.zeros(molecule.n_atoms, bool)
    cache = _DISTINCT.setdefault(molecule, {})
    if "residue_numbers" not in cache:
        numbers, index = np.unique(molecule.residue_numbers, return_inverse=True)
        cache["residue_numbers"] = (numbers, index.reshape(-1))
    numbers, index = cache["residue_numbers"]
    return _ranges(numbers, spec)[index]   # a few hundred distinct numbers, not one per atom


def _indices(molecule, spec):
    """Index ranges marked straight into the mask: +1 at each first, -1 past each last."""
    n = molecule.n_atoms
    marks = np.zeros(n + 1, np.int32)
    for item in spec:
        first, last = (item, item) if np.isscalar(item) else item
        first, last = max(int(first), 0), min(int(last), n - 1)
        if first <= last:
            marks[first] += 1
            marks[last + 1] -= 1
    return np.cumsum(marks[:n], dtype=np.int32) > 0


def _hetero(molecule) -> np.ndarray:
    return np.zeros(molecule.n_atoms, bool) if molecule.hetero is None else molecule.hetero


def _residue_in(molecule, names) -> np.ndarray:
    return _in_field(molecule, "residue_names", names)


def _flag(compute: Callable) -> Callable:
    return lambda molecule, wanted: compute(molecule) == bool(wanted)


def _nucleic(molecule) -> np.ndarray:
    """Residues gemmi's table calls nucleic acids, DNA or RNA, modified ones such as PSU
    (HETATM records in deposited files) too; free nucleotides (AMP, ATP) are not in it."""
    names, index = _distinct(molecule, "residue_names")
    return np.array([_is_nucleotide(name) for name in names.tolist()], bool)[index]


def _is_nucleotide(name: str) -> bool:
    info = gemmi.find_tabulated_residue(name) if name else None
    return info is not None and info.is_nucleic_acid()


def _ligand(molecule) -> np.ndarray:
    return _hetero(molecule) & ~_residue_in(molecule, WATER_NAMES)


_EVALUATORS: Dict[str, Callable] = {
    "element": _member("elements", lambda s: s.strip().capitalize()),
    "residue": _member("residue_names", lambda s: s.strip().upper()),
    "chain": _member("chains"),
    "atom_name": _member("atom_names", lambda s: s.strip().upper()),
    "residue_number": _residue_numbers,
    "index": _indices,
    "hetero": _flag(_hetero),
    "water": _flag(lambda m: _residue_in(m, WATER_NAMES)),
    "protein": _flag(lambda m: _residue_in(m, AMINO_ACIDS) & ~_hetero(m)),
    "nucleic": _flag(_nucleic),
    "ligand": _flag(_ligand),
    "not": lambda molecule, inner: ~select(molecule, inner),
    "any": lambda molecule, inner: np.logical_or.reduce(
        [select(molecule, s) for s in inner] or [np.zeros(molecule.n_atoms, bool)]),
    "all": lambda molecule, inner: np.logical_and.reduce(
        [select(molecule, s) for s in inner] or [np.ones(molecule.n_atoms, bool)]),
}
assert set(_EVALUATORS) == set(KEYS)
