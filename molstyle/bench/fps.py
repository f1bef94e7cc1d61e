"""FPS per style x molecule, relative to the `default` style in the same run.

    molview bench [MOLECULE ...] [--style PATH ...] [--frames 100] [--size 1024x768]
                  [--json OUT.json] [--csv OUT.csv] [--plot OUT.png] [--quick]

Molecules are reference-set names (water, anthracene, nacl, c60, 4hhb, 9bhh) or
files; the styles are default, education, scientific, advertisement plus any
--style given. Each case renders N frames headless with the camera turning a
fixed angle per frame, the styles of one molecule interleaved (see sampler.py).
The frames are timed without GL timer queries; per-pass times: bench/passes.py.
"""
import argparse
import datetime
import os
import platform
import sys
from pathlib import Path

from molstyle.bench import cases

QUICK = {"frames": 4, "warmup": 1, "size": "192x144", "large_frames": 2}


def add_arguments(parser) -> None:
    from molstyle.cli.options import ListAction
    parser.add_argument("molecules", nargs="*", action=ListAction, metavar="MOLECULE",
                        help="reference-set names, bundled samples or files, as A B or A,B (default: "
                             f"the whole reference set: {', '.join(cases.MOLECULES)})")
    parser.add_argument("--style", action=ListAction, default=[], metavar="STYLE",
                        help="another style (name or stylesheet path) to compare; repeatable")
    parser.add_argument("--styles", nargs="+", action=ListAction, default=None, metavar="STYLE",
                        help=f"replace the style list, as A B or A,B (default {','.join(cases.STYLES)}); "
                             f"'{cases.REFERENCE_STYLE}' is always added, as the reference")
    parser.add_argument("--frames", type=int, default=100, help="frames measured per case (default 100)")
    parser.add_argument("--large-frames", type=int, default=20,
                        help=f"frames for molecules over {cases.LARGE_ATOMS} atoms (default 20)")
    parser.add_argument("--warmup", type=int, default=3, help="frames rendered before measuring (default 3)")
    parser.add_argument("--molecule-seconds", type=float, default=None, metavar="S",
                        help="time budget for the measured rounds of one molecule: a slow one "
                             "measures fewer frames (never fewer than --min-frames); default no limit")
    parser.add_argument("--min-frames", type=int, default=5, help="frames per case under a budget (default 5)")
    parser.add_argument("--step", type=float, default=2.0, help="camera turn per frame, degrees (default 2)")
    parser.add_argument("--size", default="1024x768", help="image size WIDTHxHEIGHT (default 1024x768)")
    parser.add_argument("--json", type=Path, default=None, help="write the results as JSON here")
    parser.add_argument("--csv", type=Path, default=None, help="CSV file (default: beside --json)")
    parser.add_argument("--plot", type=Path, default=None, help="box-plot PNG (default: beside --json)")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None,
                        help="meshes or ray-cast impostors for every style (default: as each style says)")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="no progress, warnings or notes on stderr (errors still print)")
    parser.add_argument("--no-progress", action="store_true", help=argparse.SUPPRESS)   # the old spelling
    parser.add_argument("--quick", action="store_true",
                        help=f"smoke run: {QUICK['frames']} frames at {QUICK['size']}, "
                             f"molecules {', '.join(cases.QUICK_MOLECULES)} unless given")


def run(args) -> int:
    from molstyle.cli.options import trailing_molecules
    args.no_progress = args.no_progress or args.quiet
    if args.styles and not args.molecules:   # `--styles A B 4hhb`: the list took the molecules
        args.styles, args.molecules = trailing_molecules(args.styles)
    if args.quick:
        args.frames, args.warmup = QUICK["frames"], QUICK["warmup"]
        args.size, args.large_frames = QUICK["size"], QUICK["large_frames"]
        args.molecules = args.molecules or list(cases.QUICK_MOLECULES)
    result = benchmark(args)
    print(_report().table(result))
    _write_outputs(result, args)
    return 1 if result["errors"] else 0


