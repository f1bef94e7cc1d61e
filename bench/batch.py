"""molview batch throughput: molecules per second against workers, and memory per worker.

    python bench/batch.py [--molecules 1000] [--workers 1,2] [--size 256x256] [--json OUT]

Makes an SDF of N records from the bundled small molecules (caffeine and
anthracene as they are; water, C60 and As4O6 converted from XYZ), each record
turned by its own seeded random rotation, then renders it with `render_batch`
once per worker count and round (process pool; `--dask` adds Dask LocalCluster
runs, `--lp-threads 1` pool runs with one llvmpipe thread per worker), cases
interleaved in each round so the ratios compare like with like (the machine is
shared: medians over rounds, speed-up = median of per-round ratios). Per case: wall time
(worker start-up included), molecules per second, and each worker's peak
resident memory after its first chunk and at the end (flat memory: the two
agree). Last, the time to write a 10^5-molecule contact sheet.
"""
import argparse
import json
import os
import statistics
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


def run_case(library: Path, out: Path, case: dict, size) -> dict:
    """One render of the library; LP_NUM_THREADS (llvmpipe's threads per context) reaches
    the workers through the environment they are spawned with."""
    saved = os.environ.get("LP_NUM_THREADS")
    if case["lp_threads"]:
        os.environ["LP_NUM_THREADS"] = str(case["lp_threads"])
    try:
        result = render_batch([library], out, size=size, workers=case["workers"], executor=case["executor"])
    finally:
        os.environ.pop("LP_NUM_THREADS", None)
        if saved is not None:
            os.environ["LP_NUM_THREADS"] = saved
    assert result.ok and result.rendered == result.molecules, result
    workers = sorted(result.peak_rss_kb, key=result.peak_rss_kb.get)
    return {"seconds": result.seconds, "molecules_per_second": result.molecules / result.seconds,
            "peak_rss_mib": [result.peak_rss_kb[w] / 1024 for w in workers],
            "first_chunk_rss_mib": [result.first_rss_kb[w] / 1024 for w in workers]}


def summarize(case: dict, runs: list, base_runs: list) -> dict:
    """Medians over the rounds; the speed-up is the median of per-round ratios to the base case."""
    ratios = [r["molecules_per_second"] / b["molecules_per_second"] for r, b in zip(runs, base_runs)]
    return {**case, "rounds": len(runs),
            "seconds": round(statistics.median(r["seconds"] for r in runs), 2),
            "molecules_per_second": round(statistics.median(r["molecules_per_second"] for r in runs), 2),
            "per_round": [round(r["molecules_per_second"], 2) for r in runs],
            "speedup": round(statistics.median(ratios), 2),
            "peak_rss_mib": [round(max(r["peak_rss_mib"][k] for r in runs), 1) for k in range(case["workers"])],
            "first_chunk_rss_mib": [round(runs[0]["first_chunk_rss_mib"][k], 1) for k in range(case["workers"])]}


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
    parser.add_argument("--rounds", type=int, default=3, help="every case once per round, interleaved")
    parser.add_argument("--dask", action="store_true", help="also run on a Dask LocalCluster")
    parser.add_argument("--lp-threads", type=int, default=0, metavar="N",
                        help="also run the process pool with LP_NUM_THREADS=N in each worker")
    parser.add_argument("--json", type=Path, help="write the results here")
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.lower().split("x"))
    counts = [int(n) for n in args.workers.split(",")]
    cases = [{"executor": "process", "workers": n, "lp_threads": 0} for n in counts]
    if args.lp_threads:
        cases += [{"executor": "process", "workers": n, "lp_threads": args.lp_threads} for n in counts]
    if args.dask:
        cases += [{"executor": "dask", "workers": n, "lp_threads": 0} for n in counts]
    runs = [[] for _ in cases]
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="molstyle-bench-batch-") as folder:
        folder = Path(folder)
        library = make_library(folder / "library.sdf", args.molecules)
        print(f"{args.molecules} molecules ({', '.join(SAMPLES)}), {size[0]}x{size[1]}, default style, "
              f"{os.cpu_count()} CPUs, {args.rounds} rounds, load {load_before:.1f}", flush=True)
        for round_number in range(args.rounds):
            for k, case in enumerate(cases):
                runs[k].append(run_case(library, folder / f"out-{round_number}-{k}", case, size))
                print(f"  round {round_number + 1} {_label(case)}: "
                      f"{runs[k][-1]['molecules_per_second']:.1f} mol/s", flush=True)
        sheet = sheet_seconds(folder / "sheet")
    results = []
    for k, case in enumerate(cases):
        base = next(j for j, c in enumerate(cases) if c["executor"] == case["executor"]
                    and c["lp_threads"] == case["lp_threads"] and c["workers"] == counts[0])
        results.append(summarize(case, runs[k], runs[base]))
    print(f"{'case':32} {'seconds':>8} {'mol/s':>7} {'vs ' + str(counts[0]):>5}  peak RSS per worker (MiB): "
          "first chunk -> end")
    for r in results:
        memory = ", ".join(f"{a:.0f} -> {b:.0f}" for a, b in zip(r["first_chunk_rss_mib"], r["peak_rss_mib"]))
        print(f"{_label(r):32} {r['seconds']:8.1f} {r['molecules_per_second']:7.1f} {r['speedup']:5.2f}  {memory}")
    print(f"contact sheet of {sheet['molecules']} molecules: {sheet['seconds']:.2f} s, "
          f"{sheet['page_bytes']} bytes a page; load {load_before:.1f} before, {os.getloadavg()[0]:.1f} after")
    if args.json:
        args.json.write_text(json.dumps({"molecules": args.molecules, "size": list(size), "cases": results,
                                         "sheet": sheet, "load_before": load_before,
                                         "load_after": os.getloadavg()[0]}, indent=1) + "\n")
    return 0


def _label(case: dict) -> str:
    threads = f", LP_NUM_THREADS={case['lp_threads']}" if case["lp_threads"] else ""
    return f"{case['executor']}, {case['workers']} worker{'s' if case['workers'] > 1 else ''}{threads}"


if __name__ == "__main__":
    sys.exit(main())
