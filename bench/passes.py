"""GPU time per pass (GL timer queries), median over a few frames, headless.

    python bench/passes.py molecules/caffeine.xyz default,advertisement,education
    python bench/passes.py molecules/4hhb.pdb advertisement --size 1024x768 --frames 5

Each style's frames turn the camera a little (3 degrees a frame); the first frame
(program compiles, first allocations) is dropped. The numbers are llvmpipe's
milliseconds per pass, exclusive of nested passes (molstyle/render/profiler.py),
so they add up to the frame's GPU time. The styles given render interleaved
(A B A B ...), so compare them within one call, by ratio, and read medians.
"""
import argparse
import statistics
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render.context import headless_context  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def pass_times(ctx, molecule, styles, size, frames=4, step_degrees=3.0):
    """{style: {pass: median ms}, with "total"} over `frames` frames after one warm-up
    frame, the styles' frames interleaved (sampler.interleaved) on the same views.
    This is the one tool that takes GL timer queries; FPS numbers never do."""
    from molstyle.bench.sampler import interleaved
    renderers = {name: Renderer(ctx, molecule, style, size=size, profile=True) for name, style in styles.items()}
    runs = {name: [] for name in renderers}

    def frame(name, renderer, view):
        renderer.set_view(view)
        renderer.render_frame()
        ctx.finish()
        runs[name].append(renderer.timer.results_ms())
        return 0.0
    try:
        interleaved(renderers, frame, frames, warmup=1, step_degrees=step_degrees)
    finally:
        for renderer in renderers.values():
            renderer.release()
    result = {}
    for name, measured in runs.items():
        measured = measured[1:]   # the warm-up frame: compiles, first allocations
        medians = {p: statistics.median(run.get(p) or 0.0 for run in measured) for p in measured[-1]}
        medians["total"] = statistics.median(sum(v or 0.0 for v in run.values()) for run in measured)
        result[name] = medians
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecule", type=Path)
    parser.add_argument("styles", help="comma-separated style names or paths")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=4)
    args = parser.parse_args(argv)
    ctx = headless_context()
    molecule = read_molecule(args.molecule)
    size = parse_size(args.size)
    styles = {name: load_style(name) for name in args.styles.split(",")}
    for name, times in pass_times(ctx, molecule, styles, size, args.frames).items():
        print(f"{args.molecule.name} {name}: " +
              ", ".join(f"{k} {v:.1f}" for k, v in times.items()), flush=True)


if __name__ == "__main__":
    main()