def benchmark(args) -> dict:
    """Runs every case; returns the JSON-ready result."""
    from molstyle.bench.progress import Progress
    from molstyle.bench.sampler import measure_styles
    from molstyle.bench.stats import summarize
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context, renderer_name
    from molstyle.style.loader import load_style

    size = parse_size(args.size)
    molecules = cases.molecule_cases(args.molecules or list(cases.MOLECULES))
    only = tuple(args.styles or ())
    names = cases.style_names(args.style, only)
    styles = {cases.style_label(n): _with_geometry(cases.load_case_style(n, load_style), args.geometry)
              for n in names}
    loaded = [(m, cases.read_molecule(m.path)) for m in molecules]
    schedules = [_schedule(args, molecule.n_atoms) for _, molecule in loaded]
    progress = Progress(sum((s.warmup + s.frames) * len(styles) for s in schedules),
                        enabled=not args.no_progress)
    ctx = headless_context()
    result = _header(args, size, renderer_name(ctx), list(styles))
    load_before = _load_average()
    try:
        for (case, molecule), schedule in zip(loaded, schedules):
            tick = _ticker(progress, case.name, (schedule.warmup + schedule.frames) * len(styles))
            samples = measure_styles(ctx, molecule, styles, size, schedule, tick)
            reference = samples[cases.REFERENCE_STYLE]
            for name, sample in samples.items():
                if sample.error or reference.error:
                    result["errors"].append({"molecule": case.name, "style": name,
                                             "error": sample.error or f"reference failed: {reference.error}"})
                    continue
                result["cases"].append({"molecule": case.name, "file": case.path.name,
                                        "atoms": molecule.n_atoms, "bonds": molecule.n_bonds,
                                        "style": name, **summarize(sample, reference)})
    finally:
        progress.close()
    result["host"]["load_average_before"] = load_before
    result["host"]["load_average_after"] = _load_average()
    return result


def _with_geometry(style, geometry):
    """The style with representation.geometry set (--geometry), or as it is."""
    if not getattr(style.representation, "geometry", None) or geometry is None:
        return style
    import dataclasses
    return dataclasses.replace(style, representation=dataclasses.replace(
        style.representation, geometry=geometry))


def _ticker(progress, molecule: str, planned: int):
    """Advances the bar per frame; shrinks it when a budget cuts the molecule short."""
    end = [progress.done + planned]

    def tick(style: str, left: int) -> None:
        progress.advance(f"{molecule} {style}")
        if progress.done + left < end[0]:
            progress.shrink(end[0] - progress.done - left)
            end[0] = progress.done + left
    return tick


def _schedule(args, atoms: int):
    from molstyle.bench.sampler import Schedule
    frames = args.large_frames if atoms > cases.LARGE_ATOMS else args.frames
    return Schedule(frames=max(1, frames), warmup=max(0, args.warmup), step_degrees=args.step,
                    budget_s=args.molecule_seconds,
                    min_frames=min(max(1, args.min_frames), max(1, frames)))


def _header(args, size, renderer: str, styles) -> dict:
    return {
        "benchmark": "fps",
        "created": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "renderer": renderer,
        "size": list(size),
        "frames": args.frames,
        "large_frames": args.large_frames,
        "large_atoms": cases.LARGE_ATOMS,
        "warmup": args.warmup,
        "molecule_seconds": args.molecule_seconds,
        "min_frames": args.min_frames,
        "step_degrees": args.step,
        "reference_style": cases.REFERENCE_STYLE,
        "styles": styles,
        "host": {"machine": platform.machine(), "cpus": os.cpu_count(), "python": platform.python_version()},
        "cases": [],
        "errors": [],
    }


def _load_average():
    try:
        return [round(v, 2) for v in os.getloadavg()]
    except OSError:
        return None


def _write_outputs(result: dict, args) -> None:
    report = _report()
    json_path = args.json
    csv_path = args.csv or (json_path.with_suffix(".csv") if json_path else None)
    plot_path = args.plot or (json_path.with_suffix(".png") if json_path else None)
    if json_path:
        report.write_json(result, json_path)
    if csv_path:
        report.write_csv(result, csv_path)
    if plot_path and result["cases"]:
        try:
            report.box_plot(result, plot_path)
        except ImportError:
            print("bench: no box plot without matplotlib (pip install molstyle[bench])", file=sys.stderr)
            plot_path = None
    for path in (json_path, csv_path, plot_path):
        if path:
            print(f"wrote {path}", file=sys.stderr)


def _report():
    from molstyle.bench import report
    return report


def main(argv=None) -> int:
    import argparse
    from molstyle.errors import MolstyleError
    parser = argparse.ArgumentParser(prog="bench/fps.py", description=__doc__.splitlines()[0])
    add_arguments(parser)
    try:
        return run(parser.parse_args(argv))
    except MolstyleError as error:
        print(f"bench: error: {error}", file=sys.stderr)
        return 2
