"""What a batch run renders with: the styles and options, as plain picklable data.

A Job travels with every chunk of work to the workers (a process pool or Dask
workers on other machines), so it holds text, never a Style or a GL object.
Each output's hash covers the record text, the stylesheet files (the style and
every file it extends), the options and the output's name: `--resume` skips an
item only when all of these are what made the image on disk.
"""
import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence, Tuple

from molstyle import __version__
from molstyle.render.limits import MAX_SIDE   # the renderer's own limit, as render/headless.py checks it
from molstyle.errors import MolstyleError
from molstyle.style.loader import load_style, style_files
from molstyle.style.sources import resolve

HASH_LENGTH = 20
MARGIN_RANGE = (1.0, 4.0)   # as the stylesheet's camera.margin


@dataclass(frozen=True)
class StyleSpec:
    """One --style: how a worker loads it, the folder its images go to, and its digest."""
    spec: str        # a built-in name, or the stylesheet's absolute path
    name: str        # the style's name, and the images' folder
    text: str        # the stylesheet's text (a remote worker may not have the file)
    builtin: bool
    digest: str      # of the style file and every file it extends


@dataclass(frozen=True)
class Job:
    styles: Tuple[StyleSpec, ...]
    size: Tuple[int, int] = (256, 256)
    supersample: int = 1
    angles: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    fit: bool = False                # tight framing of the visible atoms, as `molview render --fit`
    margin: Optional[float] = None   # the camera's framing margin; None: the style's own
    antialias: bool = True           # FXAA after the effects, as `molview render`

    @property
    def options_digest(self) -> str:
        options = {"size": list(self.size), "supersample": self.supersample,
                   "angles": list(self.angles), "fit": self.fit, "margin": self.margin,
                   "antialias": self.antialias, "molstyle": __version__}
        return _digest(json.dumps(options, sort_keys=True))

    def options(self) -> dict:
        return {"styles": [s.name for s in self.styles], "size": f"{self.size[0]}x{self.size[1]}",
                "supersample": self.supersample, "view": list(self.angles), "fit": self.fit,
                "margin": self.margin, "antialias": self.antialias}


def make_job(styles: Sequence[str], size=(256, 256), supersample=1, angles=(0.0, 0.0, 0.0),
             fit=False, margin=None, antialias=True) -> Job:
    """Every style loaded once here, so a broken stylesheet stops the run before any work."""
    specs = tuple(style_spec(s) for s in (styles or ["default"]))
    names = [s.name for s in specs]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise MolstyleError(f"--style {', '.join(repeated)}: given twice (each style needs its own "
                            "name for its folder of images)")
    if margin is not None and not MARGIN_RANGE[0] <= float(margin) <= MARGIN_RANGE[1]:
        raise MolstyleError(f"--margin {margin}: expected a framing margin from {MARGIN_RANGE[0]:g} to "
                            f"{MARGIN_RANGE[1]:g} (1.0: the outline touches the smaller side)")
    if fit and margin is not None:
        raise MolstyleError("--fit and --margin: give one or the other (--fit is its own tight margin)")
    if int(supersample) < 1 or max(size) * int(supersample) > MAX_SIDE:
        raise MolstyleError(f"--supersample {supersample}: needs a whole number from 1 to "
                            f"{MAX_SIDE // max(size)} at {size[0]}x{size[1]}")
    return Job(specs, tuple(size), int(supersample), tuple(float(a) for a in angles), bool(fit),
               None if margin is None else float(margin), bool(antialias))


def style_spec(name_or_path: str) -> StyleSpec:
    style = load_style(name_or_path)          # every problem reported now, in the driver
    source = resolve(name_or_path)
    builtin = not Path(str(name_or_path)).is_file()
    text = source.path.read_text(encoding="utf-8")
    files = style_files(name_or_path)
    digest = _digest("\0".join(p.read_text(encoding="utf-8") for p in files))
    spec = str(name_or_path) if builtin else str(source.path.resolve())
    return StyleSpec(spec, slug(style.name), text, builtin, digest)


def item_hash(text: str, style: StyleSpec, job: Job, output: str) -> str:
    return _digest("\0".join((text, style.digest, job.options_digest, output)))


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:HASH_LENGTH]


def slug(text: str, limit: int = 100) -> str:
    """A file-name-safe form of a molecule or style name."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-.")[:limit] or "x"
