"""Time to load a molecule, ready to draw (read + bonds), next to gemmi's bare read;
and the time to build its cartoon mesh (every polymer residue).

    python bench/load.py [--runs 7] [FILE ...]

Defaults: 4HHB (PDB) and 9BHH (92,756-atom mmCIF.gz) from ../shared/molecules.
For each file: the median of several runs of molstyle's read_molecule (parse,
arrays, bond perception), of perceive_bonds alone, and of gemmi.read_structure
(gemmi's own parse with nothing else), all in this one process, and the ratio.
Goal: 9BHH ready in under 1 s, within 2x gemmi's bare read. The cartoon column
is molstyle/geometry's mesh (spline, rings, caps) plus its per-residue colours,
built once per molecule frame; goal: 9BHH well under a second.
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import gemmi

from molstyle.geometry.cartoon import build_cartoon
from molstyle.geometry.colors import residue_colors
from molstyle.molecule import read_molecule
from molstyle.molecule.bonds import perceive_bonds
from molstyle.resources import molecules_dir
from molstyle.style.model import Representation

DEFAULT_FILES = [molecules_dir() / "4hhb.pdb", molecules_dir() / "9bhh.cif.gz"]


def median_seconds(action, runs: int) -> float:
    action()  # warm up: imports, caches, page cache
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def cartoon(molecule):
    """The cartoon mesh of every polymer residue, and its colours (render/cartoon.py's work)."""
    residues = molecule.residues
    mesh = build_cartoon(residues, molecule.frames[0], residues.polymer())
    return mesh, residue_colors(residues, Representation())


def bench(path: Path, runs: int) -> dict:
    molecule = read_molecule(path)
    positions, numbers = molecule.frames[0], molecule.numbers
    has_cartoon = molecule.residues is not None
    mesh = cartoon(molecule)[0] if has_cartoon else None
    return {
        "residues": molecule.residues.n_residues if has_cartoon else 0,
        "triangles": len(mesh.triangles) if has_cartoon else 0,
        "cartoon": median_seconds(lambda: cartoon(molecule), runs) if has_cartoon else float("nan"),
        "file": path.name,
        "atoms": molecule.n_atoms,
        "bonds": molecule.n_bonds,
        "molstyle": median_seconds(lambda: read_molecule(path), runs),
        "bonds_only": median_seconds(lambda: perceive_bonds(positions, numbers), runs),
        "gemmi": median_seconds(lambda: gemmi.read_structure(str(path)), runs),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=Path, default=DEFAULT_FILES)
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args(argv)
    missing = [str(p) for p in args.files if not p.is_file()]
    if missing:
        print(f"bench/load.py: missing {', '.join(missing)}", file=sys.stderr)
        return 2
    print(f"median of {args.runs} runs; gemmi {gemmi.__version__}")
    print(f"{'file':16} {'atoms':>7} {'bonds':>7} {'molstyle':>10} {'bonds only':>11} "
          f"{'gemmi read':>11} {'ratio':>6} {'residues':>8} {'cartoon':>9} {'triangles':>9}")
    for path in args.files:
        r = bench(path, args.runs)
        print(f"{r['file']:16} {r['atoms']:7d} {r['bonds']:7d} {r['molstyle'] * 1e3:8.1f}ms "
              f"{r['bonds_only'] * 1e3:9.1f}ms {r['gemmi'] * 1e3:9.1f}ms "
              f"{r['molstyle'] / r['gemmi']:6.2f} {r['residues']:8d} {r['cartoon'] * 1e3:7.1f}ms "
              f"{r['triangles']:9d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
