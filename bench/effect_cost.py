"""What the effect-cost benches share (dof_cost.py, ssao_cost.py, edge_cost.py): one
post effect of a rendered frame run alone, again and again, beside an older
commit's pass and beside floors, every variant in every round.

Times are wall clock between two glFinish: on llvmpipe a GL timer query that ends
at a draw call reads about nothing for it (the draw is rasterised when its target
is next read or flushed: a lone copy read 0.03 ms by query, 1.3 ms by the clock)
and bills it to the next query.
"""
import argparse
import shutil
import statistics
import tempfile
import subprocess
import time
from pathlib import Path
from typing import Callable, Dict, Sequence

from molstyle.render import effects
from molstyle.render.glsl import preprocess
from molstyle.render.postchain import PostChain, PostFrame
from molstyle.render.programs import ProgramCache
from molstyle.render.region import grown
from molstyle.resources import shaders_dir

REPO = Path(__file__).resolve().parent.parent


class RootedPrograms(ProgramCache):
    """A program cache that reads the shaders from another folder."""

    def __init__(self, ctx, root: Path):
        super().__init__(ctx)
        self.root = root

    def _build(self, vertex, fragment, defines):
        vs = preprocess(self.root, vertex, {**defines, "VERTEX_SHADER": True})
        fs = preprocess(self.root, fragment, {**defines, "FRAGMENT_SHADER": True})
        return self.ctx.program(vertex_shader=vs.text, fragment_shader=fs.text)


def source(against: str, path: str) -> str:
    """A file of a commit (git) or of another checkout (a folder)."""
    if Path(against).is_dir():
        return (Path(against) / path).read_text()
    return subprocess.run(["git", "-C", str(REPO), "show", f"{against}:{path}"], check=True,
                          capture_output=True, text=True).stdout


def _post_shaders(against: str, prefixes: Sequence[str]):
    if Path(against).is_dir():
        names = [f"shaders/post/{p.name}" for p in (Path(against) / "shaders/post").iterdir()]
    else:
        names = subprocess.run(["git", "-C", str(REPO), "ls-tree", "--name-only", against, "shaders/post/"],
                               check=True, capture_output=True, text=True).stdout.split()
    return [n for n in names if Path(n).name.startswith(tuple(prefixes))]


def old_pass(ctx, against: str, scratch: Path, effect: str, module: str, class_name: str,
             prefixes: Sequence[str]):
    """The pass object of `effect` as `against` had it (its Python module and its
    shaders/post/<prefix>* files), and a program cache that compiles those shaders."""
    root = scratch / f"old-{effect}-{abs(hash(against))}"
    shutil.copytree(shaders_dir(), root)
    for stale in (p for p in (root / "post").iterdir() if p.name.startswith(tuple(prefixes))):
        stale.unlink()
    for name in _post_shaders(against, prefixes):
        (root / "post" / Path(name).name).write_text(source(against, name))
    namespace = {"__name__": f"{class_name}_old"}
    declaration = effects.effect_pass(effect).declaration   # imports every pass module first
    saved = effects.register_pass
    effects.register_pass = lambda name: (lambda cls: setattr(cls, "declaration", declaration) or cls)
    try:
        exec(compile(source(against, module), f"{against}:{module}", "exec"), namespace)
    finally:
        effects.register_pass = saved
    cls = next(v for v in namespace.values() if isinstance(v, type) and v.__name__ == class_name)
    return cls(), RootedPrograms(ctx, root)


def effect_post(renderer, effect: str):
    """The chain's PostFrame, properties, input region and pass object of the first
    `effect` of the renderer's last frame (its region grown by the effects before it)."""
    chain, frame = renderer._chain, renderer.last_frame
    gbuffer, region = frame.gbuffer, frame.region
    current = gbuffer.color
    for resolved, effect_pass in zip(chain.resolved, chain.effects):
        post = PostFrame(frame, chain.ctx, chain.programs, chain.scratch, current,
                         gbuffer.target_for(gbuffer.other(current)), chain.vaos)
        if resolved.shader.name == effect:
            return post, resolved.properties, region, effect_pass
        region = grown(region, effect_pass.reach(post, resolved.properties), post.size)
        current = gbuffer.other(current)
    raise SystemExit(f"the style has no {effect} effect")


class CopyPass:
    """The floor: the input copied over the region, nothing else."""

    def reach(self, post, properties):
        return 0

    def run(self, post, properties):
        post.draw(post.program("post/copy.frag"), post.output, {"color": post.color})


