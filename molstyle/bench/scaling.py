"""ms/frame against atom count, 1k to 1M atoms, per geometry mode of the renderer.

    python bench/scaling.py [--atoms 1000,3000,...] [--geometry mesh,...] [--json OUT]

A real protein (1crn by default) is tiled in a grid to each atom count (tiling.py),
rendered in the `default` style at 1024x768 with the camera turning per frame.
Slow cases get fewer frames: after the warm-up frame, a case measures as many
frames as fit in --case-seconds (at least --min-frames, at most --frames).
"""
import argparse
import dataclasses
import datetime
import inspect
import json
import math
import sys
import time
from pathlib import Path

from molstyle.bench import cases
from molstyle.bench.tiling import copies_for, tiled

ATOMS = (1_000, 3_000, 10_000, 30_000, 100_000, 300_000, 1_000_000)
# Geometry modes the renderer may have: "mesh" (instanced icospheres and cylinders)
# is today's only one. A later mode (say "impostor") is picked up here once
# Representation has a `geometry` field or Renderer a `geometry` argument.
KNOWN_MODES = ("mesh", "impostor")


def available_modes():
    from molstyle.render.renderer import Renderer
    from molstyle.style.model import Representation
    names = {f.name for f in dataclasses.fields(Representation)}
    takes = "geometry" in names or "geometry" in inspect.signature(Renderer).parameters
    return list(KNOWN_MODES) if takes else ["mesh"]


def make_renderer(ctx, molecule, style, size, mode, culling=None):
    from molstyle.render.renderer import Renderer
    from molstyle.style.model import Representation
    if culling is not None:   # the renderer culls by default; "off" measures without
        return Renderer(ctx, molecule, style, size=size, geometry=mode, culling=culling == "on")
    if "geometry" in {f.name for f in dataclasses.fields(Representation)}:
        rep = dataclasses.replace(style.representation, geometry=mode)
        return Renderer(ctx, molecule, dataclasses.replace(style, representation=rep), size=size)
    if "geometry" in inspect.signature(Renderer).parameters:
        return Renderer(ctx, molecule, style, size=size, geometry=mode)
    if mode != "mesh":
        raise ValueError(f"geometry mode {mode!r}: this renderer has only 'mesh'")
    return Renderer(ctx, molecule, style, size=size)


def measure_case(ctx, molecule, style, size, mode, args, culling=None) -> dict:
    from molstyle.bench.sampler import view_for
    from molstyle.bench.stats import spread
    start = time.perf_counter()
    renderer = make_renderer(ctx, molecule, style, size, mode, culling)
    setup_s = time.perf_counter() - start
    try:
        times = []
        warm = _frame_ms(ctx, renderer, view_for(0, args.step))
        frames = int(min(args.frames, max(args.min_frames, args.case_seconds * 1000.0 // warm)))
        for i in range(1, frames + 1):
            times.append(_frame_ms(ctx, renderer, view_for(i, args.step)))
    finally:
        renderer.release()
    return {"geometry": mode, "culling": culling or "on", "atoms": molecule.n_atoms, "bonds": molecule.n_bonds,
            "frames": len(times), "setup_s": setup_s, "warmup_ms": warm,
            "frame_ms": spread(times), "fps_median": 1000.0 / spread(times)["median"]}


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
    modes = args.geometry.split(",") if args.geometry else available_modes()
    ctx = headless_context()
    result = {"benchmark": "scaling", "renderer": renderer_name(ctx), "size": list(size),
              "style": args.style, "protein": base_case.path.name, "protein_atoms": base.n_atoms,
              "created": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
              "budget_s": args.budget, "case_seconds": args.case_seconds, "cases": [], "skipped": []}
    started = time.perf_counter()
    for target in _atom_counts(args.atoms):
        molecule = tiled(base, copies_for(target, base))
        for mode in modes:
            for culling in (args.culling.split(",") if args.culling else [None]):
                if time.perf_counter() - started > args.budget:
                    result["skipped"].append({"atoms": molecule.n_atoms, "geometry": mode,
                                              "why": f"total budget {args.budget:.0f} s spent"})
                    continue
                case = measure_case(ctx, molecule, style, size, mode, args, culling)
                result["cases"].append(case)
                print(f"{mode:9s} culling {case['culling']:3s} {case['atoms']:8d} atoms  "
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
    parser.add_argument("--geometry", default=None, help="geometry modes (default: all the renderer has)")
    parser.add_argument("--protein", default="1crn.pdb", help="the structure to tile (default 1crn.pdb)")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--culling", default=None, help="on, off or on,off (both, in one run; default on)")
    parser.add_argument("--frames", type=int, default=30, help="at most this many frames per case")
    parser.add_argument("--min-frames", type=int, default=3, help="at least this many frames per case")
    parser.add_argument("--case-seconds", type=float, default=20.0, help="time per case, after warm-up")
    parser.add_argument("--budget", type=float, default=900.0, help="total seconds; later cases skipped")
    parser.add_argument("--step", type=float, default=2.0)
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--plot", type=Path, default=None)
    args = parser.parse_args(argv)
    result = run(args)
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    if args.plot and result["cases"]:
        plot(result, args.plot)
    return 0 if all(math.isfinite(c["frame_ms"]["median"]) for c in result["cases"]) else 1
