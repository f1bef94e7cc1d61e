"""Rendering without a window: a molecule and a style to pixels or a PNG file."""
from dataclasses import replace
from pathlib import Path
from typing import List

import numpy as np
from PIL import Image

from molstyle import fileio
from molstyle.errors import MolstyleError
from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.context import headless_context
from molstyle.render.limits import MAX_SIDE
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style


class RenderValueError(MolstyleError):
    """A rendering parameter out of range; front ends may name their own option for it."""

    def __init__(self, name: str, value, problem: str):
        super().__init__(f"{name} {value}: {problem}")
        self.name, self.value, self.problem = name, value, problem


def render_array(molecule, style, size=(1024, 768), angles=(0.0, 0.0, 0.0), frame=0,
                 orthographic=None, ctx=None, geometry=None, supersample=1, view=None,
                 antialias=False) -> np.ndarray:
    """(H, W, 3) uint8 of one molecule in one style (in the process's context if none given).

    `frame` is an index from 0 (users count frames from 1). `view` (a camera View)
    replaces `angles`; `orthographic` overrides either. `supersample` N renders N
    times larger (pixel-sized properties scale with it) and averages each N x N
    block: anti-aliased stills. `antialias`: FXAA after the effects
    (render/antialias.py), as `molview render` does by default.
    """
    if not 0 <= frame < molecule.n_frames:
        raise RenderValueError("frame", frame + 1, f"{molecule.source} has frames 1 to {molecule.n_frames} "
                               "(counted from 1)")
    n = int(supersample)
    if n < 1 or max(size) * n > MAX_SIDE:
        raise RenderValueError("supersample", supersample,
                               f"needs a whole number from 1 to {MAX_SIDE // max(size)} at {size[0]}x{size[1]}")
    renderer = Renderer(ctx or headless_context(), molecule, style, size=(size[0] * n, size[1] * n),
                        pixel_ratio=float(n), geometry=geometry, antialias=antialias)
    try:
        view = view or View(rotation=rotation_matrix(*angles))
        if orthographic is not None:
            view = replace(view, orthographic=orthographic)
        renderer.set_view(view)
        renderer.set_frame(frame)
        return downsample(renderer.render_image(), n)
    finally:
        renderer.release()


def downsample(image: np.ndarray, n: int) -> np.ndarray:
    """Each n x n block averaged (in sRGB values, as image viewers resample)."""
    if n == 1:
        return image
    h, w = image.shape[0] // n, image.shape[1] // n
    blocks = image[:h * n, :w * n].reshape(h, n, w, n, 3).astype(np.float32)
    return np.round(blocks.mean(axis=(1, 3))).astype(np.uint8)


def render_to_png(molecule_path, style_name, output: Path, **options) -> List[str]:
    """Reads, renders and writes; returns the warnings met on the way."""
    molecule = read_molecule(molecule_path)
    style = load_style(style_name)
    image = render_array(molecule, style, **options)
    save_png(image, output)
    return list(molecule.warnings) + list(getattr(style, "warnings", ()))


def save_png(image: np.ndarray, path) -> None:
    """Replaces `path` whole, or leaves what was there (fileio.replace)."""
    try:
        fileio.replace(path, png_writer(image))
    except OSError as error:
        raise MolstyleError(f"{path}: cannot write the image ({fileio.reason(error)})") from None


def png_writer(image: np.ndarray):
    """A fileio writer that encodes the image as PNG."""
    return lambda handle: Image.fromarray(image, "RGB").save(handle, format="PNG")
