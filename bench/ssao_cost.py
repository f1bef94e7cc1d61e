"""GPU time of the ssaoPost pass alone, per draw, variants interleaved on the same frame.

    python bench/ssao_cost.py molecules/c60.xyz molecules/water.xyz --against b4869e6

One renderer per molecule renders the style once (advertisement by default);
then only the occlusion effect runs, many times, with the same input, output and
region the post chain gives it, each run with the chain's fill of the output
outside the region, from a finished GL to a finished GL: its wall milliseconds
(`total`: draws, clears and copies) and its GL timer query ("GL query"; the
query ends after ctx.finish(), see DrawTimes). Then each draw alone, by fragment
shader (a second run).
Variants, round-robin in every round so the machine's drift hits all:
  new     the pass as it is in this checkout, as a still frame;
  moving  the same while the view moves (`frame.interacting`: fewer taps);
  old     the pass of an older commit (`--against`: its Python pass module and
          its post/ssao* and post/blur_bilateral shaders from git), when given;
  half    a floor: one half-resolution pass over the region the occlusion covers
          that only fetches depth (what any half-resolution surface layout pays);
  copy    the floor: one full-resolution copy of the input over the region into
          the output, what any full-resolution post effect (the blend) pays.
Prints the median milliseconds of each, the ratios to `new` (of the medians, and
the median of the ratios within a round), and each variant's draws. The machine
is shared: read ratios within one run.
"""
import argparse
import dataclasses
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from bench.dof_cost import CopyPass, _RootedPrograms, _git_show  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render import effects  # noqa: E402
from molstyle.render.context import headless_context  # noqa: E402
from molstyle.render.postchain import PostChain, PostFrame  # noqa: E402
from molstyle.render.region import grown  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.render.targets import half_size  # noqa: E402
from molstyle.resources import shaders_dir  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

PASS_MODULE = "molstyle/render/effects/ssao.py"
SHADERS = ("ssao", "blur_bilateral")   # prefixes of the pass's shaders in shaders/post/


def old_pass(ctx, commit: str, scratch: Path):
    """The ssaoPost pass object of `commit`, and its programs (its shaders from git)."""
    root = scratch / "shaders"
    shutil.copytree(shaders_dir(), root)
    names = subprocess.run(["git", "-C", str(REPO), "ls-tree", "--name-only", commit, "shaders/post/"],
                           check=True, capture_output=True, text=True).stdout.split()
    for name in (n for n in names if Path(n).name.startswith(SHADERS)):
        (root / "post" / Path(name).name).write_text(_git_show(commit, name))
    namespace = {"__name__": "ssao_old"}
    declaration = effects.effect_pass("ssaoPost").declaration   # imports every pass module first
    saved = effects.register_pass
    effects.register_pass = lambda name: (lambda cls: setattr(cls, "declaration", declaration) or cls)
    try:
        exec(compile(_git_show(commit, PASS_MODULE), f"{commit}:{PASS_MODULE}", "exec"), namespace)
    finally:
        effects.register_pass = saved
    cls = next(v for v in namespace.values() if isinstance(v, type) and v.__name__ == "SSAOPass")
    return cls(), _RootedPrograms(ctx, root)


class HalfDepthPass:
    """A floor: one half-resolution pass that fetches depth only, over the region
    grown as far as the occlusion's surface layout covers, into a one-float target
    (post/copy.frag reading the depth texture; its one bilinear read per texel)."""

    def __init__(self, grow: float):
        self.grow = grow

    def reach(self, post, properties):
        return 0

    def run(self, post, properties):
        _, fbo = post.scratch.get("floor-half-depth", half_size(post.size), components=1, dtype="f4")
        post.draw(post.program("post/copy.frag"), fbo, {"color": post.depth}, grow=self.grow)


class _MovingFrame:
    """The frame with `interacting` set, whether or not render/frame.py has the field yet."""
    interacting = True

    def __init__(self, frame):
        self._frame = frame

    def __getattr__(self, name):
        return getattr(self._frame, name)


class Moving:
    """The pass run on the frame as it is while the view moves."""

    def __init__(self, effect):
        self.effect = effect

    def reach(self, post, properties):
        return self.effect.reach(post, properties)

    def run(self, post, properties):
        self.effect.run(dataclasses.replace(post, frame=_MovingFrame(post.frame)), properties)


