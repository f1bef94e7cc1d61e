"""Frames per second while interacting (adaptive resolution) and at full quality.

    python bench/interactive.py [MOLECULE ...] [--styles default,...] [--json OUT]

What the window does during a drag, without the window: the view turns a little
every frame, AdaptiveResolution (molstyle/window/adaptive.py) picks the render
scale from the measured frame times, and each frame is presented, upscaled, into
a full-size target (as onto the screen) and finished. After the warm-up frames
let the scale settle, `--frames` frames are timed; then as many at full quality
(scale 1, the frame the window draws when the view stops). Both in one run, per
style, interleaved per round so machine drift hits both alike.
"""
import argparse
import dataclasses
import datetime
import json
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench import cases  # noqa: E402

BUILTIN_STYLES = ("default", "education", "education-dot", "education-hull", "scientific",
                  "advertisement")


def timed(ctx, renderer, target, scale) -> float:
    renderer.set_render_scale(scale)
    start = time.perf_counter()
    renderer.present(renderer.render_frame(), target)
    ctx.finish()
    return time.perf_counter() - start


def measure(ctx, renderer, args):
    from molstyle.bench.sampler import view_for
    from molstyle.bench.stats import spread
    from molstyle.window.adaptive import AdaptiveResolution
    adaptive = AdaptiveResolution(budget_s=1.0 / args.target_fps, settle_s=1e9)
    texture = ctx.texture(renderer.size, 4)
    target = ctx.framebuffer(color_attachments=[texture])
    moving, still, scales = [], [], []
    try:
        for i in range(args.warmup + args.frames):
            renderer.set_view(view_for(i, args.step))
            adaptive.view_changed(0.0)
            scale = adaptive.scale_for_frame(0.0)
            seconds = timed(ctx, renderer, target, scale)
            adaptive.frame_done(scale, seconds, 0.0)
            if i >= args.warmup:
                moving.append(seconds * 1000.0)
                scales.append(scale)
                still.append(timed(ctx, renderer, target, 1.0) * 1000.0)
    finally:
        target.release()
        texture.release()
    moving_ms, still_ms = spread(moving), spread(still)
    return {"interactive_ms": moving_ms, "interactive_fps": 1000.0 / moving_ms["median"],
            "scale_median": sorted(scales)[len(scales) // 2], "scales": scales,
            "full_ms": still_ms, "full_fps": 1000.0 / still_ms["median"]}


def run(args) -> dict:
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context, renderer_name
    from molstyle.render.renderer import Renderer
    from molstyle.style.loader import load_style
    size = parse_size(args.size)
    ctx = headless_context()
    result = {"benchmark": "interactive", "renderer": renderer_name(ctx), "size": list(size),
              "target_fps": args.target_fps, "geometry": args.geometry, "frames": args.frames,
              "created": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
              "cases": []}
    try:
        for name in args.molecules:
            case = cases.find_molecule(name)
            molecule = cases.read_molecule(case.path)
            for style_name in args.styles.split(","):
                style = load_style(style_name)
                for culling in args.culling.split(","):   # on, off: one after the other, same run
                    renderer = Renderer(ctx, molecule, style, size=size, geometry=args.geometry,
                                        culling=culling == "on")
                    try:
                        row = measure(ctx, renderer, args)
                    finally:
                        mode = renderer.geometry_mode()
                        renderer.release()
                    row.update(molecule=case.path.name, atoms=molecule.n_atoms, style=style_name,
                               geometry=mode, culling=culling)
                    result["cases"].append(row)
                    print(f"{case.path.name:14s} {style_name:15s} {mode:8s} culling {culling:3s} interactive "
                          f"{row['interactive_fps']:6.1f} fps (scale {row['scale_median']:.3f})   full "
                          f"{row['full_fps']:6.2f} fps", file=sys.stderr, flush=True)
    finally:
        ctx.release()
    result["load_average"] = [round(v, 2) for v in os.getloadavg()]
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="bench/interactive.py", description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", default=["4hhb"], help="reference-set names or files")
    parser.add_argument("--styles", default=",".join(BUILTIN_STYLES))
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None)
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--culling", default="on", help="on, off or on,off (both, in one run)")
    parser.add_argument("--target-fps", type=float, default=30.0, help="the interactive frame budget")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=6, help="frames for the scale to settle")
    parser.add_argument("--step", type=float, default=2.0)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    result = run(args)
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
