"""What drawing atoms as point sprites costs or saves, and what the rule chooses.

    python bench/points.py [MOLECULE...] [--style ball-and-stick] [--frames 6] [--zoom 1,2,3,4] [--size 1024x768]

Per molecule and zoom, in one run, frame after frame on the same views (A B A B ...,
sampler.interleaved): the impostors with the atoms forced to quads and to point
sprites (render/impostors.py, use_points). Printed: the atoms' mean quad area in
pixels (what impostors.points_pay reads), the median frame of each
(render_frame() + ctx.finish(), wall clock), the median ratio of the same rounds,
and what the rule chooses.
"""
import argparse
import dataclasses
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench import cases  # noqa: E402
from molstyle.bench.sampler import interleaved  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def measure(ctx, molecule, style, size, zoom: float, frames: int) -> str:
    renderers = {}
    for label, points in (("quads", False), ("points", True)):
        renderer = Renderer(ctx, molecule, style, size=size, geometry="impostor")
        renderer._drawables.use_points = points
        renderers[label] = renderer

    def frame(label, renderer, view):
        base = renderer.resolved_view(view)
        renderer.set_view(dataclasses.replace(base, extent=base.extent / zoom))
        ctx.finish()
        start = time.perf_counter()
        renderer.render_frame()
        ctx.finish()
        return (time.perf_counter() - start) * 1000.0

    try:
        times = interleaved(renderers, frame, frames)
        drawables = renderers["quads"]._drawables
        drawables.use_points = None
        renderers["quads"].render_frame()
        frame_now = renderers["quads"].frame()
        pixels = drawables.atom_area * drawables._pixels_per_unit(frame_now) ** 2 / max(drawables.atom_count, 1)
        chosen = drawables.points
    finally:
        for renderer in renderers.values():
            renderer.release()
    ratio = statistics.median([p / q for p, q in zip(times["points"], times["quads"])])
    return (f"  zoom {zoom:g}: atom quads {pixels:6.1f} px, quads {statistics.median(times['quads']):7.1f} ms, "
            f"points {statistics.median(times['points']):7.1f} ms, points / quads {ratio:.2f}, rule: "
            f"{'points' if chosen else 'quads'}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", default=["9bhh"])
    parser.add_argument("--style", default="ball-and-stick")
    parser.add_argument("--frames", type=int, default=6)
    parser.add_argument("--zoom", default="1,2,3,4")
    parser.add_argument("--size", type=parse_size, default=(1024, 768))
    args = parser.parse_args(argv)
    ctx = headless_context()
    style = cases.load_case_style(args.style, load_style)
    print(f"renderer: {renderer_name(ctx)}; {args.style}, {args.size[0]}x{args.size[1]}")
    for name in args.molecules:
        molecule = cases.read_molecule(cases.find_molecule(name).path)
        print(f"{name}: {molecule.n_atoms} atoms", flush=True)
        for zoom in (float(z) for z in args.zoom.split(",")):
            print(measure(ctx, molecule, style, args.size, zoom, args.frames), flush=True)


if __name__ == "__main__":
    main()
