"""What ratio to `default` a style can reach at all on this rasteriser: the style, and
the same style with its work reduced to floors, interleaved with `default` in one run.

    python bench/ratio_floor.py [MOLECULE ...] [--styles education,scientific,advertisement]
                                [--size 1024x768] [--frames 10]

Variants of each style (one Renderer each, frames alternating on the same views, the
view turning 2 degrees a frame; a frame is render_frame() + ctx.finish(), wall clock):
  STYLE              as the stylesheet draws it
  STYLE:copy-NAME    post effect NAME's passes replaced by a plain copy of its region
                     (the region it would write, so the chain around it is unchanged)
  STYLE:copy-post    every post effect a copy
  STYLE:phong        the object shaders replaced by `default`'s Phong (its properties)
  STYLE:no-shadow    every light's shadow off
  STYLE:floor        all of these at once: what the style costs beyond `default`
                     without any of its own work (camera, lights, G-buffer targets the
                     effects need, impostor pre-pass choice, region copies)
Each line gives the median frame time and the median per-round ratio to `default`.
If STYLE:copy-edge is already above a target ratio, no edge pass run as a separate
pass can meet it; if STYLE:floor is, nothing in the style's shaders can.
"""
import argparse
import copy
import json
import sys
from pathlib import Path
from typing import Dict, List, Tuple

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench.report import variant_lines  # noqa: E402
from molstyle.bench.sampler import timed_rounds  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.shading.registry import OBJECT, registry  # noqa: E402
from molstyle.style.loader import load_style, load_style_data  # noqa: E402

STYLES_DIR = REPO / "stylesheets"
COPY_FRAGMENT = "post/copy.frag"
DEFAULT_STYLES = ("education", "scientific", "advertisement")
REFERENCE = "default"


def stylesheet(name: str) -> dict:
    return json.loads((STYLES_DIR / f"{name}.json").read_text())


def phong_data(data: dict) -> dict:
    """The stylesheet with every object shader instance drawn by `default`'s Phong."""
    default = next(s for s in stylesheet(REFERENCE)["shaders"] if s["shader"] == "default")
    data = copy.deepcopy(data)
    for shader in data["shaders"]:
        if registry()[shader["shader"]].kind == OBJECT:
            shader["shader"], shader["properties"] = "default", dict(default["properties"])
    return data


def unshadowed_data(data: dict) -> dict:
    data = copy.deepcopy(data)
    for light in data.get("lights", []):
        light["shadow"] = "none"
    return data


def post_names(data: dict) -> List[str]:
    return list(data.get("mapping", {}).get("post_effects", []))


def variants(name: str) -> Dict[str, Tuple[dict, Tuple[str, ...]]]:
    """label -> (stylesheet data, post effect instances reduced to a copy)."""
    data = stylesheet(name)
    posts = tuple(post_names(data))
    found = {name: (data, ())}
    for post in posts:
        found[f"{name}:copy-{post}"] = (data, (post,))
    if len(posts) > 1:
        found[f"{name}:copy-post"] = (data, posts)
    if any(registry()[s["shader"]].kind == OBJECT and s["shader"] != "default" for s in data["shaders"]):
        found[f"{name}:phong"] = (phong_data(data), ())
    if any(light.get("shadow", "none") != "none" for light in data.get("lights", [])):
        found[f"{name}:no-shadow"] = (unshadowed_data(data), ())
    floor = unshadowed_data(phong_data(data))
    if len(found) > 1 and (floor != data or posts):
        found[f"{name}:floor"] = (floor, posts)
    return found


def copy_run(post, properties) -> None:
    """An effect reduced to its floor: its region of the input copied to the output."""
    post.draw(post.program(COPY_FRAGMENT), post.output, {"color": post.color})


def make(ctx, molecule, data: dict, copies: Tuple[str, ...], size, label: str) -> Renderer:
    renderer = Renderer(ctx, molecule, load_style_data(data, name=label), size=size)
    chain = renderer._chain
    for resolved, effect in zip(chain.resolved, chain.effects):
        if resolved.instance in copies:
            effect.run = copy_run   # this renderer's pass object only; reach() unchanged
    return renderer


def measure(ctx, molecule, styles, size, frames: int, warmup: int = 2) -> Dict[str, List[float]]:
    """Frame times (ms, one per round) of `default` and every variant of `styles`, one run."""
    renderers = {REFERENCE: Renderer(ctx, molecule, load_style(REFERENCE), size=size)}
    try:
        for name in styles:
            for label, (data, copies) in variants(name).items():
                renderers[label] = make(ctx, molecule, data, copies, size, label)
        return timed_rounds(ctx, renderers, frames, warmup)
    finally:
        for renderer in renderers.values():
            renderer.release()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", type=Path,
                        default=[REPO / "molecules" / m for m in ("water.xyz", "c60.xyz", "4hhb.pdb")])
    parser.add_argument("--styles", default=",".join(DEFAULT_STYLES))
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=10)
    args = parser.parse_args(argv)
    ctx, size = headless_context(), parse_size(args.size)
    styles = [s for s in args.styles.split(",") if s]
    print(f"renderer: {renderer_name(ctx)}; {args.size}, {args.frames} rounds; ratios to {REFERENCE}, same rounds")
    for path in args.molecules:
        times = measure(ctx, read_molecule(path), styles, size, args.frames)
        print(path.name, flush=True)
        width = max(len(label) for label in times)
        print("\n".join(variant_lines(times, reference=REFERENCE, width=width)), flush=True)


if __name__ == "__main__":
    main()
