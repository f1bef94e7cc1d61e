"""Checks on output paths, made before any work, so a long run cannot fail at its end."""
import os
from pathlib import Path
from typing import Iterable

from molstyle import fileio
from molstyle.errors import MolstyleError


def check_output_file(path, what: str, inputs: Iterable = ()) -> Path:
    """A file that can be written: its folder exists and takes files, it is no folder
    itself and not one of the inputs. MolstyleError otherwise."""
    path = Path(path)
    if os.path.isdir(path):
        raise MolstyleError(f"{what}: is a folder")
    folder = path.parent
    if not folder.is_dir():
        raise MolstyleError(f"{what}: folder {folder} does not exist")
    fileio.check_folder(folder, what, make=False)
    fileio.refuse_inputs([path], inputs, what)
    return path
