"""The bundled sample molecules, and the one rule for what a molecule argument means.

Every command that takes a molecule (render, info, the window, gallery, bench)
and the Python API read it through `resolve_molecule`: an existing path is that
file; otherwise a bare name is a bundled sample, by file name (`caffeine.xyz`,
`9bhh.cif.gz`), by stem (`caffeine`, `4hhb`: the first of PREFERENCE where a
stem has several files) or by a short alias (`nacl`). A file in the current
folder always wins over a sample of the same name.
"""
import difflib
from pathlib import Path
from typing import Dict, List

from molstyle.resources import molecules_dir

# Where one stem has several files (4hhb.pdb, 4hhb.cif.gz), the first of these wins.
PREFERENCE = (".pdb", ".cif", ".xyz", ".extxyz", ".sdf", ".mol")
ALIASES = {"nacl": "nacl_rocksalt_3x3x3.extxyz", "mg": "mg_hcp_4x4x3.extxyz"}
_EXTENSIONS = PREFERENCE


def _plain(name: str) -> str:
    return name[:-3] if name.lower().endswith(".gz") else name


def sample_files() -> List[Path]:
    """Every bundled sample molecule file, in name order."""
    folder = molecules_dir()
    return sorted(p for p in folder.iterdir()
                  if p.is_file() and Path(_plain(p.name)).suffix.lower() in _EXTENSIONS)


def sample_names() -> Dict[str, Path]:
    """Every name a sample answers to (file names, stems, aliases) -> its file."""
    files = sample_files()
    by_stem: Dict[str, List[Path]] = {}
    for path in files:
        by_stem.setdefault(Path(_plain(path.name)).stem.lower(), []).append(path)
    names = {}
    for stem, paths in by_stem.items():
        rank = {suffix: i for i, suffix in enumerate(PREFERENCE)}
        paths.sort(key=lambda p: (p.name.lower().endswith(".gz"),
                                  rank.get(Path(_plain(p.name)).suffix.lower(), len(rank))))
        names[stem] = paths[0]
    names.update({alias: molecules_dir() / file for alias, file in ALIASES.items()
                  if (molecules_dir() / file).is_file()})
    names.update({p.name.lower(): p for p in files})
    return names


def is_sample(text: str) -> bool:
    return Path(str(text)).parent == Path(".") and str(text).lower() in sample_names()


def resolve_molecule(text) -> Path:
    """The file a molecule argument names: the path itself when it exists (or has a
    folder part), else the bundled sample of that name, else the path unchanged
    (the reader then says "no such file")."""
    path = Path(text)
    if path.exists() or path.parent != Path("."):
        return path
    return sample_names().get(str(text).lower(), path)


def suggestion(text) -> str:
    """' (did you mean the sample "caffeine.xyz"?)' for a near miss of a sample name, or ''."""
    close = difflib.get_close_matches(str(text).lower(), list(sample_names()), n=1, cutoff=0.75)
    return f" (did you mean the bundled sample {close[0]!r}?)" if close else ""
