"""One file name pattern for every image or file molview writes.

    MOLECULE-STYLE.png          gallery cells (one per molecule and style)
    MOLECULE-STYLE-NNN.png      window screenshots (S), NNN from 001, the first free number
    MOLECULE-STYLE-NNN.EXT      other files saved from the window (views: .view.json)

MOLECULE is the molecule file's name without its format extension (and .gz):
`caffeine`, `4hhb`; where two molecules of a gallery share that stem
(caffeine.xyz, caffeine.sdf) the format is added with an underscore
(`caffeine_xyz`). STYLE is the style's name (a built-in name or the stylesheet's
file stem). Characters other than letters, digits, `_`, `.` and `-` become `-`.
"""
import re
from pathlib import Path
from typing import Iterable, Sequence

MAX_NUMBER = 99999


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", str(text)).strip("-") or "x"


def stem(molecule_name: str, style_name: str) -> str:
    """MOLECULE-STYLE."""
    return f"{slug(molecule_name)}-{slug(style_name)}"


def numbered(folder: Path, base: str, suffix: str, also: Iterable[str] = ()) -> Path:
    """folder/base-NNN.suffix with the first NNN for which no file with this suffix
    (or any suffix in `also`, so a screenshot and its view share a number) exists."""
    suffixes = [suffix, *also]
    for n in range(1, MAX_NUMBER + 1):
        name = f"{base}-{n:03d}"
        if not any((Path(folder) / f"{name}{s}").exists() for s in suffixes):
            return Path(folder) / f"{name}{suffix}"
    raise FileExistsError(f"{folder}: {base}-001 to {base}-{MAX_NUMBER} all exist")


def molecule_labels(file_names: Sequence[str]) -> list:
    """MOLECULE for each file name: its stem, with the format where stems repeat."""
    def parts(name):
        plain = name[:-3] if name.lower().endswith(".gz") else name
        path = Path(plain)
        return path.stem, path.suffix.lstrip(".").lower()
    stems = [parts(n)[0] for n in file_names]
    return [s if stems.count(s) == 1 else f"{s}_{fmt}" if fmt else s
            for s, (_, fmt) in zip(stems, map(parts, file_names))]
