"""Frames per second while interacting (adaptive resolution) and at full quality.

    python bench/interactive.py [MOLECULE ...] [--styles default,...] [--json OUT]

What the window does during a drag, without the window: the view turns a little
every frame, AdaptiveResolution (molstyle/window/adaptive.py) picks the render
scale from the measured frame times, the renderer is told the view moves
(Renderer.set_interacting: the effects' moving variants), and each frame is
presented, upscaled, into a full-size target (as onto the screen) and finished.
Every built-in stylesheet (stylesheets/*.json) unless --styles names some. After the warm-up frames
let the scale settle, `--frames` frames are timed; then as many at full quality
(scale 1, the frame the window draws when the view stops). Both in one run, per
style, interleaved per round so machine drift hits both alike; with --culling
on,off the two renderers' frames interleave too (A B A B ...).
"""
import argparse
import datetime
import itertools
import json
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench import cases  # noqa: E402
from molstyle.bench.sampler import framed  # noqa: E402



def builtin_styles() -> list:
    """Every stylesheet the package ships (stylesheets/*.json), by name."""
    from molstyle.style.sources import builtin_names
    return builtin_names()


def timed(ctx, renderer, target, scale, antialias="off") -> float:
    renderer.set_render_scale(scale)
    renderer.set_interacting(scale < 1.0)    # as the window does (window/app.py: draw)
    # FXAA: "window" as the window draws it (full frames; a reduced one is anti-aliased
    # by the upscale), "always" on every frame (the window before issue 15), "off" none
    renderer.antialias = antialias == "always" or (antialias == "window" and scale >= 1.0)
    start = time.perf_counter()
    renderer.present(renderer.render_frame(), target)
    ctx.finish()
    return time.perf_counter() - start


class Variant:
    """One renderer under its own adaptive resolution, with the times it measured."""

    def __init__(self, ctx, renderer, args, antialias="off"):
        from molstyle.window.adaptive import AdaptiveResolution
        self.renderer, self.antialias = renderer, antialias
        self.adaptive = AdaptiveResolution(budget_s=1.0 / args.target_fps, settle_s=1e9)
        self.texture = ctx.texture(renderer.size, 4)
        self.target = ctx.framebuffer(color_attachments=[self.texture])
        self.moving, self.still, self.scales = [], [], []

    def frame(self, ctx, view, measured: bool) -> None:
        """One dragged frame at the adaptive scale, then (measured) one at full quality."""
        # the turn on the framing of the first view, as the window keeps it (no refit a frame)
        self.renderer.set_view(framed(self.renderer, view))
        if not measured:   # warm-up: short drags and rests, each rest a full frame the policy learns from
            self.adaptive.frame_done(1.0, timed(ctx, self.renderer, self.target, 1.0, self.antialias), 0.0)
        self.adaptive.view_changed(0.0)
        scale = self.adaptive.scale_for_frame(0.0)
        seconds = timed(ctx, self.renderer, self.target, scale, self.antialias)
        self.adaptive.frame_done(scale, seconds, 0.0)
        if measured:
            self.moving.append(seconds * 1000.0)
            self.scales.append(scale)
            self.still.append(timed(ctx, self.renderer, self.target, 1.0, self.antialias) * 1000.0)

    def summary(self) -> dict:
        from molstyle.bench.stats import spread
        moving_ms, still_ms = spread(self.moving), spread(self.still)
        return {"interactive_ms": moving_ms, "interactive_fps": 1000.0 / moving_ms["median"],
                "scale_median": sorted(self.scales)[len(self.scales) // 2], "scales": self.scales,
                "full_ms": still_ms, "full_fps": 1000.0 / still_ms["median"]}

    def release(self) -> None:
        self.target.release()
        self.texture.release()
        self.renderer.release()


def measure(ctx, variants, args) -> None:
    """Every variant's frames interleaved (A B A B ...) on the same views."""
    from molstyle.bench.sampler import view_for
    for i in range(args.warmup + args.frames):
        view = view_for(i, args.step)
        for variant in variants.values():
            variant.frame(ctx, view, measured=i >= args.warmup)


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
    # the process's shared context (render/context.py): never released by its users
    for name in args.molecules:
        case = cases.find_molecule(name)
        molecule = cases.read_molecule(case.path)
        for style_name in args.styles.split(","):
            style = load_style(style_name)
            variants = {}
            try:
                for key in itertools.product(args.culling.split(","), args.antialias.split(",")):
                    renderer = Renderer(ctx, molecule, style, size=size, geometry=args.geometry,
                                        culling=key[0] == "on")   # variants interleaved, same run
                    variants[key] = Variant(ctx, renderer, args, antialias=key[1])
                measure(ctx, variants, args)
                rows = {c: {**v.summary(), "geometry": v.renderer.geometry_mode()} for c, v in variants.items()}
            finally:
                for variant in variants.values():
                    variant.release()
            for (culling, antialias), row in rows.items():
                row.update(molecule=case.path.name, atoms=molecule.n_atoms, style=style_name, culling=culling,
                           antialias=antialias)
                result["cases"].append(row)
                print(f"{case.path.name:14s} {style_name:16s} {row['geometry']:8s} culling {culling:3s} "
                      f"fxaa {antialias:6s} "
                      f"interactive {row['interactive_fps']:6.1f} fps (scale {row['scale_median']:.3f})   "
                      f"full {row['full_fps']:6.2f} fps", file=sys.stderr, flush=True)
    result["load_average"] = [round(v, 2) for v in os.getloadavg()]
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="bench/interactive.py", description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", default=["4hhb"], help="reference-set names or files")
    parser.add_argument("--styles", default=None, help="comma-separated; default: every built-in style")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None)
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--culling", default="on", help="on, off or on,off (both, in one run)")
    parser.add_argument("--antialias", default="off",
                        help="FXAA: off, window (full frames only, as the window), always; or a list, interleaved")
    parser.add_argument("--target-fps", type=float, default=30.0, help="the interactive frame budget")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=6, help="frames for the scale to settle")
    parser.add_argument("--step", type=float, default=2.0)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    args.styles = args.styles or ",".join(builtin_styles())
    result = run(args)
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
