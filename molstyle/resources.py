"""Where the package data lives: shaders, built-in stylesheets, sample molecules.

In an installed package they are the subpackages molstyle.shaders etc.; in a
source checkout the same folders sit at the top of the repository.
"""
from functools import lru_cache
from importlib import resources
from pathlib import Path

_TOP = Path(__file__).resolve().parent.parent


@lru_cache(maxsize=None)
def _folder(name: str) -> Path:
    try:
        found = Path(str(resources.files(f"molstyle.{name}")))
        if found.is_dir():
            return found
    except (ModuleNotFoundError, TypeError):
        pass
    return _TOP / name


def shaders_dir() -> Path:
    return _folder("shaders")


def stylesheets_dir() -> Path:
    return _folder("stylesheets")


def molecules_dir() -> Path:
    return _folder("molecules")
