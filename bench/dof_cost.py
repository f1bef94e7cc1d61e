"""GPU time of the dofPost pass alone, variants interleaved on the same frame.

    python bench/dof_cost.py molecules/c60.xyz molecules/water.xyz --against d43145f

One renderer per molecule renders the style once (advertisement by default);
then only the depth-of-field pass runs, many times, with the same input, output
and region the post chain gives it (its region grown by the reach of the effects
before it), each run timed by a GL timer query with the chain's fill of the
output outside the region. Variants, round-robin in every round so the machine's drift hits all:
  new    the pass as it is in this checkout;
  old    the pass of an older commit (`--against`: its Python pass module and its
         post/dof_* shaders from git), when given;
  copy   the floor: one full-resolution copy of the input over the same region
         into the same output, what any full-resolution post effect pays.
Prints the median milliseconds of each, the ratios of the medians to `new` and
the median of the ratios within a round, and each variant's draws (timed in a
second run of the same pass, a query per draw).
"""
import argparse
import dataclasses
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render import effects  # noqa: E402
from molstyle.render.context import headless_context  # noqa: E402
from molstyle.render.postchain import PostChain, PostFrame  # noqa: E402
from molstyle.render.programs import ProgramCache  # noqa: E402
from molstyle.render.region import grown  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.resources import shaders_dir  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

PASS_MODULE = "molstyle/render/effects/dof.py"


class _RootedPrograms(ProgramCache):
    """A program cache that reads the shaders from another folder."""

    def __init__(self, ctx, root: Path):
        super().__init__(ctx)
        self.root = root

    def _build(self, vertex, fragment, defines):
        from molstyle.render.glsl import preprocess
        vs = preprocess(self.root, vertex, {**defines, "VERTEX_SHADER": True})
        fs = preprocess(self.root, fragment, {**defines, "FRAGMENT_SHADER": True})
        return self.ctx.program(vertex_shader=vs.text, fragment_shader=fs.text)


def _git_show(commit: str, path: str) -> str:
    return subprocess.run(["git", "-C", str(REPO), "show", f"{commit}:{path}"], check=True,
                          capture_output=True, text=True).stdout


def old_pass(ctx, commit: str, scratch: Path):
    """The dofPost pass object of `commit`, and its programs (its shaders from git)."""
    root = scratch / "shaders"
    shutil.copytree(shaders_dir(), root)
    names = subprocess.run(["git", "-C", str(REPO), "ls-tree", "--name-only", f"{commit}", "shaders/post/"],
                           check=True, capture_output=True, text=True).stdout.split()
    for name in (n for n in names if Path(n).name.startswith("dof")):
        (root / "post" / Path(name).name).write_text(_git_show(commit, name))
    namespace = {"__name__": "dof_old"}
    declaration = effects.effect_pass("dofPost").declaration   # imports every pass module first
    saved = effects.register_pass
    effects.register_pass = lambda name: (lambda cls: setattr(cls, "declaration", declaration) or cls)
    try:
        exec(compile(_git_show(commit, PASS_MODULE), f"{commit}:{PASS_MODULE}", "exec"), namespace)
    finally:
        effects.register_pass = saved
    cls = next(v for v in namespace.values() if isinstance(v, type) and v.__name__ == "DOFPass")
    return cls(), _RootedPrograms(ctx, root)


class CopyPass:
    """The floor: the input copied over the region, nothing else."""

    def reach(self, post, properties):
        return 0

    def run(self, post, properties):
        post.draw(post.program("post/copy.frag"), post.output, {"color": post.color})


def dof_post(renderer):
    """The chain's PostFrame and properties for the dofPost effect of the last frame."""
    chain, frame = renderer._chain, renderer.last_frame
    gbuffer, region = frame.gbuffer, frame.region
    current = gbuffer.color
    for resolved, effect in zip(chain.resolved, chain.effects):
        post = PostFrame(frame, chain.ctx, chain.programs, chain.scratch, current,
                         gbuffer.target_for(gbuffer.other(current)), chain.vaos)
        if resolved.shader.name == "dofPost":
            return post, resolved.properties, region, effect
        region = grown(region, effect.reach(post, resolved.properties), post.size)
    raise SystemExit("the style has no dofPost effect")


class DrawTimes:
    """GL time of every draw of a pass (a query each), by fragment shader."""

    def __init__(self, ctx):
        self.ctx, self.pool, self.ms = ctx, [], {}
        self._draw = PostFrame.draw

    def __enter__(self):
        times, pool, ctx, draw = self, self.pool, self.ctx, self._draw

        def timed_draw(post, program, target, textures, uniforms=None, grow=None):
            index = sum(len(v) for v in times._runs.values())
            while len(pool) <= index:
                pool.append(ctx.query(time=True))
            with pool[index]:
                draw(post, program, target, textures, uniforms, grow)
            times._runs.setdefault(times._names.get(program.glo, "?"), []).append(pool[index])
        self._runs = {}
        PostFrame.draw = timed_draw
        return self

    def __exit__(self, *exc):
        PostFrame.draw = self._draw
        self.ctx.finish()
        self.ms = {name: sum(q.elapsed for q in queries) / 1e6 for name, queries in self._runs.items()}

    _names = {}


def name_programs(programs):
    """Label the programs of a cache by their fragment shader (for DrawTimes)."""
    for key, program in programs._programs.items():
        DrawTimes._names[program.glo] = Path(key[1]).stem


def timed(ctx, query, post, properties, region, effect) -> dict:
    """{"total": ms, <fragment>: ms per draw kind} of one run of `effect`."""
    post.region = grown(region, effect.reach(post, properties), post.size)
    ctx.finish()
    with query:
        if post.region is not None:
            PostChain._background(post.output, post.frame)   # as the chain does first
        effect.run(post, properties)
    ctx.finish()
    result = {"total": query.elapsed / 1e6}
    with DrawTimes(ctx) as draws:
        effect.run(post, properties)
    name_programs(post.programs)
    result.update(draws.ms)
    return result


def measure(ctx, path: Path, style, size, rounds: int, variants) -> dict:
    renderer = Renderer(ctx, read_molecule(path), style, size=size)
    try:
        renderer.render_frame()
        post, properties, region, new = dof_post(renderer)
        passes = {"new": (new, post.programs), **variants, "copy": (CopyPass(), post.programs)}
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
    parser.add_argument("--against", help="a commit whose dofPost pass to time beside this one")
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
            print(f"{path.name} {args.style} {args.size} dofPost ms (median of {args.rounds}): " +
                  ", ".join(f"{k} {v:.2f}" for k, v in total.items()) + " | " +
                  ", ".join(f"{k}/new {v / total['new']:.2f}" for k, v in total.items() if k != "new"),
                  flush=True)
            for name, parts in ms.items():
                print(f"  {name}: " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items() if k != "total"))


if __name__ == "__main__":
    main()
