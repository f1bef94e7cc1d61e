"""Time of the edgePost pass alone, variants and floors interleaved on the same frame.

    python bench/edge_cost.py molecules/c60.xyz molecules/water.xyz --against b4869e6
    python bench/edge_cost.py molecules/4hhb.pdb --style illustrative --against b4869e6

One renderer per molecule renders the style once (education by default); then
only the edgePost pass runs, many times, with the same input, output and region
the post chain gives it (its region grown by the reach of the effects before
it), with the chain's fill of the output outside the region. Each run is timed
on the wall clock between two glFinish: llvmpipe's GL_TIME_ELAPSED keeps, per
thread, the time of the last tile's begin command only, so a query around work
that one scene holds reads a fraction of it. Variants, round-robin in every
round so the machine's drift hits all:
  new     the pass as it is in this checkout;
  old     the pass of an older commit or another checkout's folder (`--against`:
          its Python pass module and its post/edge* shaders), when given;
and the floors, over the same region into the same output, what any pass that
reads those texels at every pixel pays on this rasteriser:
  clear   the chain's fill of the output outside the region, and a glFinish: no pass;
  copy    the colour copied (one RGBA8 fetch a pixel);
  depth   the five depth texels of the seed's cross read (centre and 4 neighbours);
  fetch   the old pass's texels (5 normal, 5 depth, the colour), nothing computed;
  tiles-copy, tiles-depth   this pass with the seed's tiles given the copy or
          the depth floor instead: the tiles' cost, and what is left to the seed;
  discard the one-pass seed on every pixel of the region, discarding first where
          the pixel's cross is background and its colour the output's fill (what
          llvmpipe is said to skip by 4x4 blocks).
Prints the median milliseconds of each, their ratios to `new`, and the median of
the ratios within a round (the machine's drift cancels), then each variant's
draws (a glFinish after each, in a second run).

With --frames, whole frames instead: one renderer (profile=True) per molecule
renders the style with the edge pass of each variant in turn (new, old, ...), the
view turning 3 degrees a round; per variant the median frame (wall, render_frame
plus glFinish) and the median of the edge instance's GL-timer milliseconds
(bench/passes.py's numbers: in a frame the query opens while the scene's work is
in flight, so it measures the pass).
"""
import argparse
import dataclasses
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from bench.effect_cost import RootedPrograms, effect_post, interleaved, old_pass, report, timed  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render import effects  # noqa: E402
from molstyle.render.region import grown  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.resources import shaders_dir  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

EFFECT, PASS_MODULE, PASS_CLASS, SHADERS = "edgePost", "molstyle/render/effects/edge.py", "EdgePass", ("edge",)

# The floors' fragment shaders (bench only: what the pass's reads cost, no result).
_CROSS = """
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_depth, 0) - 1;
    const ivec2 CROSS[5] = ivec2[5](ivec2(0), ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
"""
FLOORS = {
    "depth": """#version 300 es
precision highp float;
uniform sampler2D t_depth;
out vec4 o_color;
void main() {""" + _CROSS + """
    float sum = 0.0;
    for (int k = 0; k < 5; ++k) sum += texelFetch(t_depth, clamp(pixel + CROSS[k], ivec2(0), last), 0).r;
    o_color = vec4(sum * 0.2);
}
""",
    "fetch": """#version 300 es
precision highp float;
uniform sampler2D t_depth;
uniform sampler2D t_normal;
uniform sampler2D t_color;
out vec4 o_color;
void main() {""" + _CROSS + """
    vec4 sum = vec4(0.0);
    for (int k = 0; k < 5; ++k) {
        ivec2 at = clamp(pixel + CROSS[k], ivec2(0), last);
        sum += texelFetch(t_normal, at, 0) + texelFetch(t_depth, at, 0).r;
    }
    o_color = texelFetch(t_color, pixel, 0) + sum * 1e-3;
}
""",
}


def discard_seed(seed: str) -> str:
    """edge_seed.frag (INK) made a full-screen pass that discards background crosses."""
    early = """
    vec4 kept = texelFetch(t_color, pixel, 0);
    float around = here.a;
    for (int k = 0; k < 4; ++k) {
        ivec2 step = k == 0 ? ivec2(1, 0) : k == 1 ? ivec2(-1, 0) : k == 2 ? ivec2(0, 1) : ivec2(0, -1);
        around += texelFetch(t_normal, clamp(pixel + step, ivec2(0), last), 0).a;
    }
    if (around == 0.0 && all(lessThan(abs(kept - u_background), vec4(0.5 / 255.0)))) discard;
"""
    anchor = "    vec4 here = texelFetch(t_normal, pixel, 0);\n"
    text = seed.replace(anchor, anchor + early)
    return text.replace("void main() {", "uniform vec4 u_background;\n\nvoid main() {")


class FloorPass:
    """A floor: one pass over the pass's region reading `textures` (PostFrame names);
    no fragment: the chain's fill outside the region only."""

    def __init__(self, fragment=None, textures=(), defines=None):
        self.fragment, self.textures, self.defines = fragment, textures, defines

    def reach(self, post, properties):
        return effects.effect_pass(EFFECT)().reach(post, properties)   # the same region as the pass

    def run(self, post, properties):
        if self.fragment is not None:
            declared = effects.effect_pass(EFFECT).declaration.uniforms(properties)
            r, g, b = (c / 255.0 for c in post.camera.bgcolor)
            post.draw(post.program(self.fragment, self.defines), post.output,
                      {name: getattr(post, name) for name in self.textures},
                      {**declared, "u_line_opacity": 1.0, "u_background": (r, g, b, 0.0)})


