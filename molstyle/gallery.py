"""The gallery: every style on every molecule, as PNGs and one static contact sheet.

A style designer compares styles side by side: one column per style (its name,
description and stylesheet text under the header), one row per molecule. The
page is plain HTML with relative image paths, so the folder can be zipped,
served or opened from disk. Everything renders in one GL context. Image names
are MOLECULE-STYLE.png (naming.py), made unique (`a b.xyz` and `a-b.xyz`
get two files), and every file is written whole or not at all (fileio).
"""
import html
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple
from urllib.parse import quote

from molstyle import fileio, naming
from molstyle.errors import MolstyleError, printable
from molstyle.molecule import read_molecule
from molstyle.molecule.model import Molecule
from molstyle.molecule.samples import resolve_molecule, sample_files
from molstyle.naming import molecule_labels
from molstyle.style.loader import load_style
from molstyle.style.model import Style
from molstyle.style.sources import builtin_names, resolve

INDEX = "index.html"


@dataclass(frozen=True)
class Column:
    """One style: its name, the Style, and the stylesheet file's text."""
    name: str
    style: Style
    text: str


@dataclass(frozen=True)
class Row:
    """One molecule, named by its file; `label` is MOLECULE in its image names (naming.py)."""
    name: str
    molecule: Molecule
    path: Optional[Path] = None
    label: str = ""


# -- what to show -----------------------------------------------------------------------

def default_molecule_files() -> List[Path]:
    """The bundled sample molecules, in name order."""
    return sample_files()


def molecule_path(text: str) -> Path:
    """A molecule argument: a file, or the name of a bundled sample (molecule/samples.py)."""
    return resolve_molecule(text)


def load_columns(styles: Optional[Sequence[str]] = None) -> List[Column]:
    names = list(styles) if styles else builtin_names()
    columns = []
    for name in names:
        style = load_style(name)
        text = resolve(name).path.read_text(encoding="utf-8")
        columns.append(Column(style.name, style, text))
    _check_unique([c.name for c in columns], "style")
    return columns


def load_rows(molecules: Optional[Sequence[str]] = None) -> List[Row]:
    paths = [molecule_path(m) for m in molecules] if molecules else default_molecule_files()
    labels = molecule_labels([path.name for path in paths])
    rows = [Row(path.name, read_molecule(path), path, label) for path, label in zip(paths, labels)]
    _check_unique([r.name for r in rows], "molecule")
    return rows


def _check_unique(names: Sequence[str], what: str) -> None:
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise MolstyleError(f"gallery: the {what} {', '.join(repeated)} is given twice "
                            "(each needs its own name for its images)")


# -- rendering --------------------------------------------------------------------------

def image_name(row: Row, column: Column) -> str:
    """MOLECULE-STYLE.png (naming.py) for one cell on its own."""
    return f"{naming.stem(row.label or molecule_labels([row.name])[0], column.name)}.png"


def image_names(rows: Sequence[Row], columns: Sequence[Column]) -> Dict[Tuple[int, int], str]:
    """(row index, column index) -> MOLECULE-STYLE.png (naming.py), distinct for every
    cell even where two names slug alike ("a b.xyz", "a-b.xyz") or differ only in case."""
    row_slugs = _unique_slugs(r.label or molecule_labels([r.name])[0] for r in rows)
    column_slugs = _unique_slugs(c.name for c in columns)
    names, taken = {}, set()
    for i, row_slug in enumerate(row_slugs):
        for j, column_slug in enumerate(column_slugs):
            base, n = naming.stem(row_slug, column_slug), 1
            while (base if n == 1 else f"{base}-{n}").lower() in taken:   # "a-b"+"c" and "a"+"b-c"
                n += 1
            name = base if n == 1 else f"{base}-{n}"
            taken.add(name.lower())
            names[i, j] = f"{name}.png"
    return names


def _unique_slugs(names) -> List[str]:
    slugs: List[str] = []
    taken = set()
    for name in names:
        slug, n = _slug(name), 1
        while (slug if n == 1 else f"{slug}-{n}").lower() in taken:   # case-insensitive file systems
            n += 1
        slug = slug if n == 1 else f"{slug}-{n}"
        taken.add(slug.lower())
        slugs.append(slug)
    return slugs


def _slug(text: str) -> str:
    return naming.slug(text).strip("-.") or "x"   # no hidden files (".x")


def output_files(out_dir: Path, rows: Sequence[Row], columns: Sequence[Column]) -> List[Path]:
    """Every file the gallery writes: the images and index.html."""
    names = image_names(rows, columns)
    return [Path(out_dir) / name for name in names.values()] + [Path(out_dir) / INDEX]


