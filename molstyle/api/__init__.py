"""The Python API: `import molstyle`, then read, render, save_png, Scene, View.

    mol = molstyle.read("caffeine.xyz")              # a path, a bundled sample name, or text
    img = molstyle.render(mol, style="education")    # numpy (H, W, 3) uint8 (an Image)
    molstyle.save_png(img, "caffeine.png")
    scene = molstyle.Scene(mol, style="advertisement")
    scene.view.rotate(0, 30, 0); img = scene.render()

A front end like the window and the command line: nothing below imports it.
GL is imported only when something renders, so `import molstyle` stays light.
Bad input raises MolstyleError with the command line's one-line messages.
Frames are counted from 1, as everywhere in molview. docs/api.md has the details.
"""
import io
from dataclasses import fields
from pathlib import Path
from typing import Optional, Tuple, Union

import numpy as np

from molstyle.api.view import View, camera_view
from molstyle.errors import MolstyleError
from molstyle.molecule import model
from molstyle.render.limits import MAX_SIDE, MIN_SIDE
from molstyle.style.model import Style

__all__ = ["read", "render", "save_png", "load_style", "render_batch", "Scene", "View", "Image", "Molecule",
           "MolstyleError"]

FORMATS = {"xyz": "xyz", "extxyz": "xyz", "pdb": "pdb", "cif": "cif", "mmcif": "cif",
           "sdf": "sdf", "mol": "sdf"}
PREVIEW_SIZE = (480, 360)   # what a Molecule shows in Jupyter


class Image(np.ndarray):
    """A rendered picture: a numpy (H, W, 3) uint8 array that shows itself in Jupyter."""

    def __new__(cls, pixels):
        return np.asarray(pixels).view(cls)

    def _repr_png_(self) -> Optional[bytes]:
        if self.ndim != 3 or self.shape[2] != 3 or self.dtype != np.uint8:
            return None   # a slice or a computation: shown as numbers
        return png_bytes(self)

    def save(self, path) -> None:
        save_png(self, path)


class Molecule(model.Molecule):
    """The reader's Molecule, with a picture of itself for Jupyter."""

    def _repr_png_(self) -> bytes:
        return png_bytes(render(self, size=PREVIEW_SIZE))

    def __repr__(self) -> str:
        frames = f", {self.n_frames} frames" if self.n_frames > 1 else ""
        return f"<molstyle.Molecule {self.name or '?'}: {self.n_atoms} atoms, {self.n_bonds} bonds{frames}>"


def _api_molecule(molecule: model.Molecule) -> Molecule:
    if isinstance(molecule, Molecule):
        return molecule
    return Molecule(**{f.name: getattr(molecule, f.name) for f in fields(model.Molecule)})


# -- reading ---------------------------------------------------------------------------

def read(source: Union[str, Path], format: Optional[str] = None) -> Molecule:
    """A molecule from a file path, a bundled sample name ("caffeine.xyz", "4hhb"),
    or the text of a file (then `format` is "xyz", "pdb", "cif", "sdf" or found from the text)."""
    from molstyle.molecule.readers import READERS, detect_format, read_molecule
    kind = _format(format)
    text = source if isinstance(source, str) and "\n" in source else None
    if text is None:
        path = _find(source)
        if kind is None:
            return _api_molecule(read_molecule(path))
        from molstyle.molecule.readers.common import read_text
        text, label, name = read_text(path), str(path), path.name.split(".")[0]
    else:
        label, name = "<text>", "molecule"
        kind = kind or detect_format("", text)
        if kind is None:
            raise MolstyleError("<text>: unknown molecule format: pass format= (xyz, pdb, cif or sdf)")
    molecule = READERS[kind](text, label, "all")
    molecule.name, molecule.source = name, label
    return _api_molecule(molecule)


def _format(format: Optional[str]) -> Optional[str]:
    if format is None:
        return None
    kind = FORMATS.get(str(format).lower().lstrip("."))
    if kind is None:
        raise MolstyleError(f"format {format!r}: expected one of {', '.join(FORMATS)}")
    return kind


