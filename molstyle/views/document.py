"""A view document: JSON text <-> ViewDocument (a camera View, a frame, a size).

Read like a stylesheet: strict JSON with positions (style/document.py), then the
schema; each problem is one `file:line:col: path: message` and they are reported
together as one MolstyleError. Saving writes every number with repr precision, so
a saved view reproduces the picture exactly.
"""
import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np

from molstyle import fileio
from molstyle.errors import MolstyleError
from molstyle.providers.camera import View, rotation_matrix
from molstyle.style.document import Document
from molstyle.style.problems import Problem, StylesheetError, describe, did_you_mean
from molstyle.views.schema import KEYS, SCHEMA_ID, validator

SUFFIX = ".view.json"
ROTATION_TOLERANCE = 1e-6


@dataclass(frozen=True)
class ViewDocument:
    view: View = View()
    frame: Optional[int] = None            # from 1; None: the first (or what the caller says)
    size: Optional[Tuple[int, int]] = None


def load_view(path, display: Optional[str] = None) -> ViewDocument:
    """A view file, or a MolstyleError naming the file (and line, column, path)."""
    display = display or str(path)
    if not Path(path).is_file():
        raise MolstyleError(f"{display}: no such view file")
    try:
        text = Path(path).read_bytes().decode("utf-8-sig")
    except (OSError, UnicodeDecodeError):
        text = None   # Document.read says what is wrong
    if text is not None and not text.strip():
        raise MolstyleError(f"{display}: the file is empty (the smallest view is {{}})")
    document = Document.read(path, display)
    return view_from_data(document.data, document)


def parse_view(text: str, source: str = "<view>") -> ViewDocument:
    if not text.strip():
        raise MolstyleError(f"{source}: the text is empty (the smallest view is {{}})")
    return view_from_data(None, Document(text, source))


def view_from_data(data, document: Optional[Document] = None, source: str = "<view>") -> ViewDocument:
    """A view document from parsed JSON data (a dict); `document` places messages in its text."""
    document = document or Document("", source, _plain(data, source))
    data = document.data
    problems = _schema_problems(document) or _rotation_problems(document)
    if problems:
        raise StylesheetError(problems)
    view = View(zoom=float(data.get("zoom", 1.0)))
    if "rotation" in data:
        view = replace(view, rotation=_rotation(data["rotation"]), oriented=False)
    if "center" in data:
        view = replace(view, center=tuple(float(v) for v in data["center"]))
    if "pan" in data:
        view = replace(view, pan=tuple(float(v) for v in data["pan"]))
    if "extent" in data:
        view = replace(view, extent=float(data["extent"]))
    if "projection" in data:
        view = replace(view, orthographic=data["projection"] == "orthographic")
    size = tuple(data["size"]) if "size" in data else None
    return ViewDocument(view, data.get("frame"), size)


def view_to_data(document: ViewDocument) -> dict:
    """The JSON data of a view; a resolved View (oriented False) writes its whole rotation."""
    view = document.view
    data = {"$schema": SCHEMA_ID}
    if not view.oriented:
        data["rotation"] = [[float(v) for v in row] for row in np.asarray(view.rotation)]
    elif not np.array_equal(view.rotation, np.eye(3)):
        raise ValueError("a turn after the default orientation: resolve the view first")
    data["zoom"] = float(view.zoom)
    if view.center is not None:
        data["center"] = [float(v) for v in view.center]
    if any(view.pan):
        data["pan"] = [float(v) for v in view.pan]
    if view.extent is not None:
        data["extent"] = float(view.extent)
    if view.orthographic is not None:
        data["projection"] = "orthographic" if view.orthographic else "perspective"
    if document.frame is not None:
        data["frame"] = int(document.frame)
    if document.size is not None:
        data["size"] = [int(v) for v in document.size]
    return data


def view_text(document: ViewDocument) -> str:
    """One key a line (a rotation row a line): short enough to read, exact to the last digit."""
    lines = []
    for key, value in view_to_data(document).items():
        if key == "rotation":
            rows = ",\n    ".join(json.dumps(row) for row in value)
            lines.append(f'  "rotation": [\n    {rows}\n  ]')
        else:
            lines.append(f"  {json.dumps(key)}: {json.dumps(value)}")
    return "{\n" + ",\n".join(lines) + "\n}\n"


def save_view(document: ViewDocument, path) -> None:
    """Replaces `path` whole, or leaves what was there (fileio.replace)."""
    try:
        fileio.replace_text(path, view_text(document))
    except OSError as error:
        raise MolstyleError(f"{path}: cannot write the view ({fileio.reason(error)})") from None


# -- checks ---------------------------------------------------------------------------

def _plain(data, source: str):
    """Python data (tuples, numpy numbers) as JSON would give it, or one clear error."""
    try:
        return json.loads(json.dumps(data, allow_nan=False, default=_number))
    except (TypeError, ValueError) as error:
        raise MolstyleError(f"{source}: not JSON data ({error})") from None


def _number(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a JSON value")


def _schema_problems(document: Document) -> List[Problem]:
    data = document.data
    if not isinstance(data, dict):
        return [document.problem((), f"a view is an object {{...}}, found {describe(data)}")]
    problems = []
    for key in data:
        if key not in KEYS:
            problems.append(document.problem((key,), f"unknown key {json.dumps(key)}{did_you_mean(key, KEYS)}, "
                                             f"expected one of {', '.join(k for k in KEYS if k != '$schema')}",
                                             at_key=True))
    for key, value in data.items():
        if key in KEYS and not validator().is_valid({key: value}):
            problems.append(document.problem((key,), f"expected {KEYS[key][1]}, found {describe(value)}"))
    return problems


def _rotation_problems(document: Document) -> List[Problem]:
    value = document.data.get("rotation")
    if value is None or not isinstance(value[0], list):
        return []
    matrix = np.asarray(value, np.float64)
    if not (np.allclose(matrix @ matrix.T, np.eye(3), atol=ROTATION_TOLERANCE)
            and abs(np.linalg.det(matrix) - 1.0) < ROTATION_TOLERANCE):
        return [document.problem(("rotation",), "not a rotation: the rows must be perpendicular unit "
                                 "vectors with determinant +1 (or give three angles [x, y, z])")]
    return []


def _rotation(value) -> np.ndarray:
    if isinstance(value[0], list):
        return np.asarray(value, np.float64)
    return rotation_matrix(*(float(v) for v in value))


def view_path(folder: Path, stem: str) -> Path:
    """The first free `STEM-NNN.view.json` in folder (NNN from 001)."""
    return next(p for p in (Path(folder) / f"{stem}-{n:03d}{SUFFIX}" for n in range(1, 100000))
                if not p.exists())

