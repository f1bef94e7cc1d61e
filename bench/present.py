"""The present pass of a frame drawn at a reduced scale: bilinear vs depth-aware, interleaved.

    python bench/present.py [molecules/4hhb.pdb] [--style default] [--size 1024x768] [--scale 0.5]

Renders one frame at the scale, then presents it onto a full-size target again
and again, alternating the two filters: the time per present (wall clock,
ctx.finish() before and after) and the median ratio of the same rounds. Then
whole moving frames (the view turning 2 degrees a frame: render_frame at the
scale + present), alternating the filters, as the window draws while dragging.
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
from molstyle.providers.camera import View, rotation_matrix  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402


def present_ms(ctx, renderer, texture, target, edge_aware: bool) -> float:
    renderer.presenter.edge_aware = edge_aware
    ctx.finish()
    start = time.perf_counter()
    renderer.present(texture, target)
    ctx.finish()
    return (time.perf_counter() - start) * 1000.0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecule", nargs="?", type=Path, default=REPO / "molecules" / "4hhb.pdb")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--scale", type=float, default=0.5)
    parser.add_argument("--rounds", type=int, default=20)
    args = parser.parse_args(argv)
    ctx, size = headless_context(), parse_size(args.size)
    renderer = Renderer(ctx, read_molecule(args.molecule), load_style(args.style), size=size)
    screen = ctx.texture(size, 4)
    target = ctx.framebuffer(color_attachments=[screen])
    renderer.set_render_scale(args.scale)
    frame_start = time.perf_counter()
    texture = renderer.render_frame()
    ctx.finish()
    frame_ms = (time.perf_counter() - frame_start) * 1000.0
    times = {True: [], False: []}
    for i in range(args.rounds + 1):
        for aware in ((True, False) if i % 2 else (False, True)):
            ms = present_ms(ctx, renderer, texture, target, aware)
            if i > 0:
                times[aware].append(ms)
    print(f"renderer: {renderer_name(ctx)}; {args.molecule.name} {args.style} {args.size} "
          f"at scale {args.scale} (its frame {frame_ms:.1f} ms, first, with compiles)")
    for aware, name in ((False, "bilinear"), (True, "depth-aware")):
        print(f"  present {name:12s} median {statistics.median(times[aware]):6.2f} ms")
    ratios = [a / b for a, b in zip(times[True], times[False])]
    print(f"  depth-aware / bilinear per round: median {statistics.median(ratios):.2f}")
    moving = {True: [], False: []}
    for i in range(args.rounds // 2 + 2):
        for aware in ((True, False) if i % 2 else (False, True)):
            renderer.presenter.edge_aware = aware
            renderer.set_view(View(rotation=rotation_matrix(0, i * 2.0, 0)))
            start = time.perf_counter()
            renderer.present(renderer.render_frame(), target)
            ctx.finish()
            if i >= 2:
                moving[aware].append((time.perf_counter() - start) * 1000.0)
    for aware, name in ((False, "bilinear"), (True, "depth-aware")):
        median = statistics.median(moving[aware])
        print(f"  moving frame + present, {name:12s} median {median:6.1f} ms  {1000.0 / median:5.1f} FPS")
    renderer.release()
    target.release()
    screen.release()


if __name__ == "__main__":
    main()
