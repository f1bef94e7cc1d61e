"""Our renderer beside VTK's vtkMoleculeMapper: same molecule, size, view, in one run.

    python bench/peers.py [MOLECULE] [--frames 30] [--size 1024x768] [--json OUT]

Four pairings: ball-and-stick and space-filling, each without and with SSAO
(ours: the `default` style, plus `ssaoPost` for SSAO; VTK: its presets sized like
our representation, plus vtkSSAOPass with as many kernel samples). VTK runs in a
worker process (vtk_worker.py; two GL contexts in one thread break each other),
driven round by round: each round renders the same view in our four scenes, then
in VTK's four, so machine drift hits both. Every frame ends in a glFinish on both
sides. Reported: ms/frame median and quartiles, and our ratio to VTK.
"""
import argparse
import dataclasses
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from molstyle.bench import cases

PAIRINGS = [("ball-and-stick", False), ("ball-and-stick", True),
            ("space-filling", False), ("space-filling", True)]


def our_style(base, representation: str, ssao: bool):
    from molstyle.style.model import ShaderInstance
    style = base
    if representation == "space-filling":
        rep = dataclasses.replace(base.representation, atom_scale=1.0, bond_radius=0.0)
        style = dataclasses.replace(style, representation=rep)
    if ssao:
        shaders = {**style.shaders, "ssao": ShaderInstance("ssao", "ssaoPost", {})}
        mapping = dataclasses.replace(style.mapping, post_effects=("ssao",))
        style = dataclasses.replace(style, shaders=shaders, mapping=mapping)
    return style


def ssao_samples(style) -> int:
    from molstyle.providers.shaders import ShaderProvider
    resolved = ShaderProvider().resolve(style)
    return int(next((r.properties["samples"] for r in resolved.post_effects), 8))


class VtkWorker:
    """The VTK process: one JSON line per command, one per answer."""

    def __init__(self, setup: dict):
        root = Path(__file__).resolve().parents[2]   # the checkout, for `-m molstyle.bench.vtk_worker`
        env = {**os.environ, "PYTHONPATH": str(root) + os.pathsep + os.environ.get("PYTHONPATH", "")}
        self.process = subprocess.Popen([sys.executable, "-m", "molstyle.bench.vtk_worker"],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
        self.hello = self.ask(setup)

    def ask(self, message: dict) -> dict:
        self.process.stdin.write(json.dumps(message) + "\n")
        self.process.stdin.flush()
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"the VTK worker ended (status {self.process.wait()})")
        return json.loads(line)

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.stdin.write(json.dumps({"quit": True}) + "\n")
            self.process.stdin.close()
            self.process.wait(timeout=60)


