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
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render import effects  # noqa: E402
from molstyle.render.glsl import preprocess  # noqa: E402
from molstyle.render.postchain import PostChain, PostFrame  # noqa: E402
from molstyle.render.programs import ProgramCache  # noqa: E402
from molstyle.render.region import grown  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.resources import shaders_dir  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

PASS_MODULE = "molstyle/render/effects/edge.py"
EFFECT = "edgePost"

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


class RootedPrograms(ProgramCache):
    """A program cache that reads the shaders from another folder."""

    def __init__(self, ctx, root: Path):
        super().__init__(ctx)
        self.root = root

    def _build(self, vertex, fragment, defines):
        vs = preprocess(self.root, vertex, {**defines, "VERTEX_SHADER": True})
        fs = preprocess(self.root, fragment, {**defines, "FRAGMENT_SHADER": True})
        return self.ctx.program(vertex_shader=vs.text, fragment_shader=fs.text)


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


def _source(against: str, path: str) -> str:
    """A file of a commit (git) or of another checkout (a folder)."""
    if Path(against).is_dir():
        return (Path(against) / path).read_text()
    return subprocess.run(["git", "-C", str(REPO), "show", f"{against}:{path}"], check=True,
                          capture_output=True, text=True).stdout


def _edge_shaders(against: str):
    if Path(against).is_dir():
        return [f"shaders/post/{p.name}" for p in (Path(against) / "shaders/post").glob("edge*")]
    names = subprocess.run(["git", "-C", str(REPO), "ls-tree", "--name-only", against, "shaders/post/"],
                           check=True, capture_output=True, text=True).stdout.split()
    return [n for n in names if Path(n).name.startswith("edge")]


def floor_programs(ctx, scratch: Path):
    """The shaders of this checkout plus the floors' (post/floor_<name>.frag)."""
    root = scratch / "floors"
    shutil.copytree(shaders_dir(), root)
    for name, text in FLOORS.items():
        (root / "post" / f"floor_{name}.frag").write_text(text)
    (root / "post" / "floor_discard.frag").write_text(discard_seed((root / "post" / "edge_seed.frag").read_text()))
    return RootedPrograms(ctx, root)


def old_pass(ctx, against: str, scratch: Path):
    """The edgePost pass object of `against`, and its programs (its edge shaders)."""
    root = scratch / f"old-{abs(hash(against))}"
    shutil.copytree(shaders_dir(), root)
    for stale in (root / "post").glob("edge*"):
        stale.unlink()
    for name in _edge_shaders(against):
        (root / "post" / Path(name).name).write_text(_source(against, name))
    namespace = {"__name__": "edge_old"}
    declaration = effects.effect_pass(EFFECT).declaration   # imports every pass module first
    saved = effects.register_pass
    effects.register_pass = lambda name: (lambda cls: setattr(cls, "declaration", declaration) or cls)
    try:
        exec(compile(_source(against, PASS_MODULE), f"{against}:{PASS_MODULE}", "exec"), namespace)
    finally:
        effects.register_pass = saved
    cls = next(v for v in namespace.values() if isinstance(v, type) and v.__name__ == "EdgePass")
    return cls(), RootedPrograms(ctx, root)


def edge_post(renderer):
    """The chain's PostFrame, properties, input region and pass of the first edgePost effect."""
    chain, frame = renderer._chain, renderer.last_frame
    gbuffer, region = frame.gbuffer, frame.region
    current = gbuffer.color
    for resolved, effect in zip(chain.resolved, chain.effects):
        post = PostFrame(frame, chain.ctx, chain.programs, chain.scratch, current,
                         gbuffer.target_for(gbuffer.other(current)), chain.vaos)
        if resolved.shader.name == EFFECT:
            return post, resolved.properties, region, effect
        region = grown(region, effect.reach(post, resolved.properties), post.size)
        current = gbuffer.other(current)
    raise SystemExit(f"the style has no {EFFECT} effect")


