"""Molecule files written by the tests: PDB and mmCIF records from one list of atoms."""
from dataclasses import dataclass


@dataclass
class Atom:
    name: str
    residue: str
    number: int
    x: float
    y: float
    z: float
    element: str = ""
    chain: str = "A"
    altloc: str = ""
    record: str = "HETATM"


def pdb_text(atoms, conect=()) -> str:
    """PDB ATOM/HETATM records (serials from 1; residue numbers and serials wrap as GROMACS writes)."""
    lines = []
    for serial, atom in enumerate(atoms, start=1):
        name = atom.name if len(atom.name) == 4 else " " + atom.name.ljust(3)
        lines.append(f"{atom.record:6}{serial % 100000:5d} {name}{atom.altloc or ' '}{atom.residue:>3} "
                     f"{atom.chain}{atom.number % 10000:4d}    {atom.x:8.3f}{atom.y:8.3f}{atom.z:8.3f}"
                     f"  1.00  0.00          {atom.element:>2}")
    for first, partners in conect:
        lines.append("CONECT" + "".join(f"{serial:5d}" for serial in (first, *partners)))
    return "\n".join(lines + ["END", ""])


def mmcif_text(atoms) -> str:
    """The same atoms as an mmCIF _atom_site loop."""
    rows = ["data_test", "loop_"] + [f"_atom_site.{tag}" for tag in (
        "group_PDB", "id", "type_symbol", "label_atom_id", "label_alt_id", "label_comp_id",
        "label_asym_id", "label_seq_id", "Cartn_x", "Cartn_y", "Cartn_z", "auth_seq_id",
        "auth_asym_id", "pdbx_PDB_model_num")]
    for serial, atom in enumerate(atoms, start=1):
        rows.append(f"{atom.record} {serial} {atom.element or '?'} {atom.name} {atom.altloc or '.'} "
                    f"{atom.residue} {atom.chain} {atom.number} {atom.x:.3f} {atom.y:.3f} {atom.z:.3f} "
                    f"{atom.number} {atom.chain} 1")
    return "\n".join(rows + [""])


def record_count(text: str) -> int:
    """ATOM and HETATM records in a PDB text: what the reader must give back (without altlocs)."""
    return sum(line.startswith(("ATOM  ", "HETATM")) for line in text.splitlines())


def ligand_with_hydrogens_named_h():
    """A 19-atom ligand as OpenBabel writes it: 9 heavy atoms and 10 hydrogens all named H, CONECT for all."""
    heavy = [Atom(f"C{k + 1}", "LIG", 1, 1.5 * k, 0.0, 0.0, "C") for k in range(9)]
    hydrogens = [Atom("H", "LIG", 1, 1.5 * (k % 9), 1.09 if k < 9 else -1.09, 0.0, "H") for k in range(10)]
    hydrogens[9].x, hydrogens[9].y = 13.5, 0.9   # the last on the end carbon, apart from the others
    conect = [(k + 1, [k + 2]) for k in range(8)] + [(10 + k, [1 + k % 9]) for k in range(10)]
    return heavy + hydrogens, conect


def water_box(waters: int):
    """`waters` waters in chain W, residue numbers 1-9999 and again from 1 (as VMD wraps them)."""
    atoms = []
    for k in range(waters):
        x, y, z, number = 3.1 * (k % 40), 3.1 * (k // 40 % 40), 3.1 * (k // 1600), k % 9999 + 1
        atoms += [Atom("OW", "SOL", number, x, y, z, "O", "W"),
                  Atom("HW1", "SOL", number, x + 0.96, y, z, "H", "W"),
                  Atom("HW2", "SOL", number, x - 0.24, y + 0.93, z, "H", "W")]
    return atoms
