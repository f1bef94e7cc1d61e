"""A small GLSL preprocessor: `#include`, defines, and `#line` bookkeeping.

Shader files under shaders/ start with `#version 300 es`. The preprocessor puts
that line first, then the defines, then the body with every `#include "file"`
expanded (each file at most once, so includes need no guards and cannot recurse),
and a `#line` before each stretch so compiler messages point at the real file
and line. GLSL ES numbers source strings rather than naming them, so the result
carries the table that maps numbers back to file names.

`#include NAME` with a bare identifier includes the file named by the define
NAME: that is how the scene shader pulls in the object shader's shading function.
"""
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Mapping, Tuple

from molstyle.errors import MolstyleError

VERSION = "#version 300 es"
_INCLUDE = re.compile(r'^\s*#\s*include\s+(?:"([^"]+)"|([A-Za-z_]\w*))\s*$')
_VERSION = re.compile(r"^\s*#\s*version\b")
_MESSAGE_PLACE = re.compile(r"\b(\d+):(\d+)")


@dataclass(frozen=True)
class Source:
    text: str
    files: Tuple[str, ...]   # source-string number -> file path (relative to the root)

    def explain(self, message: str) -> str:
        """Rewrite `N:LINE` places in a compiler message as `file:LINE`."""
        def name(match):
            index = int(match.group(1))
            if index < len(self.files):
                return f"{self.files[index]}:{match.group(2)}"
            return match.group(0)
        return _MESSAGE_PLACE.sub(name, message)


def _define_lines(defines: Mapping[str, object]) -> List[str]:
    lines = []
    for key, value in sorted(defines.items()):
        if value is True or value is None:
            lines.append(f"#define {key}")
        elif value is not False:
            lines.append(f"#define {key} {value}")
    return lines


def preprocess(root: Path, path: str, defines: Mapping[str, object] = None) -> Source:
    """Expand `path` (relative to `root`) into one GLSL ES 3.00 source string."""
    defines = dict(defines or {})
    files: List[str] = []
    out: List[str] = [VERSION] + _define_lines(defines)
    _expand(Path(root), path, defines, files, out, included=set())
    return Source("\n".join(out) + "\n", tuple(files))


def _expand(root: Path, path: str, defines: Dict, files: List[str], out: List[str],
            included: set) -> None:
    if path in included:
        return
    included.add(path)
    try:
        lines = (root / path).read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise MolstyleError(f"shader file {path}: cannot read it ({error.strerror})") from None
    index = len(files)
    files.append(path)
    out.append(f"#line 1 {index}")
    for number, line in enumerate(lines, start=1):
        if _VERSION.match(line):
            out.append("")  # keep the line count; the version line is already first
            continue
        match = _INCLUDE.match(line)
        if not match:
            out.append(line)
            continue
        target = match.group(1) or _define_target(match.group(2), defines, path, number)
        _expand(root, target, defines, files, out, included)
        out.append(f"#line {number + 1} {index}")


def _define_target(name: str, defines: Mapping, path: str, number: int) -> str:
    value = defines.get(name)
    if not isinstance(value, str):
        raise MolstyleError(f"shader file {path}:{number}: #include {name} needs a define {name} naming a file")
    return value.strip('"')