def tiled_floor(fragment: str):
    """This checkout's pass, its seed tiles drawn with a floor's fragment instead."""
    cls = effects.effect_pass(EFFECT)
    return type(f"Tiled{Path(fragment).stem}", (cls,), {"seed": (fragment, {})})()


def floor_programs(ctx, scratch: Path):
    """The shaders of this checkout plus the floors' (post/floor_<name>.frag)."""
    root = scratch / "floors"
    shutil.copytree(shaders_dir(), root)
    for name, text in FLOORS.items():
        (root / "post" / f"floor_{name}.frag").write_text(text)
    (root / "post" / "floor_discard.frag").write_text(discard_seed((root / "post" / "edge_seed.frag").read_text()))
    return RootedPrograms(ctx, root)


def measure(ctx, path: Path, style, size, rounds: int, repeat: int, variants, floors) -> dict:
    renderer = Renderer(ctx, read_molecule(path), style, size=size)
    try:
        renderer.render_frame()
        post, properties, region, new = effect_post(renderer, EFFECT)
        passes = {"new": (new, post.programs), **variants,
                  "clear": (FloorPass(), floors),
                  "copy": (FloorPass("post/copy.frag", ("color",)), floors),
                  "depth": (FloorPass("post/floor_depth.frag", ("depth",)), floors),
                  "fetch": (FloorPass("post/floor_fetch.frag", ("depth", "normal", "color")), floors)}
        passes["discard"] = (FloorPass("post/floor_discard.frag", ("depth", "normal", "color"), {"INK": True}),
                             floors)
        if hasattr(new, "seed"):
            passes["tiles-copy"] = (tiled_floor("post/edge_keep.frag"), floors)
            passes["tiles-depth"] = (tiled_floor("post/floor_depth.frag"), floors)
        result = interleaved(passes, lambda name, variant: timed(
            ctx, dataclasses.replace(post, programs=variant[1]), properties, region, variant[0], repeat), rounds)
        return result, grown(region, new.reach(post, properties), post.size)
    finally:
        renderer.release()


def frames(ctx, path: Path, style, size, rounds: int, variants) -> dict:
    """{variant: {"frame": wall ms, <edge instance>: GL ms}} over `rounds` frames each."""
    from molstyle.bench.sampler import view_for
    renderer = Renderer(ctx, read_molecule(path), style, size=size, profile=True)
    try:
        renderer.render_frame()
        chain = renderer._chain
        index = [r.shader.name for r in chain.resolved].index(EFFECT)
        instance = chain.resolved[index].instance
        passes = {"new": (chain.effects[index], chain.programs), **variants}
        times = {name: [] for name in passes}
        for round_index in range(rounds + 1):
            renderer.set_view(view_for(round_index, 3.0))
            for name, (effect, programs) in passes.items():
                chain.effects[index], chain.programs = effect, programs
                ctx.finish()
                start = time.perf_counter()
                renderer.render_frame()
                ctx.finish()
                wall = (time.perf_counter() - start) * 1e3
                if round_index:
                    times[name].append({"frame": wall, instance: renderer.timer.results_ms().get(instance) or 0.0})
        chain.effects[index], chain.programs = passes["new"]
        return {name: {k: statistics.median(run[k] for run in runs) for k in runs[0]}
                for name, runs in times.items()}
    finally:
        renderer.release()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecules", type=Path, nargs="+")
    parser.add_argument("--style", default="education")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--repeat", type=int, default=1, help="runs back to back per timing")
    parser.add_argument("--frames", action="store_true", help="time whole frames (and the pass's GL timer)")
    parser.add_argument("--against", action="append", default=[],
                        help="a commit or checkout folder whose edgePost pass to time beside this one")
    args = parser.parse_args(argv)
    from molstyle.render.context import headless_context
    ctx = headless_context()
    size, style = parse_size(args.size), load_style(args.style)
    with tempfile.TemporaryDirectory() as scratch:
        variants = {}
        for index, against in enumerate(args.against):
            variants["old" if index == 0 else f"old{index + 1}"] = old_pass(
                ctx, against, Path(scratch), EFFECT, PASS_MODULE, PASS_CLASS, SHADERS)
        floors = floor_programs(ctx, Path(scratch))
        for path in args.molecules:
            if args.frames:
                ms = frames(ctx, path, style, size, args.rounds, variants)
                print(f"{path.name} {args.style} {args.size} frames (median of {args.rounds}): " + "; ".join(
                    f"{name} " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items()) for name, parts in ms.items()),
                    flush=True)
                continue
            ms, region = measure(ctx, path, style, size, args.rounds, args.repeat, variants, floors)
            report(f"{path.name} {args.style} {args.size} {EFFECT} wall ms a run (median of {args.rounds}, "
                   f"region {region or 'whole screen'})", ms)


if __name__ == "__main__":
    main()