class DrawWall:
    """Wall time of every draw of a pass (a glFinish after each), by fragment shader
    and its defines: PostFrame.draw, and the pass's own `points` draws where it has them."""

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
        PostFrame.draw = self._timed(self._draw, lambda post, program, *rest: _program_name(post, program))
        self._points = getattr(self.effect, "points", None)
        if self._points is not None:
            self.effect.points = self._timed(self._points, lambda post, fragment, *rest: Path(fragment).stem + " points")
        return self

    def __exit__(self, *exc):
        PostFrame.draw = self._draw
        if self._points is not None:
            del self.effect.points


def _program_name(post, program) -> str:
    for key, cached in post.programs._programs.items():
        if cached is program:
            defines = "".join(f" {k}" for k in dict(key[2] or ()) if k not in ("FRAGMENT_SHADER", "VERTEX_SHADER"))
            return Path(key[1]).stem + defines
    return "?"


def timed(ctx, post, properties, region, effect, repeat: int = 1) -> dict:
    """{"total": ms a run, <fragment>: ms per draw kind} of `effect` with the chain's
    fill of the output outside the region, as the chain runs it: `repeat` runs back
    to back between two glFinish, then one run a draw at a time."""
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


def interleaved(passes: Dict[str, object], run: Callable[[str, object], dict], rounds: int) -> dict:
    """{variant: {part: median ms, "per-round ratio to new": ...}}: every variant once a
    round (round 0 discarded: compiles, first allocations); the ratio to "new" is taken
    within each round, so the machine's drift cancels."""
    times = {name: [] for name in passes}
    for index in range(rounds + 1):
        for name, variant in passes.items():
            ms = run(name, variant)
            if index:
                times[name].append(ms)
    result = {name: {k: statistics.median(r.get(k, 0.0) for r in runs) for k in runs[-1]}
              for name, runs in times.items()}
    for name, runs in times.items():
        result[name]["per-round ratio to new"] = statistics.median(
            r["total"] / new["total"] for r, new in zip(runs, times["new"]))
    return result


def report(heading: str, ms: dict) -> None:
    """One line of totals and ratios to "new", then each variant's draws."""
    total = {k: v["total"] for k, v in ms.items()}
    print(f"{heading}: " + ", ".join(f"{k} {v:.2f}" for k, v in total.items()) + " | " +
          ", ".join(f"{k}/new {v / total['new']:.2f}" for k, v in total.items() if k != "new"), flush=True)
    for name, parts in ms.items():
        print(f"  {name}: " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items() if k != "total"))


def measure(ctx, path: Path, style, size, rounds: int, variants, effect: str, floors: Callable) -> dict:
    """report()'s dict for `effect` in `style` on the molecule at `path`: this checkout's
    pass ("new"), `variants` and `floors(post, properties, new)`'s {name: (pass, programs)}."""
    import dataclasses
    from molstyle.molecule import read_molecule
    from molstyle.render.renderer import Renderer
    renderer = Renderer(ctx, read_molecule(path), style, size=size)
    try:
        renderer.render_frame()
        post, properties, region, new = effect_post(renderer, effect)
        passes = {"new": (new, post.programs), **variants, **floors(post, properties, new)}
        return interleaved(passes, lambda name, variant: timed(
            ctx, dataclasses.replace(post, programs=variant[1]), properties, region, variant[0]), rounds)
    finally:
        renderer.release()


def main(description: str, effect: str, module: str, class_name: str, prefixes: Sequence[str],
         floors: Callable, argv=None) -> None:
    """The command line of a bench that times one effect beside its floors (measure()):
    molecules, style, size, rounds, --against."""
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context
    from molstyle.style.loader import load_style
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("molecules", type=Path, nargs="+")
    parser.add_argument("--style", default="advertisement")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--against", help=f"a commit whose {effect} pass to time beside this one")
    args = parser.parse_args(argv)
    ctx = headless_context()
    size, style = parse_size(args.size), load_style(args.style)
    with tempfile.TemporaryDirectory() as scratch:
        variants = {}
        if args.against:
            variants["old"] = old_pass(ctx, args.against, Path(scratch), effect, module, class_name, prefixes)
        for path in args.molecules:
            report(f"{path.name} {args.style} {args.size} {effect} wall ms (median of {args.rounds})",
                   measure(ctx, path, style, size, args.rounds, variants, effect, floors))
