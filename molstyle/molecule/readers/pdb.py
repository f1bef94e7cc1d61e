"""PDB and mmCIF through gemmi; small-molecule CIFs (fractional coordinates) too.

gemmi parses (after pdb_lines has checked the coordinate columns and filled in
missing elements); gemmi.FlatStructure then hands over every atom property as a
numpy array, with no per-atom Python work. Of alternate locations we keep the
first letter of each atom (and every atom without one) -- nothing else is ever
dropped: gemmi's remove_alternative_conformations() would also delete atoms that
share a name in a residue (hydrogens all named H) and residues whose number
repeats in a chain (water boxes numbered past 9999). Models become frames when
they hold the same atoms. Bonds: perceived from distances in the first model
(gemmi has no bond table for standard residues), plus CONECT.
"""
import re

import gemmi
import numpy as np

from molstyle.molecule.bonds import merge_bonds, perceive_bonds
from molstyle.molecule.elements import symbols as element_symbols
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers.common import MAX_ATOMS, check_positions, fail, quoted
from molstyle.molecule.readers.pdb_lines import AtomLines, check_coordinates, fill_elements
from molstyle.molecule.residues import build_residues
from molstyle.molecule.secondary import assign_computed, assign_from_file

# gemmi's own phrasing of where it stopped, turned into ours.
_GEMMI_LINE = re.compile(r"^(?:Problem in line|string:)\s*(\d+)\S*[:\s]\s*(.*)$", re.S)
_GEMMI_ERRORS = (RuntimeError, ValueError, IndexError, TypeError)


def read_pdb(text: str, source: str, frame_policy: str = "all") -> Molecule:
    lines = AtomLines(text)
    check_coordinates(lines, source)
    warnings = []
    text = fill_elements(lines, source, warnings)
    try:
        structure = gemmi.read_pdb_string(text)
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None
    molecule = _from_structure(structure, source, "pdb", frame_policy)
    molecule.warnings[:0] = warnings
    return molecule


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
    flat = _Atoms(gemmi.FlatStructure(structure))
    models = flat.model_num
    if not len(models):
        raise fail(source, "no atoms in the file")
    first = models == models[0]
    if int(first.sum()) > MAX_ATOMS:
        raise fail(source, f"{int(first.sum())} atoms: more than {MAX_ATOMS}, the most molstyle reads")
    numbers = flat.elements[first].astype(np.int16)
    _check_elements(numbers, flat, first, source)
    frames, warnings = _model_frames(flat, models, first, frame_policy)
    check_positions(frames, source)
    bonds, orders = perceive_bonds(frames[0], numbers, warnings=warnings)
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


class _Atoms:
    """FlatStructure's arrays in file order, less the second and later alternate locations.

    gemmi files an atom under an earlier residue of the same chain, name and
    number (a water box numbered past 9999 starts again at 1); the serials, when
    they are unique, restore the order of the file.
    """

    FIELDS = ("model_num", "elements", "pos", "atom_names", "residue_names", "resnums",
              "chain_ids", "charge", "het_flags", "serials", "icodes")

    def __init__(self, flat):
        keep = _first_alternates(flat)
        for name in self.FIELDS:
            values = getattr(flat, name)
            setattr(self, name, values if keep is None else values[keep])
        order = _file_order(self.model_num, self.serials)
        if order is not None:
            for name in self.FIELDS:
                setattr(self, name, getattr(self, name)[order])


def _file_order(models, serials):
    """The permutation that sorts each model's atoms by serial (models stay in file order);
    None when they are sorted already or when serials repeat (then gemmi's order stands)."""
    block = np.cumsum(np.diff(models, prepend=models[:1]) != 0)
    key = (block.astype(np.int64) << 32) + serials
    step = np.diff(key)
    if (step > 0).all():
        return None
    order = np.argsort(key, kind="stable")
    return order if (np.diff(key[order]) > 0).all() else None