def _find(source) -> Path:
    """A path that exists, else the bundled sample of that name (molecule/samples.py:
    the one resolver every command uses)."""
    from molstyle.molecule.samples import resolve_molecule, sample_files, suggestion
    path = resolve_molecule(source)
    if path.exists():
        return path
    samples = ", ".join(p.name for p in sample_files())
    raise MolstyleError(f"{source}: no such file, and not a bundled sample{suggestion(source)} ({samples})")


# -- styles ----------------------------------------------------------------------------

def load_style(style: Union[str, Path, dict, Style] = "default") -> Style:
    """A built-in style name, a stylesheet path, a stylesheet as a dict, or a Style."""
    from molstyle.style import loader
    if isinstance(style, Style):
        return style
    if isinstance(style, dict):
        return loader.load_style_data(style)
    if isinstance(style, (str, Path)):
        return loader.load_style(style)
    raise MolstyleError(f"style {type(style).__name__}: expected a built-in name, a path, a dict or a Style")


# -- rendering -------------------------------------------------------------------------

def render(molecule, style="default", size: Tuple[int, int] = (800, 600), view=None,
           supersample: int = 2, frame: int = 1, geometry: Optional[str] = None,
           antialias: bool = True) -> Image:
    """One picture: numpy (H, W, 3) uint8. `view`: None (the default view), a View,
    a view document (dict) or a .view.json path; `frame` counts from 1; `antialias`:
    FXAA after the effects, on as in `molview render` (its --no-antialias)."""
    from molstyle.render.context import headless_context
    from molstyle.render.headless import render_array
    molecule = read(molecule) if isinstance(molecule, (str, Path)) else molecule
    style = load_style(style)
    size = check_size(size)
    index = frame_index(frame, molecule)
    pixels = render_array(molecule, style, size=size, frame=index, view=camera_view(view),
                          ctx=headless_context(), geometry=geometry, supersample=supersample,
                          antialias=antialias)
    return Image(pixels)


def save_png(image, path) -> Path:
    """Write an (H, W, 3) uint8 picture as PNG; returns the path."""
    from molstyle.render.headless import save_png as write
    pixels = np.asarray(image)
    if pixels.ndim != 3 or pixels.shape[2] != 3 or pixels.dtype != np.uint8:
        raise MolstyleError(f"{path}: expected an (H, W, 3) uint8 picture, found {pixels.dtype} {pixels.shape}")
    write(np.ascontiguousarray(pixels), path)
    return Path(path)


def render_batch(inputs, output, styles=("default",), **options):
    """A whole library to one PNG per molecule and style, a manifest and an index.html
    in the folder `output`: `molview batch` from Python (docs/batch.md). `inputs`:
    SDF files (every record), molecule files, folders, globs, .txt/.csv path lists;
    options: size, supersample, angles, fit, margin, antialias, workers, executor,
    scheduler, resume, quiet, chunk_size. Returns a BatchResult (counts, paths)."""
    from molstyle.batch import render_batch as run   # dask and tqdm only when a batch runs
    return run(inputs, output, styles=styles, **options)


def png_bytes(image) -> bytes:
    from PIL import Image as PILImage
    buffer = io.BytesIO()
    PILImage.fromarray(np.ascontiguousarray(np.asarray(image)), "RGB").save(buffer, "PNG")
    return buffer.getvalue()


def check_size(size) -> Tuple[int, int]:
    try:
        width, height = (int(v) for v in size)
        ok = all(float(v) == int(v) for v in size)
    except (TypeError, ValueError):
        ok = False
    if not ok or not (MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE):
        raise MolstyleError(f"size {size!r}: expected (width, height), each {MIN_SIDE} to {MAX_SIDE} pixels")
    return width, height


def frame_index(frame: int, molecule) -> int:
    n = molecule.n_frames
    if isinstance(frame, bool) or not isinstance(frame, (int, np.integer)) or not 1 <= frame <= n:
        raise MolstyleError(f"frame {frame!r}: {molecule.source or molecule.name} has frames 1 to {n} "
                            "(counted from 1)")
    return int(frame) - 1


from molstyle.api.scene import Scene  # noqa: E402  (it uses the functions above)
