"""What the impostors' depth pre-pass costs or saves, and what the rule chooses.

    python bench/prepass.py [MOLECULE...] [--styles ball-and-stick,default] [--frames 8] [--zoom 1]

Per molecule and style, in one run, frame after frame on the same views (A B C D
A B C D ...): the impostors in one pass and with the pre-pass, each with the bond
rows of this tree (one quad a bond: `whole`) and split into their halves as
b4869e6 drew them (`halves`: instances.BondInstances.halves, two quads a bond).
Printed: the quads, their mean area in pixels and the overdraw the rule reads,
the median frame (render_frame() + ctx.finish(), wall clock) of each variant,
what impostors.prepass_pays chooses and b4869e6's rule chose. `--zoom` magnifies
(bigger quads, the same scene); a style `NAME:all` is NAME with its rules left out
(every atom in ball-and-stick, e.g. education's shadows on 9BHH's atoms).
"""
import argparse
import dataclasses
import statistics
import sys
import time
from contextlib import contextmanager
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench import cases  # noqa: E402
from molstyle.bench.sampler import interleaved  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.render import renderer as renderer_module  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

DEFAULT_MOLECULES = ("water", "c60", "nacl", "4hhb", "9bhh")


@contextmanager
def split_bonds():
    """Renderers built inside draw every bond row as its two halves (b4869e6's quads)."""
    original = renderer_module.build_geometry

    def halves(*args, **kwargs):
        geometry = original(*args, **kwargs)
        return dataclasses.replace(geometry, bonds={name: bonds.halves() for name, bonds in geometry.bonds.items()})

    renderer_module.build_geometry = halves
    try:
        yield
    finally:
        renderer_module.build_geometry = original


def b4869e6_rule(size, quads: int, overdraw: float, shadowed: bool) -> bool:
    """impostors.prepass_pays as b4869e6 had it: pixels of the target per quad."""
    return size[0] * size[1] >= quads and (shadowed or overdraw >= 1.45)


def variants(ctx, molecule, style, size):
    renderers = {}
    for bonds in ("whole", "halves"):
        for prepass in (False, True):
            if bonds == "halves":
                with split_bonds():
                    renderer = Renderer(ctx, molecule, style, size=size, geometry="impostor")
            else:
                renderer = Renderer(ctx, molecule, style, size=size, geometry="impostor")
            renderer._drawables.use_prepass = prepass
            renderers[f"{bonds} {'pre-pass' if prepass else 'one pass'}"] = renderer
    return renderers


def choices(renderers, size) -> dict:
    """The rules' inputs and choices at each renderer's first view."""
    found = {}
    for bonds in ("whole", "halves"):
        renderer = renderers[f"{bonds} one pass"]
        drawables, frame = renderer._drawables, renderer.frame()
        quads = sum(group.count for group in drawables.groups)
        found[bonds] = {"quads": quads, "quad_pixels": drawables.quad_pixels(frame),
                        "overdraw": drawables.overdraw(frame), "ours": drawables.prepass_pays(frame),
                        "b4869e6": b4869e6_rule(size, quads, drawables.overdraw(frame), bool(drawables.shadow_maps))}
    return found


def load(name: str):
    base, _, every = name.partition(":")
    style = cases.load_case_style(base, load_style)
    return dataclasses.replace(style, rules=()) if every == "all" else style


def timed_frame(ctx, zoom: float):
    def frame(_label, renderer, view) -> float:
        renderer.set_view(dataclasses.replace(view, zoom=zoom))
        start = time.perf_counter()
        renderer.render_frame()
        ctx.finish()
        return (time.perf_counter() - start) * 1000.0
    return frame


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", default=DEFAULT_MOLECULES)
    parser.add_argument("--styles", default="ball-and-stick,default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=8)
    parser.add_argument("--zoom", type=float, default=1.0)
    args = parser.parse_args(argv)
    size = parse_size(args.size)
    ctx = headless_context()
    print(f"renderer: {renderer_name(ctx)}; {args.size}, zoom {args.zoom}; median ms of {args.frames} "
          "interleaved frames")
    for name in args.molecules:
        molecule = cases.read_molecule(cases.find_molecule(name).path)
        for style_name in args.styles.split(","):
            renderers = variants(ctx, molecule, load(style_name), size)
            try:
                frame = timed_frame(ctx, args.zoom)
                times = interleaved(renderers, frame, args.frames, warmup=1)
                rule = choices(renderers, size)   # at the last view
            finally:
                for renderer in renderers.values():
                    renderer.release()
            ms = {label: statistics.median(values) for label, values in times.items()}
            print(f"{name} {style_name}:")
            for bonds in ("whole", "halves"):
                r = rule[bonds]
                one, pre = ms[f"{bonds} one pass"], ms[f"{bonds} pre-pass"]
                picked = "pre-pass" if r["ours" if bonds == "whole" else "b4869e6"] else "one pass"
                print(f"  {bonds:6s} {r['quads']:7d} quads, {r['quad_pixels']:8.1f} px a quad, overdraw "
                      f"{r['overdraw']:5.2f}: one pass {one:7.1f} ms, pre-pass {pre:7.1f} ms "
                      f"(pre/one {pre / one:4.2f}); rule ({'ours' if bonds == 'whole' else 'b4869e6'}): {picked}")
            old = ms["halves pre-pass" if rule["halves"]["b4869e6"] else "halves one pass"]
            new = ms["whole pre-pass" if rule["whole"]["ours"] else "whole one pass"]
            print(f"  chosen frame: b4869e6 {old:.1f} ms, ours {new:.1f} ms ({old / new:.2f}x)")


if __name__ == "__main__":
    main()
