"""GPU time per pass (GL timer queries), median over a few frames, headless.

    python bench/passes.py molecules/caffeine.xyz default,advertisement,education
    python bench/passes.py molecules/4hhb.pdb advertisement --size 1024x768 --frames 5

Each style's frames turn the camera a little (3 degrees a frame); the first frame
(program compiles, first allocations) is dropped. The numbers are llvmpipe's
milliseconds per pass, exclusive of nested passes (molstyle/render/profiler.py),
so they add up to the frame's GPU time. On a shared machine run what you compare
in one call, interleaved, and read medians.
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
from molstyle.providers.camera import View, rotation_matrix  # noqa: E402
from molstyle.render.context import headless_context  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def pass_times(ctx, molecule, style, size, frames=4, step_degrees=3.0):
    """{pass: median ms} over `frames` frames after one warm-up frame, and the total."""
    renderer = Renderer(ctx, molecule, style, size=size, profile=True)
    runs = []
    try:
        for i in range(frames + 1):
            renderer.set_view(View(rotation=rotation_matrix(0, i * step_degrees, 0)))
            renderer.render_frame()
            ctx.finish()
            if i > 0:
                runs.append(renderer.timer.results_ms())
    finally:
        renderer.release()
    medians = {name: statistics.median(run.get(name) or 0.0 for run in runs) for name in runs[-1]}
    medians["total"] = statistics.median(sum(v or 0.0 for v in run.values()) for run in runs)
    return medians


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
    for name in args.styles.split(","):
        times = pass_times(ctx, molecule, load_style(name), size, args.frames)
        print(f"{args.molecule.name} {name}: " +
              ", ".join(f"{k} {v:.1f}" for k, v in times.items()), flush=True)


if __name__ == "__main__":
    main()