class DrawWall:
    """Wall time of every draw of a pass (a glFinish after each), by fragment shader:
    PostFrame.draw, and the pass's own `points` draws where it has them."""

    def __init__(self, ctx, effect):
        self.ctx, self.ms, self.effect = ctx, {}, effect

    def _timed(self, draw, name_of):
        ctx, ms = self.ctx, self.ms

        def timed_draw(*args, **kwargs):
            ctx.finish()
            start = time.perf_counter()
            draw(*args, **kwargs)
            ctx.finish()
            name = name_of(*args)
            ms[name] = ms.get(name, 0.0) + (time.perf_counter() - start) * 1e3
        return timed_draw

    def __enter__(self):
        self._draw = PostFrame.draw
        PostFrame.draw = self._timed(self._draw, lambda post, program, *rest: next(
            (Path(key[1]).stem for key, p in post.programs._programs.items() if p is program), "?"))
        self._points = getattr(self.effect, "points", None)
        if self._points is not None:
            self.effect.points = self._timed(self._points, lambda post, fragment, *rest: Path(fragment).stem + " points")
        return self

    def __exit__(self, *exc):
        PostFrame.draw = self._draw
        if self._points is not None:
            del self.effect.points


def timed(ctx, post, properties, region, effect, repeat: int) -> dict:
    """{"total": ms a run, <fragment>: ms per draw kind} of `effect`: `repeat` runs
    back to back between two glFinish, then one run a draw at a time."""
    post.region = grown(region, effect.reach(post, properties), post.size)
    ctx.finish()
    start = time.perf_counter()
    for _ in range(repeat):
        if post.region is not None:
            PostChain._background(post.output, post.frame)   # as the chain does first
        effect.run(post, properties)
    ctx.finish()
    result = {"total": (time.perf_counter() - start) * 1e3 / repeat}
    with DrawWall(ctx, effect) as draws:
        effect.run(post, properties)
    result.update(draws.ms)
    return result


def measure(ctx, path: Path, style, size, rounds: int, repeat: int, variants, floors) -> dict:
    renderer = Renderer(ctx, read_molecule(path), style, size=size)
    try:
        renderer.render_frame()
        post, properties, region, new = edge_post(renderer)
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
        times = {name: [] for name in passes}
        for index in range(rounds + 1):
            for name, (effect, programs) in passes.items():
                ms = timed(ctx, dataclasses.replace(post, programs=programs), properties, region, effect, repeat)
                if index:   # round 0: compiles, first allocations
                    times[name].append(ms)
        result = {name: {k: statistics.median(run.get(k, 0.0) for run in runs) for k in runs[-1]}
                  for name, runs in times.items()}
        for name, runs in times.items():   # the ratio within each round: the machine's drift cancels
            result[name]["per-round ratio to new"] = statistics.median(
                run["total"] / new_run["total"] for run, new_run in zip(runs, times["new"]))
        result["region"] = grown(region, new.reach(post, properties), post.size)
        return result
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
            variants["old" if index == 0 else f"old{index + 1}"] = old_pass(ctx, against, Path(scratch))
        floors = floor_programs(ctx, Path(scratch))
        for path in args.molecules:
            if args.frames:
                ms = frames(ctx, path, style, size, args.rounds, variants)
                print(f"{path.name} {args.style} {args.size} frames (median of {args.rounds}): " + "; ".join(
                    f"{name} " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items()) for name, parts in ms.items()),
                    flush=True)
                continue
            ms = measure(ctx, path, style, size, args.rounds, args.repeat, variants, floors)
            region = ms.pop("region")
            total = {k: v["total"] for k, v in ms.items()}
            print(f"{path.name} {args.style} {args.size} {EFFECT} wall ms a run (median of {args.rounds}, "
                  f"region {region or 'whole screen'}): " +
                  ", ".join(f"{k} {v:.2f}" for k, v in total.items()) + " | " +
                  ", ".join(f"{k}/new {v / total['new']:.2f}" for k, v in total.items() if k != "new"),
                  flush=True)
            for name, parts in ms.items():
                print(f"  {name}: " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items() if k != "total"))


if __name__ == "__main__":
    main()
