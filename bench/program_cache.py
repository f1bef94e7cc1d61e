"""render_array in a loop, with the context's shared program cache and without, interleaved.

    python bench/program_cache.py [molecules/caffeine.xyz] [--style default] [--size 256x256] [--rounds 10]

Each round renders once with every Renderer compiling its own programs (the old
behaviour: `Renderer.share_programs = False`) and once sharing the context's
cache (render/programs.py), in alternating order, so machine drift hits both
alike. Prints the medians and the per-round ratio (own / shared).
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.headless import render_array  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def timed(ctx, molecule, style, size, shared: bool) -> float:
    Renderer.share_programs = shared
    try:
        start = time.perf_counter()
        render_array(molecule, style, size=size, ctx=ctx)
        return (time.perf_counter() - start) * 1000.0
    finally:
        Renderer.share_programs = True


def compare(ctx, molecule, style, size, rounds: int):
    """{'own': [ms], 'shared': [ms]}, one of each per round, order alternating."""
    timed(ctx, molecule, style, size, True)    # the shared cache's one compile, not measured
    times = {"own": [], "shared": []}
    for i in range(rounds):
        for shared in ((False, True) if i % 2 == 0 else (True, False)):
            times["shared" if shared else "own"].append(timed(ctx, molecule, style, size, shared))
    return times


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecule", nargs="?", type=Path, default=REPO / "molecules" / "caffeine.xyz")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="256x256")
    parser.add_argument("--rounds", type=int, default=10)
    args = parser.parse_args(argv)
    ctx = headless_context()
    times = compare(ctx, read_molecule(args.molecule), load_style(args.style), parse_size(args.size), args.rounds)
    ratios = [a / b for a, b in zip(times["own"], times["shared"])]
    print(f"renderer: {renderer_name(ctx)}; {args.molecule.name} {args.style} {args.size}, {args.rounds} rounds")
    for name, values in times.items():
        print(f"  {name:6s} median {statistics.median(values):7.1f} ms per render_array")
    print(f"  own/shared per round: median {statistics.median(ratios):.2f} "
          f"(min {min(ratios):.2f}, max {max(ratios):.2f})")


if __name__ == "__main__":
    main()
