"""molview batch throughput: molecules per second against workers, and memory per worker.

    python bench/batch.py [--molecules 1000] [--workers 1,2] [--size 256x256] [--json OUT]

Makes an SDF of N records from the bundled small molecules (caffeine and
anthracene as they are; water, C60 and As4O6 converted from XYZ), each record
turned by its own seeded random rotation, then renders it with `render_batch`
once per worker count (process pool; `--dask` adds Dask LocalCluster runs),
all in one run so the ratios compare like with like. Per run: wall time
(worker start-up included), molecules per second, and each worker's peak
resident memory after its first chunk and at the end (flat memory: the two
agree). Last, the time to write a 10^5-molecule contact sheet.
"""
import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from molstyle.batch import render_batch
from molstyle.batch.files import temp_dir
from molstyle.batch.sheet import page_name, write_sheet
from molstyle.molecule import read_molecule
from molstyle.providers.camera import rotation_matrix
from molstyle.resources import molecules_dir

SAMPLES = ["caffeine.sdf", "anthracene.sdf", "water.xyz", "c60.xyz", "as4o6_constructed.xyz"]


def molfile(molecule, title: str, rotation: np.ndarray) -> str:
    """One V2000 record of the molecule's first frame, turned about its centre."""
    positions = molecule.frames[0].astype(float)
    positions = (positions - positions.mean(axis=0)) @ rotation.T
    lines = [title, "  molstyle bench/batch.py", "",
             f"{molecule.n_atoms:3d}{molecule.n_bonds:3d}  0  0  0  0  0  0  0  0999 V2000"]
    for (x, y, z), symbol in zip(positions, molecule.elements):
        lines.append(f"{x:10.4f}{y:10.4f}{z:10.4f} {symbol:<3} 0  0  0  0  0  0  0  0  0  0  0  0")
    for (a, b), order in zip(molecule.bonds, molecule.bond_orders):
        lines.append(f"{a + 1:3d}{b + 1:3d}{int(order):3d}  0  0  0  0")
    lines.append("M  END")
    return "\n".join(lines) + "\n$$$$\n"


def make_library(path: Path, count: int, seed: int = 1) -> Path:
    molecules = [read_molecule(molecules_dir() / name, "first") for name in SAMPLES]
    rng = np.random.default_rng(seed)
    with open(path, "w") as handle:
        for k in range(count):
            molecule = molecules[k % len(molecules)]
            rotation = rotation_matrix(*rng.uniform(0, 360, 3))
            handle.write(molfile(molecule, f"{molecule.name}-{k + 1}", rotation))
    return path


def run_case(library: Path, out: Path, workers: int, executor: str, size) -> dict:
    result = render_batch([library], out, size=size, workers=workers, executor=executor)
    assert result.ok and result.rendered == result.molecules, result
    peaks = sorted(result.peak_rss_kb.values())
    firsts = [result.first_rss_kb[w] for w in sorted(result.peak_rss_kb, key=result.peak_rss_kb.get)]
    return {"executor": executor, "workers": workers, "molecules": result.molecules,
            "seconds": round(result.seconds, 3),
            "molecules_per_second": round(result.molecules / result.seconds, 2),
            "peak_rss_mib": [round(p / 1024, 1) for p in peaks],
            "first_chunk_rss_mib": [round(p / 1024, 1) for p in firsts]}


def sheet_seconds(folder: Path, count: int = 100_000) -> dict:
    rows = ({"index": str(k), "name": f"m{k}", "style": "default", "input": "lib.sdf",
             "record": str(k + 1), "output": f"default/m{k}.png", "status": "ok", "error": "",
             "ms": "1.0", "hash": "0" * 20} for k in range(count))
    started = time.perf_counter()
    write_sheet(folder, rows, count, ["default"], (256, 256), temp_dir(folder))
    seconds = time.perf_counter() - started
    return {"molecules": count, "seconds": round(seconds, 3),
            "page_bytes": (folder / page_name(2)).stat().st_size}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--molecules", type=int, default=1000)
    parser.add_argument("--workers", default=",".join(str(n) for n in range(1, (os.cpu_count() or 1) + 1)))
    parser.add_argument("--size", default="256x256")
    parser.add_argument("--dask", action="store_true", help="also run on a Dask LocalCluster")
    parser.add_argument("--json", type=Path, help="write the results here")
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.lower().split("x"))
    counts = [int(n) for n in args.workers.split(",")]
    cases = [("process", n) for n in counts] + ([("dask", n) for n in counts] if args.dask else [])
    results = []
    with tempfile.TemporaryDirectory(prefix="molstyle-bench-batch-") as folder:
        folder = Path(folder)
        library = make_library(folder / "library.sdf", args.molecules)
        print(f"{args.molecules} molecules ({', '.join(SAMPLES)}), {size[0]}x{size[1]}, default style, "
              f"{os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
        print(f"{'executor':8} {'workers':>7} {'seconds':>8} {'mol/s':>7} {'vs 1':>5}  peak RSS per worker (MiB): first chunk -> end")
        for executor, workers in cases:
            r = run_case(library, folder / f"out-{executor}-{workers}", workers, executor, size)
            base = next((x for x in results if x["executor"] == executor and x["workers"] == 1), r)
            r["speedup"] = round(r["molecules_per_second"] / base["molecules_per_second"], 2)
            results.append(r)
            memory = ", ".join(f"{a:.0f} -> {b:.0f}" for a, b in zip(r["first_chunk_rss_mib"], r["peak_rss_mib"]))
            print(f"{executor:8} {workers:7d} {r['seconds']:8.1f} {r['molecules_per_second']:7.1f} "
                  f"{r['speedup']:5.2f}  {memory}")
        sheet = sheet_seconds(folder / "sheet")
        print(f"contact sheet of {sheet['molecules']} molecules: {sheet['seconds']:.2f} s, "
              f"{sheet['page_bytes']} bytes a page")
    if args.json:
        args.json.write_text(json.dumps({"cases": results, "sheet": sheet,
                                         "load_after": os.getloadavg()[0]}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
