"""Layered depth of field, plain method (left) and with soft edges (right).

The plain method keeps a sharp outline around near atoms and lets in-focus atoms
glow into the blurred far layer; `soft_edges` (the default) blurs each layer from
its own pixels and lays the near layer over the rest by its blurred coverage.
Writes out/dof_before_after.png (docs/images/ with --out docs/images).

    python examples/dof_before_after.py [molecule-file] [--out docs/images]
"""
import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.context import headless_context
from molstyle.render.renderer import Renderer
from molstyle.style.model import (CameraSettings, LightSettings, ShaderInstance, ShaderMapping,
                                  Style)

REPO = Path(__file__).resolve().parent.parent
# out/ (not committed); docs/images/ only when asked: --out docs/images
OUTPUT_FOLDER = REPO / "out"
SIZE = (480, 360)


def default_molecule() -> Path:
    for folder in (REPO / "molecules", REPO.parent / "shared" / "molecules"):
        if (folder / "caffeine.xyz").exists():
            return folder / "caffeine.xyz"
    raise SystemExit("caffeine.xyz not found; pass a molecule file")


def dof_style(soft_edges: bool) -> Style:
    shaders = {
        "gloss": ShaderInstance("gloss", "basic", {"smoothness": 0.4, "metallic": 0.2}),
        # the layers over the molecule's own depth (autofocus off) to show the method;
        # blur_size counts pixels of a 768-pixel-high image: 8 pixels here
        "focus": ShaderInstance("focus", "dofPost", {"layers": (0.2, 0.32, 0.5, 0.62), "autofocus": False,
                                                     "blur_size": 8.0 * 768 / SIZE[1], "soft_edges": soft_edges}),
    }
    return Style(camera=CameraSettings(bgcolor=(28, 32, 42), fov=25.0), shaders=shaders,
                 mapping=ShaderMapping("gloss", "gloss", ("focus",)),
                 lights=(LightSettings(position=(8.0, 10.0, 12.0)),))


def render(ctx, molecule, soft_edges: bool) -> np.ndarray:
    renderer = Renderer(ctx, molecule, dof_style(soft_edges), size=SIZE, antialias=True)
    renderer.set_view(View(rotation=rotation_matrix(10, 55, 0), zoom=1.0))
    image = renderer.render_image()
    renderer.release()
    return image


def main() -> None:
    args = sys.argv[1:]
    folder = OUTPUT_FOLDER
    if "--out" in args:
        at = args.index("--out")
        folder = Path(args[at + 1])
        del args[at:at + 2]
    OUTPUT = folder / "dof_before_after.png"
    molecule = read_molecule(args[0] if args else default_molecule())
    ctx = headless_context()
    before, after = render(ctx, molecule, False), render(ctx, molecule, True)
    picture = Image.fromarray(np.concatenate([before, after], axis=1))
    draw = ImageDraw.Draw(picture)
    draw.text((10, 10), "before: plain layered DoF", fill=(255, 255, 255))
    draw.text((SIZE[0] + 10, 10), "after: soft_edges (default)", fill=(255, 255, 255))
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    picture.save(OUTPUT)
    print(OUTPUT)


if __name__ == "__main__":
    main()