def check_output(out_dir: Path, rows: Sequence[Row], columns: Sequence[Column]) -> None:
    """Before any rendering: the folder can be made and written, no output is a folder
    or one of the inputs (a molecule or stylesheet file). MolstyleError otherwise."""
    what = f"-o {out_dir}"
    fileio.check_folder(out_dir, what)
    inputs = [r.path for r in rows] + [c.style.source for c in columns]
    for path in output_files(out_dir, rows, columns):
        if path.is_dir():
            raise MolstyleError(f"{what}: {path} is a folder, so the gallery cannot write it")
        fileio.refuse_inputs([path], inputs, what)


def render_gallery(columns: Sequence[Column], rows: Sequence[Row], out_dir: Path,
                   size: Tuple[int, int] = (320, 240), angles=(0.0, 0.0, 0.0),
                   progress: Optional["Progress"] = None) -> Path:
    """Renders every cell into out_dir and writes index.html; returns its path."""
    from molstyle.render.context import headless_context  # GL only when rendering
    from molstyle.render.headless import render_array, save_png
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    progress = progress or Progress(len(rows) * len(columns), enabled=False)
    names = image_names(rows, columns)
    ctx = headless_context()   # one context for the whole gallery
    try:
        for i, row in enumerate(rows):
            for j, column in enumerate(columns):
                progress.step(f"{row.name} / {column.name}")
                image = render_array(row.molecule, column.style, size=size, angles=angles, ctx=ctx,
                                     antialias=True)
                save_png(image, out_dir / names[i, j])
    finally:
        progress.close()
    index = out_dir / INDEX
    try:
        fileio.replace_text(index, contact_sheet(columns, rows, size))
    except OSError as error:
        raise MolstyleError(f"{index}: cannot write the page ({fileio.reason(error)})") from None
    return index


# -- the page ---------------------------------------------------------------------------

_CSS = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ddd; padding: 6px; vertical-align: top; text-align: left; }
thead th { max-width: WIDTHpx; }
th .description { font-weight: normal; color: #555; }
pre { max-height: 24em; overflow: auto; font-size: 11px; background: #f6f6f6; padding: 6px; }
td img { display: block; }
"""


def contact_sheet(columns: Sequence[Column], rows: Sequence[Row], size: Tuple[int, int]) -> str:
    """The index page: styles across, molecules down, stylesheet text under each header."""
    names = image_names(rows, columns)
    head = "".join(_header(column) for column in columns)
    body = "\n".join(_row(row, [names[i, j] for j in range(len(columns))], columns, size)
                     for i, row in enumerate(rows))
    css = _CSS.replace("WIDTH", str(size[0]))
    return printable(f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>molstyle gallery</title>\n<style>{css}</style>\n</head>\n<body>\n"
            f"<h1>molstyle gallery</h1>\n<p>{len(columns)} styles &times; {len(rows)} molecules, "
            f"{size[0]}&times;{size[1]} pixels each.</p>\n"
            f"<table>\n<thead><tr><th>molecule</th>{head}</tr></thead>\n<tbody>\n{body}\n"
            f"</tbody>\n</table>\n</body>\n</html>\n")


def _header(column: Column) -> str:
    e = html.escape
    return (f"<th><div class=\"style\">{e(column.name)}</div>"
            f"<div class=\"description\">{e(column.style.description)}</div>"
            f"<details><summary>stylesheet</summary><pre>{e(column.text)}</pre></details></th>")


def _row(row: Row, images: Sequence[str], columns: Sequence[Column], size: Tuple[int, int]) -> str:
    e = html.escape
    m = row.molecule
    label = f"<th>{e(row.name)}<div class=\"description\">{m.n_atoms} atoms, {m.n_bonds} bonds</div></th>"
    cells = "".join(
        f"<td><img src=\"{e(quote(image))}\" width=\"{size[0]}\" height=\"{size[1]}\" "
        f"alt=\"{e(row.name)} in {e(c.name)}\" title=\"{e(row.name)} in {e(c.name)}\"></td>"
        for image, c in zip(images, columns))
    return f"<tr>{label}{cells}</tr>"


# -- progress ---------------------------------------------------------------------------

class Progress:
    """A bar on stderr: redrawn in place on a terminal, one line per step in a log."""

    def __init__(self, total: int, enabled: bool = True, stream=None, width: int = 24):
        self.total, self.done, self.width = max(1, total), 0, width
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.started = time.perf_counter()
        self.tty = getattr(self.stream, "isatty", lambda: False)()

    def step(self, label: str) -> None:
        """Announce the step about to run."""
        if self.enabled:
            self._draw(label)
        self.done += 1

    def _draw(self, label: str) -> None:
        filled = round(self.width * self.done / self.total)
        elapsed = time.perf_counter() - self.started
        text = f"[{'#' * filled}{'.' * (self.width - filled)}] {self.done + 1}/{self.total} {label} ({elapsed:.0f} s)"
        self.stream.write(f"\r\x1b[K{text}" if self.tty else text + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            elapsed = time.perf_counter() - self.started
            text = f"[{'#' * self.width}] {self.done}/{self.total} done ({elapsed:.0f} s)"
            self.stream.write(f"\r\x1b[K{text}\n" if self.tty else text + "\n")
            self.stream.flush()

