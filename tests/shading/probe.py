"""Render one small scene in a stylesheet written inline, and measure it.

The tests of the designer shaders (gooch, xtoon, hatch, rim, outlinePost,
vignettePost) change one property at a time and measure what it does.
"""
import json

import numpy as np

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style_text
from tests.scenes import foreground, molecule

SIZE = (128, 128)
SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
# light from the left (and a little toward the viewer): the left half is lit
SIDE_LIGHT = [{"type": "directional", "position": [-10, 0, 3], "color": [255, 255, 255],
               "intensity": 1.0, "shadow": "none", "movable": True}]
FRONT_LIGHT = [{"type": "directional", "position": [0, 0, 10], "color": [255, 255, 255],
                "intensity": 1.0, "shadow": "none", "movable": True}]
BACK_LIGHT = [{"type": "directional", "position": [0, 0, -10], "color": [255, 255, 255],
               "intensity": 1.0, "shadow": "none", "movable": True}]
SPACEFILL = {"atom_radius": "vdw", "atom_scale": 1.0, "bond_radius": 0.0}


def stylesheet(shader, properties=None, post=(), lights=SIDE_LIGHT, orthographic=True,
               bgcolor=(255, 255, 255), representation=None, rules=None):
    doc = {"camera": {"orthographic": orthographic, "bgcolor": list(bgcolor)},
           "shaders": [{"name": "obj", "shader": shader, "properties": dict(properties or {})}],
           "mapping": {"atom": "obj", "connector": "obj", "post_effects": []},
           "lights": list(lights)}
    for i, (name, props) in enumerate(post):
        doc["shaders"].append({"name": f"post{i}", "shader": name, "properties": dict(props or {})})
        doc["mapping"]["post_effects"].append(f"post{i}")
    if representation:
        doc["representation"] = dict(representation)
    if rules:
        doc["rules"] = list(rules)
    return doc


def render(gl_ctx, mol, doc, size=SIZE, angles=(0.0, 0.0, 0.0), extra_shaders=()):
    if extra_shaders:
        doc = {**doc, "shaders": doc["shaders"] + list(extra_shaders)}
    renderer = Renderer(gl_ctx, mol, load_style_text(json.dumps(doc)), size=size)
    renderer.set_view(View(rotation=rotation_matrix(*angles)))
    image = renderer.render_image()
    renderer.release()
    return image


def luminance(pixels) -> np.ndarray:
    return np.asarray(pixels, float) @ np.array([0.2126, 0.7152, 0.0722])


def halves(image, bgcolor=(255, 255, 255)):
    """The object's left (lit by SIDE_LIGHT) and right pixels, inside its silhouette."""
    mask = foreground(image, bgcolor)
    xs = np.nonzero(mask.any(axis=0))[0]
    middle = (xs.min() + xs.max()) // 2
    left, right = mask.copy(), mask.copy()
    left[:, middle:] = False
    right[:, :middle + 1] = False
    return image[left], image[right]


def ink_fraction(image, threshold=128):
    """Of the object's pixels, the share darker than `threshold` (pen strokes)."""
    mask = foreground(image)
    return float((luminance(image[mask]) < threshold).mean())


def crossings(line) -> int:
    """How often a row or column of pixels changes between ink and paper."""
    ink = luminance(line) < 128
    return int(np.count_nonzero(ink[1:] != ink[:-1]))