def measure(ctx, renderers, worker, frames, warmup, step):
    from molstyle.bench.sampler import framed, view_for
    from molstyle.bench.vtk_scene import camera_fields
    ours = [[] for _ in renderers]
    theirs = [[] for _ in renderers]
    for index in range(warmup + frames):
        view = view_for(index, step)
        for i, renderer in enumerate(renderers):
            renderer.set_view(framed(renderer, view))
            ms = _timed(ctx, renderer)
            if index >= warmup:
                ours[i].append(ms)
        answer = worker.ask({"frame": [camera_fields(r.camera()) for r in renderers]})
        if index >= warmup:
            for i, ms in enumerate(answer["ms"]):
                theirs[i].append(ms)
        print(f"\rpeers: round {index + 1}/{warmup + frames}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return ours, theirs


def _timed(ctx, renderer) -> float:
    start = time.perf_counter()
    renderer.render_frame()
    ctx.finish()
    return (time.perf_counter() - start) * 1000.0


def covered(renderer) -> float:
    """Fraction of the last frame the molecule covers (depth nearer than the far plane)."""
    depth = np.frombuffer(renderer.gbuffer.depth.read(), np.float32)
    return float(np.mean(depth < 1.0))


def run(args) -> dict:
    from PIL import Image
    from molstyle.bench.stats import spread
    from molstyle.bench.sampler import view_for
    from molstyle.bench.vtk_scene import camera_fields
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context, renderer_name
    from molstyle.render.renderer import Renderer
    from molstyle.style.loader import load_style
    size = parse_size(args.size)
    case = cases.find_molecule(args.molecule)
    molecule = cases.read_molecule(case.path)
    base = dataclasses.replace(load_style("default"), rules=())   # every atom, as VTK draws them
    pairings = [PAIRINGS[int(i)] for i in args.only.split(",")] if args.only else PAIRINGS
    styles = [our_style(base, rep, ssao) for rep, ssao in pairings]
    worker = VtkWorker({
        "molecule": str(case.path.resolve()), "size": list(size), "bgcolor": list(base.camera.bgcolor),
        "representations": {rep: {"atom_scale": s.representation.atom_scale,
                                  "bond_radius": s.representation.bond_radius}
                            for (rep, _), s in zip(pairings, styles)},
        "pairings": [[rep, ssao, ssao_samples(s)] for (rep, ssao), s in zip(pairings, styles)]})
    ctx = headless_context()
    renderers = [Renderer(ctx, molecule, s, size=size, geometry=args.geometry) for s in styles]
    try:
        ours, theirs = measure(ctx, renderers, worker, args.frames, args.warmup, args.step)
        images = args.images or Path(tempfile.mkdtemp(prefix="peers-"))
        images.mkdir(parents=True, exist_ok=True)
        for r in renderers:
            r.set_view(view_for(0, 0.0))
        cameras = [camera_fields(r.camera()) for r in renderers]
        answer = worker.ask({"images": cameras, "folder": str(images)})
        vtk_paths, vtk_coverage = answer["images"], answer["coverage"]
        result = {"benchmark": "peers", "molecule": case.path.name, "atoms": molecule.n_atoms,
                  "bonds": molecule.n_bonds, "size": list(size), "frames": args.frames,
                  "warmup": args.warmup, "renderer": renderer_name(ctx), "vtk": worker.hello["vtk"],
                  "geometry": renderers[0].geometry_mode(),
                  "created": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
                  "load_average": [round(v, 2) for v in os.getloadavg()], "pairings": []}
        for (rep, ssao), renderer, mine, other, vtk_path, vtk_covers in zip(
                pairings, renderers, ours, theirs, vtk_paths, vtk_coverage):
            image = renderer.render_image()
            vtk_image = np.asarray(Image.open(vtk_path).convert("RGB"))
            Image.fromarray(np.concatenate([image, vtk_image], axis=1)).save(
                images / f"peers-{rep}{'-ssao' if ssao else ''}.png")
            mine, other = spread(mine), spread(other)
            result["pairings"].append({
                "representation": rep, "ssao": ssao, "molstyle_ms": mine, "vtk_ms": other,
                "ratio_molstyle_to_vtk": mine["median"] / other["median"],   # < 1: ours faster
                "speedup_over_vtk": other["median"] / mine["median"],
                # the same view should cover the same share of the image on both sides
                "coverage": {"molstyle": covered(renderer), "vtk": vtk_covers}})
    finally:
        for r in renderers:
            r.release()
        worker.close()
    return result


def table(result: dict) -> str:
    lines = [f"{result['molecule']} ({result['atoms']} atoms), {result['size'][0]}x{result['size'][1]}, "
             f"{result['frames']} frames; {result['renderer']}; VTK {result['vtk']}",
             f"{'representation':16s} {'SSAO':5s} {'molstyle ms':>11s} {'VTK ms':>9s} {'ours/VTK':>9s} "
             f"{'speed-up':>9s}  coverage ours/VTK"]
    for p in result["pairings"]:
        lines.append(f"{p['representation']:16s} {'yes' if p['ssao'] else 'no':5s} "
                     f"{p['molstyle_ms']['median']:11.1f} {p['vtk_ms']['median']:9.1f} "
                     f"{p['ratio_molstyle_to_vtk']:9.2f} {p['speedup_over_vtk']:8.2f}x  "
                     f"{p['coverage']['molstyle']:.3f}/{p['coverage']['vtk']:.3f}")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="bench/peers.py", description=__doc__.splitlines()[0])
    parser.add_argument("molecule", nargs="?", default="4hhb", help="reference-set name or file (default 4hhb)")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--step", type=float, default=2.0)
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None,
                        help="our geometry mode (default: as the style says, auto)")
    parser.add_argument("--only", default=None, metavar="N,...",
                        help="pairings to run, by index: 0 ball-and-stick, 1 +SSAO, 2 space-filling, 3 +SSAO")
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--images", type=Path, default=None,
                        help="folder for side-by-side images (ours left, VTK right)")
    args = parser.parse_args(argv)
    try:
        import vtk  # noqa: F401
    except ImportError:
        print("bench/peers.py needs VTK: pip install 'molstyle[peers]' (or pip install vtk)", file=sys.stderr)
        return 2
    result = run(args)
    print(table(result))
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    return 0