def _first_alternates(flat):
    """Mask of the atoms to keep (None: all): no altloc, or the first altloc letter of that atom.

    An atom is its model, chain, residue number, insertion code and name; its
    first letter is the letter of its first line in the file.
    """
    altlocs = flat.altlocs
    alternate = np.flatnonzero(altlocs)
    if not len(alternate):
        return None
    identity = np.concatenate([
        flat.model_num[alternate, None].astype(np.int64).view(np.uint8).reshape(len(alternate), -1),
        flat.chain_ids[alternate].view(np.uint8).reshape(len(alternate), -1),
        flat.resnums[alternate, None].astype(np.int64).view(np.uint8).reshape(len(alternate), -1),
        flat.icodes[alternate, None].astype(np.uint8),
        flat.atom_names[alternate].view(np.uint8).reshape(len(alternate), -1),
    ], axis=1)
    rows = np.ascontiguousarray(identity).view(np.dtype((np.void, identity.shape[1]))).reshape(-1)
    _, first, group = np.unique(rows, return_index=True, return_inverse=True)
    letters = altlocs[alternate]
    keep = np.ones(len(altlocs), bool)
    keep[alternate] = letters == letters[first][group.reshape(-1)]
    return keep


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
        raise fail(source, f"unknown element for atom {quoted(name)} (serial {serial})")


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
    pairs = np.array([(a, b) for a, partners in conect.items() for b in partners],
                     dtype=np.int64).reshape(-1, 2)
    # Serial -> atom index by binary search (the last atom of a repeated serial, as a dict would).
    order = np.argsort(serials, kind="stable")
    ordered = serials[order].astype(np.int64)
    at = np.clip(np.searchsorted(ordered, pairs, "right") - 1, 0, None)
    known = (ordered[at] == pairs).all(axis=1) & (pairs[:, 0] != pairs[:, 1])
    pairs = np.sort(order[at[known]].astype(np.int64).reshape(-1, 2), axis=1)
    # PDB writes a double bond as the same partner listed twice, from each side.
    unique, counts = np.unique(pairs, axis=0, return_counts=True)
    orders = np.clip((counts + 1) // 2, 1, 3).astype(np.int8)
    return unique.astype(np.int32), orders


_CELL_LENGTHS = ("a", "b", "c")
MIN_CELL_LENGTH = 0.5   # Å; the shortest real cell edges are some 2 Å
_CELL_ANGLES = ("alpha", "beta", "gamma")


def _check_cell(block, source):
    """Cell lengths of at least MIN_CELL_LENGTH, angles strictly between 0 and 180 degrees
    that close a cell; else an error at the line of the value."""
    values = {}
    for name in _CELL_LENGTHS + _CELL_ANGLES:
        tag = f"_cell_{'length' if name in _CELL_LENGTHS else 'angle'}_{name}"
        item = block.find_pair_item(tag) or block.find_pair_item(tag.replace("_cell_", "_cell."))
        if item is None:
            continue
        text, line = item.pair[1], item.line_number
        value = gemmi.cif.as_number(text)
        values[name] = value
        if name in _CELL_LENGTHS and not value >= MIN_CELL_LENGTH:
            raise fail(source, f"{item.pair[0]} is {text}: a cell length must be a number of at least "
                               f"{MIN_CELL_LENGTH:g} Å", line)
        if name in _CELL_ANGLES and not 0 < value < 180:
            raise fail(source, f"{item.pair[0]} is {text}: a cell angle must lie between 0 and 180 degrees",
                       line)
    if all(name in values for name in _CELL_ANGLES):
        cosines = np.cos(np.radians([values[name] for name in _CELL_ANGLES]))
        # The metric's determinant; not positive: no parallelepiped has these angles.
        if 1 - (cosines ** 2).sum() + 2 * cosines.prod() <= 1e-9:
            raise fail(source, "cell angles {:g}, {:g}, {:g} form no cell (their volume is 0)".format(
                *(values[name] for name in _CELL_ANGLES)))


def _from_small_structure(block, source) -> Molecule:
    _check_cell(block, source)
    try:
        small = gemmi.make_small_structure_from_block(block)
        sites = small.get_all_unit_cell_sites()
    except _GEMMI_ERRORS as error:
        raise _wrap(error, source) from None
    if not sites:
        raise fail(source, "no atoms in the file")
    if len(sites) > MAX_ATOMS:
        raise fail(source, f"{len(sites)} atoms in the unit cell: more than {MAX_ATOMS}, the most molstyle reads")
    if not small.cell.is_crystal():
        raise fail(source, "fractional coordinates but no unit cell (_cell_length_a ...)")
    numbers = np.array([site.element.atomic_number for site in sites], dtype=np.int16)
    if (numbers == 0).any():
        raise fail(source, f"unknown element for site {quoted(sites[int(np.argmin(numbers))].label)}")
    # gemmi's orthogonalisation matrix has the lattice vectors as columns.
    lattice = np.array(small.cell.orth.mat.tolist(), dtype=np.float64).T
    fractional = np.array([site.fract.tolist() for site in sites], dtype=np.float64)
    positions = fractional @ lattice
    check_positions(positions, source)
    warnings = []
    bonds, orders = perceive_bonds(positions, numbers, warnings=warnings)
    return Molecule(
        elements=element_symbols(numbers), numbers=numbers,
        frames=positions[None].astype(np.float32), bonds=bonds, bond_orders=orders,
        format="cif", atom_names=np.array([site.label for site in sites]),
        cell=lattice, bond_source="perceived", warnings=warnings,
    )
