"""Where a stylesheet comes from: a built-in style name or a file path.

`molview --style education` and `--style education.json` find the built-in
style unless a file of that name exists. An `extends` value is a built-in name
or a relative .json path, resolved (symlinks too) from the folder of the file
that writes it, and must stay inside that folder tree and reach a regular .json
file: a stylesheet is data and must not be able to make the program read, or
echo the keys of, anything else.
"""
import json
import os
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional

from molstyle.resources import stylesheets_dir
from molstyle.style.problems import Problem, StylesheetError, did_you_mean


@dataclass(frozen=True)
class Source:
    path: Path
    name: str       # the style's name: the built-in name or the file's stem
    display: str    # how messages name the file


def builtin_names() -> List[str]:
    return sorted(p.stem for p in stylesheets_dir().glob("*.json"))


def _builtin(text: str) -> Optional[Source]:
    """The built-in style a bare name ("education" or "education.json") means, if any."""
    if "/" in text or "\\" in text:
        return None
    stem = text[:-5] if text.lower().endswith(".json") else text
    if stem in builtin_names():
        path = stylesheets_dir() / f"{stem}.json"
        return Source(path, stem, str(path))
    return None


def _file(path: Path, display: str) -> Source:
    return Source(path, path.stem, display)


def resolve(name_or_path) -> Source:
    """The stylesheet a command-line or API argument names."""
    text = str(name_or_path)
    path = Path(text)
    if path.is_file():
        return _file(path, text)
    found = _builtin(text)
    if found:
        return found
    reason = "is a folder, not a stylesheet" if path.is_dir() else \
        "is not a regular file (a FIFO or a device is never read)" if path.exists() else \
        "no such file, and no built-in style of that name" + did_you_mean(path.stem, builtin_names())
    raise StylesheetError([Problem(text, f"{reason} (built-in styles: {', '.join(builtin_names())})")])


def resolve_builtin(name: str) -> Source:
    """A built-in style by name only (`molview styles --path NAME`): never a file."""
    found = _builtin(str(name))
    if found:
        return found
    raise StylesheetError([Problem(str(name), "no built-in style of that name" + did_you_mean(str(name), builtin_names())
                                   + f" (built-in styles: {', '.join(builtin_names())})")])


def resolve_extends(value: str, parent: Source, problem) -> Source:
    """The stylesheet an `extends` value in `parent` names; `problem(message)` reports."""
    is_json = value.lower().endswith(".json")
    if is_json:
        found = _inside(value, parent, problem)
        if found:
            return found
    found = _builtin(value)
    if found:
        return found
    only = f"extends names a built-in style ({', '.join(builtin_names())}) or a .json stylesheet"
    if not is_json:
        hint = did_you_mean(value, builtin_names())
        raise StylesheetError([problem(f"{json.dumps(value)} is neither a built-in style{hint} nor a .json file, "
                                       f"and {only}")])
    raise StylesheetError([problem(f"no file {json.dumps(value)} next to this stylesheet "
                                   f"(looked for {parent.path.parent / value}), and {only}")])


def _inside(value: str, parent: Source, problem) -> Optional[Source]:
    """The file a relative .json path reaches inside the parent's folder tree (None: no such file)."""
    rule = "extends takes a path relative to this stylesheet that stays inside its folder"
    if "\0" in value:
        raise StylesheetError([problem(f"{json.dumps(value)} holds a NUL character, which no file name has")])
    if Path(value).is_absolute() or value.startswith("~"):
        raise StylesheetError([problem(f"{json.dumps(value)} is an absolute path: {rule}")])
    folder = parent.path.parent.resolve()
    target = (parent.path.parent / value).resolve()
    if folder not in target.parents:
        raise StylesheetError([problem(f"{json.dumps(value)} leads outside {folder}: {rule}")])
    try:
        mode = os.stat(target).st_mode
    except OSError:
        return None
    if not stat.S_ISREG(mode):
        raise StylesheetError([problem(f"no file {json.dumps(value)} next to this stylesheet: "
                                       f"{target} is not a regular file")])
    if target.suffix.lower() != ".json":
        raise StylesheetError([problem(f"{json.dumps(value)} is a link to {target.name}, not to a .json file")])
    return Source(target, Path(value).stem, str(Path(parent.display).parent / value))
