"""Atom selections for style rules: a small JSON language evaluated as numpy masks.

A selection is an object whose keys all must hold (AND):
  element ["O", "N"] · residue ["HEM"] · chain ["A"] · atom_name ["CA"]
  residue_number [[1, 50], 72] · index [[0, 99], 120]   (inclusive ranges or single values)
  hetero / water / protein / ligand  true|false   (ligand = hetero and not water)
  not {selection} · any [{selection}, ...] · all [{selection}, ...]
An empty object selects every atom. Fields a format lacks (a chain in an XYZ
file) select nothing rather than failing, so one stylesheet serves every file.
"""
import difflib
from typing import Callable, Dict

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


def _member(name: str, normalise: Callable = str.strip) -> Callable:
    def evaluate(molecule, wanted):
        values = np.char.strip(np.asarray(_field(molecule, name), dtype=str))
        return np.isin(values, [normalise(w) for w in wanted])
    return evaluate


def _ranges(values: np.ndarray, spec) -> np.ndarray:
    mask = np.zeros(len(values), bool)
    for item in spec:
        first, last = (item, item) if np.isscalar(item) else item
        mask |= (values >= first) & (values <= last)
    return mask


def _residue_numbers(molecule, spec):
    if molecule.residue_numbers is None:
        return np.zeros(molecule.n_atoms, bool)
    return _ranges(molecule.residue_numbers, spec)


def _hetero(molecule) -> np.ndarray:
    return np.zeros(molecule.n_atoms, bool) if molecule.hetero is None else molecule.hetero


def _residue_in(molecule, names) -> np.ndarray:
    return np.isin(np.char.strip(np.asarray(_field(molecule, "residue_names"), dtype=str)), list(names))


def _flag(compute: Callable) -> Callable:
    return lambda molecule, wanted: compute(molecule) == bool(wanted)


def _ligand(molecule) -> np.ndarray:
    return _hetero(molecule) & ~_residue_in(molecule, WATER_NAMES)


_EVALUATORS: Dict[str, Callable] = {
    "element": _member("elements", lambda s: s.strip().capitalize()),
    "residue": _member("residue_names", lambda s: s.strip().upper()),
    "chain": _member("chains"),
    "atom_name": _member("atom_names", lambda s: s.strip().upper()),
    "residue_number": _residue_numbers,
    "index": lambda molecule, spec: _ranges(np.arange(molecule.n_atoms), spec),
    "hetero": _flag(_hetero),
    "water": _flag(lambda m: _residue_in(m, WATER_NAMES)),
    "protein": _flag(lambda m: _residue_in(m, AMINO_ACIDS) & ~_hetero(m)),
    "ligand": _flag(_ligand),
    "not": lambda molecule, inner: ~select(molecule, inner),
    "any": lambda molecule, inner: np.logical_or.reduce(
        [select(molecule, s) for s in inner] or [np.zeros(molecule.n_atoms, bool)]),
    "all": lambda molecule, inner: np.logical_and.reduce(
        [select(molecule, s) for s in inner] or [np.ones(molecule.n_atoms, bool)]),
}
assert set(_EVALUATORS) == set(KEYS)
