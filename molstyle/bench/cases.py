"""What the benchmark renders: the reference molecule set and the styles to compare.

Molecules are the bundled samples (molecules/, shipped with the package).
"""
from dataclasses import dataclass
from pathlib import Path
from typing import List, Sequence

from molstyle.errors import MolstyleError
from molstyle.molecule.samples import resolve_molecule
from molstyle.resources import molecules_dir
from molstyle.style.model import Rule, frozen_map


REFERENCE_STYLE = "default"
# `default` with every atom in ball-and-stick, and with the protein in cartoon (the
# rest as ball-and-stick, waters too): the same shading, two representations
REPRESENTATION_CASES = {
    "ball-and-stick": (),
    "cartoon": (Rule(select=frozen_map({"protein": True}), representation="cartoon"),),
}
STYLES = ("default", "education", "scientific", "advertisement", *REPRESENTATION_CASES)
# name -> file, in the order of the reference benchmark set (small to large)
MOLECULES = {
    "water": "water.xyz",
    "anthracene": "anthracene.xyz",
    "nacl": "nacl_rocksalt_3x3x3.extxyz",
    "c60": "c60.xyz",
    "4hhb": "4hhb.pdb",
    "9bhh": "9bhh.cif.gz",
}
QUICK_MOLECULES = ("water", "anthracene")
# above this many atoms a molecule counts as large and gets fewer frames
LARGE_ATOMS = 50_000


@dataclass(frozen=True)
class MoleculeCase:
    name: str
    path: Path


def find_molecule(name_or_path: str) -> MoleculeCase:
    """A reference-set name ("4hhb"), a bundled file name, or a path."""
    given = Path(name_or_path)
    if given.is_file():
        return MoleculeCase(_stem(given.name), given)
    file_name = MOLECULES.get(str(name_or_path).lower(), str(name_or_path))
    candidate = molecules_dir() / file_name
    if candidate.is_file():
        return MoleculeCase(_stem(file_name), candidate)
    candidate = resolve_molecule(name_or_path)   # any bundled sample, as every command takes it
    if candidate.is_file():
        return MoleculeCase(_stem(candidate.name), candidate)
    known = ", ".join(MOLECULES)
    raise MolstyleError(f"molecule {name_or_path!r}: no such file, and not one of the reference "
                        f"set ({known}) in {molecules_dir()}")


def molecule_cases(names: Sequence[str]) -> List[MoleculeCase]:
    return [find_molecule(n) for n in names]


def style_names(extra: Sequence[str] = (), only: Sequence[str] = ()) -> List[str]:
    """The styles to compare, the reference style first (the ratios need it)."""
    names = list(only or STYLES) + [s for s in extra if s not in (only or STYLES)]
    if REFERENCE_STYLE in names:
        names.remove(REFERENCE_STYLE)
    return [REFERENCE_STYLE] + names


def load_case_style(name: str, load_style):
    """A style by name or path; the representation cases are `default` with their rules."""
    if name in REPRESENTATION_CASES:
        import dataclasses
        return dataclasses.replace(load_style(REFERENCE_STYLE), name=name,
                                   rules=REPRESENTATION_CASES[name])
    return load_style(name)


def style_label(name: str) -> str:
    """A stylesheet path shows as its file stem in tables and plots."""
    path = Path(name)
    return path.stem if path.suffix.lower() == ".json" else name


def read_molecule(path: Path):
    try:
        from molstyle.molecule import read_molecule as read
    except ImportError:  # older trees export the reader from the readers package only
        from molstyle.molecule.readers import read_molecule as read
    return read(path, "first")


def _stem(name: str) -> str:
    for suffix in (".gz",):
        if name.endswith(suffix):
            name = name[: -len(suffix)]
    return Path(name).stem
