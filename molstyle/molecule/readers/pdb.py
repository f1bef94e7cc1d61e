"""PDB and mmCIF through gemmi; small-molecule CIFs (fractional coordinates) too.

gemmi parses, infers elements missing from atom names, and keeps one conformer
of alternate locations (the first); gemmi.FlatStructure then hands over every
atom property as a numpy array, with no per-atom Python work. Models become
frames when they hold the same atoms. Bonds: perceived from distances in the
first model (gemmi has no bond table for standard residues), plus CONECT.
"""
import re

import gemmi
import numpy as np

from molstyle.molecule.bonds import merge_bonds, perceive_bonds
from molstyle.molecule.elements import symbols as element_symbols
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers.common import check_positions, fail
from molstyle.molecule.residues import build_residues
from molstyle.molecule.secondary import assign_computed, assign_from_file

# gemmi's own phrasing of where it stopped, turned into ours.
_GEMMI_LINE = re.compile(r"^(?:Problem in line|string:)\s*(\d+)\S*[:\s]\s*(.*)$", re.S)
_GEMMI_ERRORS = (RuntimeError, ValueError, IndexError, TypeError)


def read_pdb(text: str, source: str, frame_policy: str = "all") -> Molecule:
    try:
        structure = gemmi.read_pdb_string(text)
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None
    return _from_structure(structure, source, "pdb", frame_policy)


def read_cif(text: str, source: str, frame_policy: str = "all") -> Molecule:
    """mmCIF (Cartesian _atom_site.Cartn_x) or a small-molecule CIF (_atom_site_fract_x)."""
    try:
        document = gemmi.cif.read_string(text)
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None
    for block in document:
        if len(block.find_values("_atom_site.Cartn_x")):
            return _from_structure(_make_structure(block, source), source, "mmcif", frame_policy)
        if len(block.find_values("_atom_site_fract_x")) or len(block.find_values("_atom_site.fract_x")):
            return _from_small_structure(block, source)
    raise fail(source, "no atom coordinates in this CIF (no _atom_site.Cartn_x or _atom_site_fract_x)")


def _make_structure(block, source) -> gemmi.Structure:
    try:
        return gemmi.make_structure_from_block(block)
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None


def _wrap(error: Exception, source: str):
    message = " ".join(str(error).split())
    match = _GEMMI_LINE.match(message)
    if match:
        return fail(source, match.group(2) or "parse error", int(match.group(1)))
    return fail(source, message or type(error).__name__)


def _from_structure(structure: gemmi.Structure, source: str, fmt: str, frame_policy: str) -> Molecule:
    structure.remove_alternative_conformations()
    flat = gemmi.FlatStructure(structure)
    models = flat.model_num
    if not len(models):
        raise fail(source, "no atoms in the file")
    first = models == models[0]
    numbers = flat.elements[first].astype(np.int16)
    _check_elements(numbers, flat, first, source)
    frames, warnings = _model_frames(flat, models, first, frame_policy)
    check_positions(frames, source)
    bonds, orders = perceive_bonds(frames[0], numbers)
    conect, conect_orders = _conect_bonds(structure, flat.serials[first])
    if len(conect):
        bonds, orders = merge_bonds(bonds, orders, conect, conect_orders)
    molecule = Molecule(
        elements=element_symbols(numbers), numbers=numbers,
        frames=frames.astype(np.float32), bonds=bonds, bond_orders=orders, format=fmt,
        charges=flat.charge[first].astype(np.int8),
        atom_names=_strings(flat.atom_names[first]),
        residue_names=_strings(flat.residue_names[first]),
        residue_numbers=flat.resnums[first].astype(np.int32),
        chains=_strings(flat.chain_ids[first]),
        hetero=flat.het_flags[first] == ord("H"),
        warnings=warnings, bond_source="file+perceived" if len(conect) else "perceived",
    )
    molecule.residues = _residues(molecule, _insertion_codes(flat, first), structure)
    return molecule


def _insertion_codes(flat, first) -> np.ndarray:
    """The first model's insertion codes as bytes (32 or 0: none)."""
    icodes = getattr(flat, "icodes", None)
    return np.zeros(int(first.sum()), np.uint8) if icodes is None else icodes[first]


