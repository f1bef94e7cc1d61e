"""What is wrong with a stylesheet, worded for the designer who wrote it.

A Problem prints as `file:line:col: path: message` (or `file: path: message`
where there is no place in the text). A StylesheetError carries every problem
found in one load; its message joins them with "; " so it stays one line.
"""
import difflib
import json
import re
from dataclasses import dataclass, replace
from typing import Iterable, Optional, Sequence

from molstyle.errors import MolstyleError

MAX_REPORTED = 20
_IDENTIFIER = re.compile(r"^[A-Za-z_$][A-Za-z0-9_$]*$")


def format_path(path: Sequence) -> str:
    """("shaders", 1, "properties", "steps") -> "shaders[1].properties.steps"."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
        elif _IDENTIFIER.match(part):
            text += f".{part}" if text else part
        else:
            text += f"[{json.dumps(part)}]"
    return text


def describe(value, limit: int = 60) -> str:
    """A found value as the designer wrote it, shortened."""
    if isinstance(value, dict):
        return "an object {...}"
    text = json.dumps(value, ensure_ascii=False)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def quoted(words: Iterable[str]) -> str:
    return ", ".join(json.dumps(w) for w in words)


def did_you_mean(word, choices: Iterable[str]) -> str:
    """' (did you mean "steps"?)' or ''."""
    if not isinstance(word, str):
        return ""
    choices = list(choices)
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    if not close:
        lowered = {c.lower(): c for c in choices}
        close = [lowered[word.lower()]] if word.lower() in lowered else []
    return f" (did you mean {json.dumps(close[0])}?)" if close else ""


@dataclass(frozen=True)
class Problem:
    file: str
    message: str
    path: tuple = ()
    line: Optional[int] = None
    col: Optional[int] = None
    warning: bool = False   # accepted as read, but worth fixing

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.col}" if self.line else self.file
        if self.warning:
            where += ": warning"
        path = format_path(self.path)
        return f"{where}: {path}: {self.message}" if path else f"{where}: {self.message}"

    def as_warning(self) -> "Problem":
        return replace(self, warning=True)

    def sort_key(self):
        return (self.file, self.line is None, self.line or 0, self.col or 0)


class StylesheetError(MolstyleError):
    """Every problem found in one stylesheet load. `errors`: one printable line each."""

    def __init__(self, problems: Sequence[Problem], warnings: Sequence[str] = ()):
        unique = list(dict.fromkeys(problems))
        unique.sort(key=Problem.sort_key)
        lines = [str(p) for p in unique[:MAX_REPORTED]]
        if len(unique) > MAX_REPORTED:
            lines.append(f"{unique[0].file}: ... and {len(unique) - MAX_REPORTED} more problems")
        super().__init__("; ".join(lines))
        self.problems = tuple(unique)
        self.errors = tuple(lines)
        self.warnings = tuple(warnings)


def fail(file: str, message: str, path: tuple = ()) -> StylesheetError:
    return StylesheetError([Problem(file, message, path)])