class DrawTimes:
    """Wall milliseconds of every draw of a pass (from a finished GL to the draw's end
    of rasterisation), by fragment shader. Not GL timer queries: llvmpipe rasterises a
    draw when its target is next read or flushed, so a query that ends at the draw
    call measures ~0 (a copy alone: 0.03 ms) and the next draw's query gets it; and
    with ctx.finish() inside, its queries put a full-region copy at 0.2 ms where the
    wall clock has 4 ms (and a clear at 2 ms where the wall clock has 0.2)."""

    def __init__(self, ctx, names):
        self.ctx, self.names, self.ms, self._draw = ctx, names, {}, PostFrame.draw

    def __enter__(self):
        ctx, ms, draw, names = self.ctx, self.ms, self._draw, self.names

        def timed_draw(post, program, target, textures, uniforms=None, grow=None):
            ctx.finish()
            start = time.perf_counter()
            draw(post, program, target, textures, uniforms, grow)
            ctx.finish()
            name = names.get(program.glo, "?")
            ms[name] = ms.get(name, 0.0) + (time.perf_counter() - start) * 1e3
        PostFrame.draw = timed_draw
        return self

    def __exit__(self, *exc):
        PostFrame.draw = self._draw


def program_names(*caches) -> dict:
    """{program.glo: fragment shader stem (with its defines)} of the caches' programs."""
    names = {}
    for cache in caches:
        for key, program in cache._programs.items():
            defines = "".join(f" {k}" for k in dict(key[2] or ()) if k not in ("FRAGMENT_SHADER", "VERTEX_SHADER"))
            names[program.glo] = Path(key[1]).stem + defines
    return names


def timed(ctx, query, post, properties, region, effect) -> dict:
    """{"total": wall ms, "GL query": its timer query's ms, <fragment>: wall ms per
    draw kind} of one run of `effect` with the chain's fill of the output outside
    the region, as the chain runs it, ending at a finished GL."""
    post.region = grown(region, effect.reach(post, properties), post.size)
    ctx.finish()
    start = time.perf_counter()
    with query:
        if post.region is not None:
            PostChain._background(post.output, post.frame)
        effect.run(post, properties)
        ctx.finish()
    result = {"total": (time.perf_counter() - start) * 1e3, "GL query": query.elapsed / 1e6}
    with DrawTimes(ctx, program_names(post.programs)) as draws:
        effect.run(post, properties)
    result.update(draws.ms)
    return result


def ssao_post(renderer):
    """The chain's PostFrame, properties, input region and pass object of ssaoPost."""
    chain, frame = renderer._chain, renderer.last_frame
    gbuffer, region = frame.gbuffer, frame.region
    current = gbuffer.color
    for resolved, effect in zip(chain.resolved, chain.effects):
        post = PostFrame(frame, chain.ctx, chain.programs, chain.scratch, current,
                         gbuffer.target_for(gbuffer.other(current)), chain.vaos)
        if resolved.shader.name == "ssaoPost":
            return post, resolved.properties, region, effect
        region = grown(region, effect.reach(post, resolved.properties), post.size)
        current = gbuffer.other(current)
    raise SystemExit("the style has no ssaoPost effect")


def measure(ctx, path: Path, style, size, rounds: int, variants) -> dict:
    renderer = Renderer(ctx, read_molecule(path), style, size=size)
    try:
        renderer.render_frame()
        post, properties, region, new = ssao_post(renderer)
        reach = float(properties["radius"]) * post.size[1] + 4
        passes = {"new": (new, post.programs), **variants}
        passes["moving"] = (Moving(new), post.programs)
        passes["half"] = (HalfDepthPass(reach + 24), post.programs)
        passes["copy"] = (CopyPass(), post.programs)
        query = ctx.query(time=True)
        times = {name: [] for name in passes}
        for index in range(rounds + 1):
            for name, (effect, programs) in passes.items():
                ms = timed(ctx, query, dataclasses.replace(post, programs=programs), properties, region, effect)
                if index:   # round 0: compiles, first allocations
                    times[name].append(ms)
        result = {name: {k: statistics.median(run.get(k, 0.0) for run in runs) for k in runs[-1]}
                  for name, runs in times.items()}
        for name, runs in times.items():   # the ratio within each round: the machine's drift cancels
            result[name]["per-round ratio to new"] = statistics.median(
                run["total"] / new_run["total"] for run, new_run in zip(runs, times["new"]))
        return result
    finally:
        renderer.release()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecules", type=Path, nargs="+")
    parser.add_argument("--style", default="advertisement")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--against", help="a commit whose ssaoPost pass to time beside this one")
    args = parser.parse_args(argv)
    ctx = headless_context()
    size, style = parse_size(args.size), load_style(args.style)
    with tempfile.TemporaryDirectory() as scratch:
        variants = {}
        if args.against:
            variants["old"] = old_pass(ctx, args.against, Path(scratch))
        for path in args.molecules:
            ms = measure(ctx, path, style, size, args.rounds, variants)
            total = {k: v["total"] for k, v in ms.items()}
            print(f"{path.name} {args.style} {args.size} ssaoPost ms (median of {args.rounds}): " +
                  ", ".join(f"{k} {v:.2f}" for k, v in total.items()) + " | " +
                  ", ".join(f"{k}/new {v / total['new']:.2f}" for k, v in total.items() if k != "new"),
                  flush=True)
            for name, parts in ms.items():
                print(f"  {name}: " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items() if k != "total"))


if __name__ == "__main__":
    main()
