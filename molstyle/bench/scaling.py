"""ms/frame against atom count, 1k to 1M atoms, per geometry mode of the renderer.

    python bench/scaling.py [--atoms 1000,3000,...] [--geometry mesh,...] [--json OUT]

A real protein (1crn by default) is tiled in a grid to each atom count (tiling.py),
rendered in the `default` style at 1024x768 with the camera turning per frame.
The variants compared (--geometry mesh,impostor; --culling on,off) render
interleaved, frame after frame on the same views, so drift of a shared machine
hits them alike: compare them by ratio within one run. After the warm-up round,
an atom count measures as many rounds as fit in --case-seconds (at least
--min-frames, at most --frames).
"""
import argparse
import datetime
import json
import math
import sys
import time
from pathlib import Path

from molstyle.bench import cases
from molstyle.bench.tiling import copies_for, tiled

ATOMS = (1_000, 3_000, 10_000, 30_000, 100_000, 300_000, 1_000_000)
MODES = ("mesh", "impostor")


def variants(args):
    """(geometry, culling) pairs to compare, in the order their frames interleave."""
    modes = args.geometry.split(",") if args.geometry else list(MODES)
    cullings = args.culling.split(",") if args.culling else ["on"]
    return [(mode, culling) for mode in modes for culling in cullings]


def measure_atoms(ctx, molecule, style, size, args) -> list:
    """Every variant at one atom count, their frames interleaved (sampler.interleaved)."""
    from molstyle.bench.sampler import interleaved
    from molstyle.bench.stats import spread
    from molstyle.render.renderer import Renderer
    renderers, setup = {}, {}
    try:
        for mode, culling in variants(args):
            start = time.perf_counter()
            renderers[(mode, culling)] = Renderer(ctx, molecule, style, size=size, geometry=mode,
                                                  culling=culling != "off")
            setup[(mode, culling)] = time.perf_counter() - start
        times = interleaved(renderers, lambda _, renderer, view: _frame_ms(ctx, renderer, view),
                            args.frames, warmup=1, step_degrees=args.step, budget_s=args.case_seconds,
                            min_frames=args.min_frames)
    finally:
        for renderer in renderers.values():
            renderer.release()
    return [{"geometry": mode, "culling": culling, "atoms": molecule.n_atoms, "bonds": molecule.n_bonds,
             "frames": len(times[(mode, culling)]), "setup_s": setup[(mode, culling)],
             "frame_ms": spread(times[(mode, culling)]),
             "fps_median": 1000.0 / spread(times[(mode, culling)])["median"]}
            for mode, culling in renderers]


def _frame_ms(ctx, renderer, view) -> float:
    renderer.set_view(view)
    start = time.perf_counter()
    renderer.render_frame()
    ctx.finish()
    return (time.perf_counter() - start) * 1000.0


def run(args) -> dict:
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context, renderer_name
    from molstyle.style.loader import load_style
    size = parse_size(args.size)
    base_case = cases.find_molecule(args.protein)
    base = cases.read_molecule(base_case.path)
    style = load_style(args.style)
    ctx = headless_context()
    result = {"benchmark": "scaling", "renderer": renderer_name(ctx), "size": list(size),
              "style": args.style, "protein": base_case.path.name, "protein_atoms": base.n_atoms,
              "created": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
              "budget_s": args.budget, "case_seconds": args.case_seconds, "cases": [], "skipped": []}
    started = time.perf_counter()
    for target in _atom_counts(args.atoms):
        molecule = tiled(base, copies_for(target, base))
        if time.perf_counter() - started > args.budget:
            result["skipped"] += [{"atoms": molecule.n_atoms, "geometry": mode, "culling": culling,
                                   "why": f"total budget {args.budget:.0f} s spent"}
                                  for mode, culling in variants(args)]
            continue
        for case in measure_atoms(ctx, molecule, style, size, args):
            result["cases"].append(case)
            print(f"{case['geometry']:9s} culling {case['culling']:3s} {case['atoms']:8d} atoms  "
                  f"{case['frame_ms']['median']:9.1f} ms/frame"
                  f"  ({case['frames']} frames, setup {case['setup_s']:.1f} s)", file=sys.stderr)
    return result


def _atom_counts(text):
    return [int(float(v)) for v in text.split(",")] if text else list(ATOMS)


def _label(case: dict) -> str:
    culling = case.get("culling", "on")
    return case["geometry"] if culling == "on" else f"{case['geometry']}, no culling"


def plot(result: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axis = plt.subplots(figsize=(6.4, 4.2))
    for mode in dict.fromkeys(_label(c) for c in result["cases"]):
        rows = [c for c in result["cases"] if _label(c) == mode]
        atoms = [c["atoms"] for c in rows]
        axis.plot(atoms, [c["frame_ms"]["median"] for c in rows], "o-", label=mode)
        axis.fill_between(atoms, [c["frame_ms"]["q1"] for c in rows],
                          [c["frame_ms"]["q3"] for c in rows], alpha=0.2)
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel("atoms")
    axis.set_ylabel("ms per frame (median)")
    axis.set_title(f"Scaling: {result['protein']} tiled, '{result['style']}', "
                   f"{result['size'][0]}x{result['size'][1]}, {result['renderer'].split(' / ')[0]}",
                   fontsize=9)
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(title="geometry")
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="bench/scaling.py", description=__doc__.splitlines()[0])
    parser.add_argument("--atoms", default=None, help="atom counts, comma-separated (default 1k to 1M)")
    parser.add_argument("--geometry", default=None, help="geometry modes, comma-separated (default mesh,impostor)")
    parser.add_argument("--protein", default="1crn.pdb", help="the structure to tile (default 1crn.pdb)")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--culling", default=None, help="on, off or on,off (both, in one run; default on)")
    parser.add_argument("--frames", type=int, default=30, help="at most this many frames per case")
    parser.add_argument("--min-frames", type=int, default=3, help="at least this many frames per case")
    parser.add_argument("--case-seconds", type=float, default=20.0,
                        help="time per atom count (all variants), after warm-up")
    parser.add_argument("--budget", type=float, default=900.0, help="total seconds; later cases skipped")
    parser.add_argument("--step", type=float, default=2.0)
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--plot", type=Path, default=None)
    args = parser.parse_args(argv)
    from molstyle.errors import MolstyleError
    try:
        result = run(args)
    except MolstyleError as error:   # a style or molecule that does not load: one line, no traceback
        print(f"bench/scaling.py: error: {error}", file=sys.stderr)
        return 2
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    if args.plot and result["cases"]:
        plot(result, args.plot)
    return 0 if all(math.isfinite(c["frame_ms"]["median"]) for c in result["cases"]) else 1
