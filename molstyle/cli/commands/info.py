"""`molview info [--json] FILE`: what a molecule file holds, as text or as one JSON object.

Scripts use `--json` to check a file: keys format, atoms, bonds, frames,
elements (symbol -> count) and bbox, plus a few more. Warnings go to stderr.
"""
import json

from molstyle.cli.options import warn
from molstyle.molecule import read_molecule
from molstyle.molecule.residues import HELIX, STRAND

NAME = "info"
HELP = "show a molecule file's format, atoms, bonds, frames, elements and bounding box"


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="MOLECULE", help="molecule file (.xyz .extxyz .pdb .cif .sdf .mol, or .gz) "
                                                         "or a bundled sample's name (caffeine, 4hhb.pdb)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def run(args) -> int:
    molecule = read_molecule(args.file)
    for warning in molecule.warnings:
        warn(warning)
    summary = summarize(molecule)
    print(json.dumps(summary) if args.json else as_text(summary))
    return 0


def summarize(molecule) -> dict:
    low, high = molecule.bounds().astype(float).round(4).tolist()
    summary = {
        "file": molecule.source,
        "name": molecule.name,
        "format": molecule.format,
        "atoms": molecule.n_atoms,
        "bonds": molecule.n_bonds,
        "bond_source": molecule.bond_source,
        "frames": molecule.n_frames,
        "records": molecule.records,
        "elements": molecule.element_counts(),
        "bbox": {"min": low, "max": high, "size": [round(h - l, 4) for l, h in zip(low, high)]},
        "warnings": list(molecule.warnings),
    }
    if molecule.chains is not None:
        summary["chains"] = len(set(molecule.chains.tolist()))
    if molecule.residues is not None:
        summary.update(polymer_summary(molecule.residues))
    if molecule.cell is not None:
        summary["cell"] = molecule.cell.round(6).tolist()
    return summary


def polymer_summary(residues) -> dict:
    """Polymer chains, their residues, and the helices and strands with their source."""
    polymer = residues.polymer()
    return {
        "polymer_chains": len(set(residues.chain[polymer].tolist())),
        "residues": int(residues.n_residues),
        "polymer_residues": int(polymer.sum()),
        "secondary_structure": {"helices": residues.segments(HELIX), "strands": residues.segments(STRAND),
                                "source": residues.secondary_source},
    }


def as_text(summary: dict) -> str:
    elements = ", ".join(f"{symbol} {count}" for symbol, count in summary["elements"].items())
    bbox = summary["bbox"]
    lines = [
        summary["file"],
        f"  format:   {summary['format']}",
        f"  atoms:    {summary['atoms']}",
        f"  bonds:    {summary['bonds']} ({summary['bond_source']})",
        f"  frames:   {summary['frames']}",
    ]
    if summary["records"] > 1:
        lines.append(f"  records:  {summary['records']} (showing the first)")
    if "chains" in summary:
        lines.append(f"  chains:   {summary['chains']}")
    if "secondary_structure" in summary:
        ss = summary["secondary_structure"]
        lines.append(f"  polymer:  {summary['polymer_chains']} chains, {summary['polymer_residues']} of "
                     f"{summary['residues']} residues; {ss['helices']} helices, {ss['strands']} strands "
                     f"({ss['source']})")
    lines += [
        f"  elements: {elements}",
        f"  bbox:     min {_vector(bbox['min'])}  max {_vector(bbox['max'])}  "
        f"size {_vector(bbox['size'])} Å",
    ]
    if "cell" in summary:
        lines.append("  cell:     " + "  ".join(_vector(row) for row in summary["cell"]))
    return "\n".join(lines)


def _vector(values) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in values) + ")"
