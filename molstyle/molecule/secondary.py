"""Secondary structure: from the file through gemmi, else computed with biotite.

gemmi reads PDB HELIX/SHEET and mmCIF _struct_conf/_struct_sheet_range into
Structure.helices and .sheets for both formats. Where a file has neither,
biotite's P-SEA (`biotite.structure.annotate_sse`) assigns helix / strand / coil
from the Cα trace alone: vectorised, no hydrogen bonds to place, and it works on
coarse files with Cα only. (pydssp, the other candidate, requires PyTorch.)
biotite is imported only here, only when a file has no secondary structure.
"""
import numpy as np

from molstyle.molecule.residues import COIL, HELIX, PROTEIN, STRAND, Residues, mark_ranges


def _address(address):
    seqid = address.res_id.seqid
    return int(seqid.num), seqid.icode.strip()


def file_ranges(structure):
    """(helices, strands): lists of (chain, (num, icode), (num, icode)) as the file gives them."""
    helices = [(h.start.chain_name, _address(h.start), _address(h.end)) for h in structure.helices]
    strands = [(s.start.chain_name, _address(s.start), _address(s.end))
               for sheet in structure.sheets for s in sheet.strands]
    return helices, strands


def assign_from_file(residues: Residues, structure) -> bool:
    """Mark the file's helices and strands; False where the file has none."""
    helices, strands = file_ranges(structure)
    if not helices and not strands:
        return False
    mark_ranges(residues, helices, HELIX)
    mark_ranges(residues, strands, STRAND)
    residues.secondary_source = "file"
    return True


_PSEA = {"a": HELIX, "b": STRAND, "c": COIL, "": COIL}


def assign_computed(residues: Residues, positions: np.ndarray) -> None:
    """P-SEA over the protein residues' Cα atoms (one AtomArray of Cα only)."""
    protein = np.flatnonzero(residues.kind == PROTEIN)
    if len(protein) == 0:
        return
    import biotite.structure as struc   # only for files without secondary structure

    atoms = struc.AtomArray(len(protein))
    atoms.coord = positions[residues.trace[protein]].astype(np.float32)
    atoms.chain_id = residues.chain[protein].astype("U4")
    atoms.res_id = residues.number[protein]
    atoms.ins_code = residues.icode[protein].astype("U1")
    atoms.res_name = residues.name[protein].astype("U5")
    atoms.atom_name = np.full(len(protein), "CA")
    atoms.element = np.full(len(protein), "C")
    codes = struc.annotate_sse(atoms)
    secondary = np.zeros(residues.n_residues, np.int8)
    secondary[protein] = [_PSEA.get(str(code), COIL) for code in codes]
    residues.set_runs(secondary)
    residues.secondary_source = "computed"
