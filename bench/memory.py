"""CPU memory the renderer holds per atom, and its frame time, at a large atom count.

    python bench/memory.py [--atoms 1000000] [--geometry impostor] [--style default] [--frames 3]

The molecule (1crn tiled, as bench/scaling.py) is read first; then one Renderer
is built and draws two frames (the view turning), measured two ways:
  tracemalloc   Python and numpy allocations the renderer still holds after the
                frame (current) and at most while building (peak)
  RSS delta     the process's resident memory after minus before: with llvmpipe
                this includes the GL buffers and textures, which live in CPU memory
Both are divided by the atom count. Then --frames frames (the view turning 2
degrees a frame on one framing, as bench/scaling.py), render_frame() + ctx.finish() on the wall clock.
"""
import argparse
import gc
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench import cases  # noqa: E402
from molstyle.bench.sampler import framed  # noqa: E402
from molstyle.bench.tiling import copies_for, tiled  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.providers.camera import View, rotation_matrix  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def rss_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096


def measure(ctx, molecule, style, size, geometry: str, frames: int) -> dict:
    gc.collect()
    ctx.finish()
    before = rss_bytes()
    tracemalloc.start()
    renderer = Renderer(ctx, molecule, style, size=size, geometry=geometry)
    for i in range(2):   # the second frame is a steady one (culling decided, buffers settled)
        renderer.set_view(framed(renderer, View(rotation=rotation_matrix(0, 1.0 * i, 0))))
        renderer.render_frame()
        ctx.finish()
    gc.collect()
    current, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    after = rss_bytes()
    times = []
    try:
        for i in range(frames):
            renderer.set_view(framed(renderer, View(rotation=rotation_matrix(0, 2.0 * (i + 1), 0))))
            start = time.perf_counter()
            renderer.render_frame()
            ctx.finish()
            times.append((time.perf_counter() - start) * 1000.0)
    finally:
        renderer.release()
    atoms = molecule.n_atoms
    return {"atoms": atoms, "geometry": renderer.geometry_mode(), "traced_bytes_per_atom": current / atoms,
            "traced_peak_bytes_per_atom": peak / atoms, "rss_bytes_per_atom": (after - before) / atoms,
            "frame_ms": statistics.median(times) if times else None}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--atoms", type=int, default=1_000_000)
    parser.add_argument("--protein", default="1crn.pdb")
    parser.add_argument("--geometry", default="impostor")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=3)
    args = parser.parse_args(argv)
    ctx = headless_context()
    base = cases.read_molecule(cases.find_molecule(args.protein).path)
    molecule = tiled(base, copies_for(args.atoms, base))
    style = cases.load_case_style(args.style, load_style)
    result = measure(ctx, molecule, style, parse_size(args.size), args.geometry, args.frames)
    print(f"renderer: {renderer_name(ctx)}; {result['atoms']} atoms, {args.style}, {result['geometry']}, {args.size}")
    print(f"  renderer memory: tracemalloc {result['traced_bytes_per_atom']:.0f} B/atom held "
          f"(peak {result['traced_peak_bytes_per_atom']:.0f}), RSS delta {result['rss_bytes_per_atom']:.0f} B/atom")
    if result["frame_ms"] is not None:
        print(f"  frame: {result['frame_ms']:.0f} ms median of {args.frames} ({1000.0 / result['frame_ms']:.2f} FPS)")
    return result


if __name__ == "__main__":
    main()