def _residues(molecule: Molecule, icodes, structure):
    """Residues with the file's secondary structure, or P-SEA's where it has none."""
    icode = np.char.strip(np.ascontiguousarray(icodes, np.uint8).view("S1").astype(str))
    residues = build_residues(molecule.chains, molecule.residue_numbers, icode,
                              molecule.residue_names, molecule.atom_names, molecule.elements,
                              molecule.frames[0])
    if not assign_from_file(residues, structure):
        assign_computed(residues, molecule.frames[0])
    return residues


def _strings(table: np.ndarray) -> np.ndarray:
    """FlatStructure's (N, 8) NUL-padded byte rows as a (N,) str array.

    Widening each byte to a 4-byte code point *is* numpy's str layout (UCS-4),
    some 40x faster than decoding (bytes above 127 come out as Latin-1).
    """
    return np.ascontiguousarray(table.view(np.uint8), dtype=np.uint32).view("U8").reshape(-1)


def _check_elements(numbers, flat, first, source):
    unknown = np.flatnonzero(numbers == 0)
    if len(unknown):
        atom = unknown[0]
        name = _strings(flat.atom_names[first][atom:atom + 1])[0]
        serial = int(flat.serials[first][atom])
        raise fail(source, f"unknown element for atom {name!r} (serial {serial})")


def _model_frames(flat, models, first, frame_policy):
    """(F, N, 3) positions: every model when all hold the same atoms, else the first one."""
    n_models = len(np.unique(models))
    positions = flat.pos
    if n_models == 1 or frame_policy == "first":
        return positions[first][None], []
    n_atoms = int(first.sum())
    same = len(models) == n_models * n_atoms
    if same:
        for name in ("elements", "atom_names", "residue_names", "resnums", "chain_ids"):
            values = getattr(flat, name)
            values = values.reshape((n_models, n_atoms) + values.shape[1:])
            same = same and bool((values == values[:1]).all())
    if not same:
        return positions[first][None], [
            f"the {n_models} models hold different atoms; showing model {models[0]} only"]
    return positions.reshape(n_models, n_atoms, 3), []


def _conect_bonds(structure, serials):
    """CONECT records as index pairs into the first model (a repeated pair: higher order)."""
    conect = structure.conect_map
    if not conect:
        return np.zeros((0, 2), np.int32), np.zeros(0, np.int8)
    index = {int(serial): k for k, serial in enumerate(serials)}
    pairs = [(index[a], index[b]) for a, partners in conect.items() for b in partners
             if a in index and b in index and a != b]
    pairs = np.sort(np.array(pairs, dtype=np.int64).reshape(-1, 2), axis=1)
    # PDB writes a double bond as the same partner listed twice, from each side.
    unique, counts = np.unique(pairs, axis=0, return_counts=True)
    orders = np.clip((counts + 1) // 2, 1, 3).astype(np.int8)
    return unique.astype(np.int32), orders


def _from_small_structure(block, source) -> Molecule:
    try:
        small = gemmi.make_small_structure_from_block(block)
        sites = small.get_all_unit_cell_sites()
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None
    if not sites:
        raise fail(source, "no atoms in the file")
    if not small.cell.is_crystal():
        raise fail(source, "fractional coordinates but no unit cell (_cell_length_a ...)")
    numbers = np.array([site.element.atomic_number for site in sites], dtype=np.int16)
    if (numbers == 0).any():
        raise fail(source, f"unknown element for site {sites[int(np.argmin(numbers))].label!r}")
    # gemmi's orthogonalisation matrix has the lattice vectors as columns.
    lattice = np.array(small.cell.orth.mat.tolist(), dtype=np.float64).T
    fractional = np.array([site.fract.tolist() for site in sites], dtype=np.float64)
    positions = fractional @ lattice
    check_positions(positions, source)
    bonds, orders = perceive_bonds(positions, numbers)
    return Molecule(
        elements=element_symbols(numbers), numbers=numbers,
        frames=positions[None].astype(np.float32), bonds=bonds, bond_orders=orders,
        format="cif", atom_names=np.array([site.label for site in sites]),
        cell=lattice, bond_source="perceived",
    )
