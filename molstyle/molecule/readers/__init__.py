"""read_molecule(path): the reader is picked by extension, else by sniffing the text.

'.gz' files are gunzipped first (whatever their name), UTF-16 and UTF-8 with a
byte-order mark are decoded. Every kind of bad input -- a missing file, a
directory, a FIFO or device (refused before reading), a file over the size
limits of readers.common (MAX_FILE_BYTES, MAX_TEXT_BYTES, MAX_ATOMS), binary or
undecodable data, a truncated or garbled file -- ends in one MolstyleError whose
message names the file (and line, and column where there is one).
"""
import re
from pathlib import Path

from molstyle.errors import MolstyleError
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers import pdb, sdf, xyz
from molstyle.molecule.readers.common import fail, read_text, split_lines
from molstyle.molecule.samples import resolve_molecule, suggestion

FRAME_POLICIES = ("all", "first")  # every frame / model, or only the first

READERS = {"xyz": xyz.read, "pdb": pdb.read_pdb, "cif": pdb.read_cif, "sdf": sdf.read}
EXTENSIONS = {
    ".xyz": "xyz", ".extxyz": "xyz",
    ".pdb": "pdb", ".ent": "pdb",
    ".cif": "cif", ".mmcif": "cif", ".mcif": "cif",
    ".sdf": "sdf", ".sd": "sdf", ".mol": "sdf",
}
_PDB_RECORDS = re.compile(r"^(ATOM  |HETATM|HEADER|CRYST1|MODEL |COMPND|REMARK)", re.M)


def read_molecule(path, frame_policy: str = "all") -> Molecule:
    """The molecule in `path` (.xyz, .extxyz, .pdb, .cif, .sdf, .mol, each optionally .gz)."""
    if frame_policy not in FRAME_POLICIES:
        raise MolstyleError(f"frame policy {frame_policy!r}: expected one of {', '.join(FRAME_POLICIES)}")
    path = resolve_molecule(path)   # a file, or a bundled sample's name ("caffeine", "4hhb")
    source = str(path)
    if not path.exists() and path.parent == Path("."):
        raise fail(source, "no such file, and no bundled sample of that name" + suggestion(path))
    text = read_text(path)
    kind = detect_format(path.name, text)
    if kind is None:
        raise fail(source, "unknown molecule format (expected XYZ, PDB, mmCIF/CIF or SDF/MOL, "
                           f"by extension {', '.join(sorted(EXTENSIONS))} or by content)")
    molecule = READERS[kind](text, source, frame_policy)
    molecule.name = _stem(path.name)
    molecule.source = source
    return molecule


def detect_format(name: str, text: str):
    """'xyz' | 'pdb' | 'cif' | 'sdf' from the file name's extension, else from the text; or None."""
    suffix = Path(_stem_gz(name)).suffix.lower()
    return EXTENSIONS.get(suffix) or sniff(text)


def sniff(text: str):
    """The format the text looks like, or None."""
    head = text[:20000]
    lines = split_lines(head)
    meaningful = [line.strip() for line in lines if line.strip() and not line.startswith("#")]
    if not meaningful:
        return None
    if meaningful[0].startswith("data_"):
        return "cif"
    # Before XYZ: a molfile's title line may be a number too (PubChem's is the CID).
    if len(lines) > 3 and re.search(r"V[23]000", lines[3]) or "\nM  END" in head:
        return "sdf"
    if meaningful[0].isdecimal():
        return "xyz"
    if _PDB_RECORDS.search(head):
        return "pdb"
    return None


def _stem_gz(name: str) -> str:
    return name[:-3] if name.lower().endswith(".gz") else name


def _stem(name: str) -> str:
    return Path(_stem_gz(name)).stem


__all__ = ["read_molecule", "detect_format", "sniff", "FRAME_POLICIES", "EXTENSIONS"]
