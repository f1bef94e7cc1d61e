"""The three comic outline methods side by side, and what `steps` does.

Writes two PNGs to out/ (or to --out; docs/styles.md shows them from docs/images):
  outlines.png        one molecule, one view: edgePost | dot-product rim | hull
  outlines_steps.png  toon bands with steps 2, 4 and 8

    python examples/outlines.py [--molecule caffeine.xyz] [--out docs/images]
"""
import argparse
import dataclasses
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.context import headless_context
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style

PANEL = (256, 192)
LABEL_HEIGHT = 18
METHODS = (("education", "edgePost (depth + normal steps)"),
           ("education-dot", "dot-product rim (toon)"),
           ("education-hull", "hull (back faces pushed out)"))
STEPS = (2, 4, 8)
REPO = Path(__file__).resolve().parent.parent


def find_molecule(name: str) -> Path:
    for folder in (Path.cwd(), molecules_dir(), REPO.parent / "shared" / "molecules"):
        if (folder / name).exists():
            return folder / name
    raise SystemExit(f"{name}: not among the bundled or shared molecules")


def with_properties(style, instance: str, **properties):
    """The style with some properties of one shader instance changed."""
    shaders = dict(style.shaders)
    old = shaders[instance]
    shaders[instance] = dataclasses.replace(old, properties={**old.properties, **properties})
    return dataclasses.replace(style, shaders=shaders)


def render(ctx, molecule, style, angles, zoom) -> np.ndarray:
    renderer = Renderer(ctx, molecule, style, size=PANEL, antialias=True)
    renderer.set_view(View(rotation=rotation_matrix(*angles), zoom=zoom))
    image = renderer.render_image()
    renderer.release()
    return image


def labelled(image: np.ndarray, text: str) -> Image.Image:
    panel = Image.new("RGB", (image.shape[1], image.shape[0] + LABEL_HEIGHT), "white")
    panel.paste(Image.fromarray(image), (0, LABEL_HEIGHT))
    ImageDraw.Draw(panel).text((6, 3), text, fill=(0, 0, 0))
    return panel


def side_by_side(panels) -> Image.Image:
    width = sum(p.width for p in panels)
    sheet = Image.new("RGB", (width, max(p.height for p in panels)), "white")
    x = 0
    for panel in panels:
        sheet.paste(panel, (x, 0))
        x += panel.width
    return sheet


def outline_methods(ctx, molecule, angles, zoom) -> Image.Image:
    return side_by_side([labelled(render(ctx, molecule, load_style(name), angles, zoom), text)
                         for name, text in METHODS])


def band_steps(ctx, molecule, angles, zoom) -> Image.Image:
    style = load_style("education-hull")
    toon = style.mapping.atom
    return side_by_side([labelled(render(ctx, molecule, with_properties(style, toon, steps=steps),
                                         angles, zoom), f"steps {steps}")
                         for steps in STEPS])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--molecule", default="caffeine.xyz")
    parser.add_argument("--steps-molecule", default="water.xyz")
    # out/ is not committed: the docs' images change only when asked (--out docs/images)
    parser.add_argument("--out", type=Path, default=REPO / "out")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    ctx = headless_context()
    # zoom 1: the fit to the atoms' outline already fills the panel (a larger zoom cuts atoms off)
    methods = outline_methods(ctx, read_molecule(find_molecule(args.molecule)), (20.0, 30.0, 0.0), 1.0)
    methods.save(args.out / "outlines.png", optimize=True)
    steps = band_steps(ctx, read_molecule(find_molecule(args.steps_molecule)), (-90.0, 0.0, 0.0), 1.0)
    steps.save(args.out / "outlines_steps.png", optimize=True)
    print(f"wrote {args.out / 'outlines.png'} and {args.out / 'outlines_steps.png'}")


if __name__ == "__main__":
    main()
