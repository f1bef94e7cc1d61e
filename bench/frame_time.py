"""First frame-time benchmark: median ms/frame per molecule in one style, headless.

    python bench/frame_time.py [--style default] [--size 1024x768] [--frames 20]

The camera turns a fixed angle per frame; ctx.finish() closes every frame so the
time is the GPU's (llvmpipe's) as well as ours. Report the medians, not a limit.
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.providers.camera import View, rotation_matrix  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

MOLECULES = [REPO / "molecules" / "caffeine.xyz", REPO / "molecules" / "4hhb.pdb",
             REPO.parent / "shared" / "molecules" / "9bhh.cif.gz"]


def frame_times(ctx, molecule, style, size, frames, warmup=3, step_degrees=2.0):
    renderer = Renderer(ctx, molecule, style, size=size)
    times = []
    for i in range(warmup + frames):
        renderer.set_view(View(rotation=rotation_matrix(0, i * step_degrees, 0)))
        start = time.perf_counter()
        renderer.render_frame()
        ctx.finish()
        if i >= warmup:
            times.append((time.perf_counter() - start) * 1000.0)
    renderer.release()
    return times


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("molecules", nargs="*", type=Path, default=MOLECULES)
    args = parser.parse_args(argv)
    ctx = headless_context()
    style = load_style(args.style)
    size = parse_size(args.size)
    print(f"renderer: {renderer_name(ctx)}; style {args.style}; {size[0]}x{size[1]}; {args.frames} frames")
    for path in args.molecules:
        molecule = read_molecule(path)
        times = frame_times(ctx, molecule, style, size, args.frames)
        q1, median, q3 = statistics.quantiles(times, n=4)
        print(f"{path.name:24s} {molecule.n_atoms:7d} atoms  median {median:8.1f} ms/frame"
              f"  (quartiles {q1:.1f}-{q3:.1f})  {1000.0 / median:6.1f} FPS")


if __name__ == "__main__":
    main()
