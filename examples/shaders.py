"""The designer shaders of issue 19 side by side on a small and a large molecule.

Writes docs/images/shaders.png (or to --out): one column per shader (the
built-in `technical` and `print` styles, X-Toon by depth and by orientation, a
rim light, object-ID outlines, a vignette), caffeine above and haemoglobin
(4HHB, space-filling) below.

    python examples/shaders.py [--out docs/images]
"""
import argparse
import json
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.context import headless_context
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style, load_style_text

PANEL = (320, 240)
LABEL_HEIGHT = 18
SPACEFILL = {"atom_radius": "vdw", "atom_scale": 1.0, "bond_radius": 0.0}
# (molecule, representation, view angles, framing margin: the turned protein's cartoon
# and van der Waals spheres reach past the fitted atom centres' outline; None: the style's)
ROWS = (("caffeine.xyz", None, (0.0, 0.0, 0.0), None), ("4hhb.pdb", SPACEFILL, (0.0, 30.0, 0.0), 1.25))


# X-Toon's figures light from the upper left, so that its bands show
KEY_LIGHT = [{"type": "directional", "position": [-6, 8, 8], "color": [255, 255, 255],
              "intensity": 1.0, "shadow": "none", "movable": True}]


def inline(shader, properties=None, post=None, bgcolor=(255, 255, 255), lights=None):
    doc = {"camera": {"bgcolor": list(bgcolor)},
           "shaders": [{"name": "o", "shader": shader, "properties": properties or {}}],
           "mapping": {"atom": "o", "connector": "o", "post_effects": []}}
    if post:
        doc["shaders"].append({"name": "p", "shader": post[0], "properties": post[1]})
        doc["mapping"]["post_effects"] = ["p"]
    if lights:
        doc["lights"] = lights
    return doc


def by_chain():
    """Mol*-like illustration: each chain its own flat colour and shader instance,
    outlined where the selection (chain) changes."""
    doc = inline("default", {"ambient": 0.7, "specular": 0.0}, ("outlinePost", {"width": 1.5, "level": "selection"}))
    colours = {"A": [240, 170, 150], "B": [150, 190, 240], "C": [245, 215, 140], "D": [170, 220, 170]}
    doc["rules"] = []
    for chain, rgb in colours.items():
        doc["shaders"].append({"name": chain, "shader": "default", "properties": {"ambient": 0.7, "specular": 0.0}})
        doc["rules"].append({"select": {"chain": [chain]}, "atom": chain, "color": rgb})
    return doc


COLUMNS = (
    ("technical (gooch + outlinePost)", "technical"),
    ("print (hatch + outlinePost)", "print"),
    ("xtoon, detail by depth", inline("xtoon", {"near": 0.1, "far": 1.0, "fade": 0.9}, lights=KEY_LIGHT)),
    ("xtoon, by orientation", inline("xtoon", {"detail": "orientation", "silhouette": 1.5, "fade": 1.0},
                                       lights=KEY_LIGHT)),
    ("default + rim light", inline("default", {"rim_width": 0.35, "rim_color": [120, 170, 255]},
                                   bgcolor=(20, 24, 40))),
    ("outlinePost: atoms; chains (below)", (inline("default", {"ambient": 0.6},
                                                   ("outlinePost", {"width": 1.5})), by_chain())),
    ("vignettePost", inline("basic", {"smoothness": 0.7},
                            ("vignettePost", {"strength": 0.7, "radius": 0.45}))),
)


def style_for(spec, representation):
    if isinstance(spec, str):
        style = load_style(spec)
        if representation is None:
            return style
        spec = json.loads(Path(style.source).read_text(encoding="utf-8"))
        spec.pop("$schema", None)
    doc = dict(spec)
    if representation:
        doc["representation"] = representation
    return load_style_text(json.dumps(doc))


def panel(ctx, molecule, style, angles, text, margin=None) -> Image.Image:
    renderer = Renderer(ctx, molecule, style, size=PANEL)
    renderer.set_view(View(rotation=rotation_matrix(*angles), margin=margin))
    image = renderer.render_image()
    renderer.release()
    out = Image.new("RGB", (PANEL[0], PANEL[1] + LABEL_HEIGHT), "white")
    out.paste(Image.fromarray(np.ascontiguousarray(image)), (0, LABEL_HEIGHT))
    ImageDraw.Draw(out).text((6, 3), text, fill=(0, 0, 0))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(Path(__file__).resolve().parent.parent / "docs" / "images"))
    args = parser.parse_args()
    ctx = headless_context()
    sheet = Image.new("RGB", (PANEL[0] * len(COLUMNS), (PANEL[1] + LABEL_HEIGHT) * len(ROWS)), "white")
    for row, (name, representation, angles, margin) in enumerate(ROWS):
        molecule = read_molecule(molecules_dir() / name)
        for column, (text, spec) in enumerate(COLUMNS):
            if isinstance(spec, tuple):   # (small molecule's, large one's)
                spec = spec[row]
            image = panel(ctx, molecule, style_for(spec, representation), angles,
                          text if row == 0 else name, margin)
            sheet.paste(image, (column * PANEL[0], row * (PANEL[1] + LABEL_HEIGHT)))
    target = Path(args.out) / "shaders.png"
    sheet.save(target)
    print(target)


if __name__ == "__main__":
    main()
