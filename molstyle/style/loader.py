"""Stylesheet (built-in name, file or text) -> Style, or every problem at once.

The steps, per file: parse strict JSON (document.py), repair near-misses with
a warning (coerce.py), check against the schema (schema.py, messages.py) and
what the schema cannot say (checks.py). Then follow `extends` to the parent
and do the same, merge parent and child (merge.py), check the merged mapping,
and build the typed Style (build.py). Problems found at one step are reported
together in one StylesheetError.
"""
import json
from pathlib import Path
from typing import List, Tuple, Union

from molstyle.style.build import build_style
from molstyle.style.checks import (file_problems, mapping_problems, shaderless_problems,
                                   unseen_warnings, unused_instances)
from molstyle.style.coerce import repair
from molstyle.style.document import MAX_VALUES, Document
from molstyle.style.merge import inherit_shaders, merge_stylesheets
from molstyle.style.messages import schema_problems
from molstyle.style.model import Style
from molstyle.style.problems import Problem, StylesheetError
from molstyle.style.rules import MAX_TERMS, selection_terms
from molstyle.style.schema import validator
from molstyle.style.sources import Source, resolve, resolve_extends

MAX_EXTENDS = 16

Layer = Tuple[Source, Document]


def load_style(name_or_path: Union[str, Path]) -> Style:
    """A built-in style ("education") or a stylesheet file, as a Style."""
    source = resolve(name_or_path)
    return _load(source, Document.read(source.path, source.display))


def load_style_text(text: str, source: str = "<stylesheet>") -> Style:
    """A stylesheet given as text; `source` names it in messages and anchors `extends`."""
    path = Path(source)
    return _load(Source(path, path.stem or "stylesheet", source), Document(text, source))


def load_style_data(data, source: str = "<style dict>", name: str = "custom") -> Style:
    """A stylesheet given as Python data (what json.load gives). Messages name
    `source` and the JSON path, as for a file (there is no line or column);
    `extends` resolves from the current folder."""
    try:
        plain = json.loads(json.dumps(data, allow_nan=False))
    except (TypeError, ValueError) as error:
        raise StylesheetError([Problem(source, f"not JSON data ({error})")]) from None
    return _load(Source(Path(source), name, source), Document("", source, plain))


def style_files(name_or_path: Union[str, Path]) -> List[Path]:
    """The stylesheet file and every file it extends, for a watcher to watch.

    Best effort: a broken file still yields itself (and the files up to it),
    and a parent that cannot be found now (deleted, or renamed away for a moment
    by an editor's save) yields the path it would have, so that fixing the edit,
    or the parent's return, is noticed.
    """
    source = resolve(name_or_path)
    files = [source.path]
    try:
        document = Document.read(source.path, source.display)
        while isinstance(document.data, dict) and isinstance(document.data.get("extends"), str):
            value, here = document.data["extends"], document
            try:
                source = resolve_extends(value, source, lambda message: here.problem(("extends",), message))
            except StylesheetError:
                if value.lower().endswith(".json") and not Path(value).is_absolute() and "\0" not in value:
                    files.append(source.path.parent / value)
                break
            if source.path in files or len(files) > MAX_EXTENDS:
                break
            files.append(source.path)
            document = Document.read(source.path, source.display)
    except (StylesheetError, TypeError):
        pass
    return files


def _check_file(document: Document) -> Tuple[List[str], list]:
    warnings = repair(document)
    problems = _cost_problems(document) or schema_problems(document)
    return warnings, problems or file_problems(document)


def _cost_problems(document: Document) -> List[Problem]:
    """Checked before the schema: what applying the rules would cost (the schema bounds each part)."""
    terms = selection_terms(document.data)
    if terms <= MAX_TERMS:
        return []
    return [document.problem(("rules",), f"the rules' selections hold {terms} selections and keys, "
                             f"at most {MAX_TERMS} are allowed (each is one pass over every atom)")]


def _layers(source: Source, document: Document, warnings: List[str]) -> List[Layer]:
    """The file and its chain of parents, child first, each checked on its own."""
    layers: List[Layer] = []
    problem = None   # reports at the `extends` that reached the current file
    while True:
        found, problems = _check_file(document)
        if problems and layers and not _stylesheet_shaped(document.data):
            # a file reached through `extends` that is some other JSON: say so, never echo its content
            raise StylesheetError([problem(f"{source.display} is not a stylesheet (its top level must be "
                                           "an object of stylesheet sections)")], warnings)
        warnings.extend(found)
        if problems:
            raise StylesheetError(problems, warnings)
        layers.append((source, document))
        value = document.data.get("extends")
        if value is None:
            return layers
        here = document

        def problem(message, here=here):
            return here.problem(("extends",), message)

        parent = resolve_extends(value, source, problem)
        chain = [s.path.resolve() for s, _ in layers]
        if parent.path.resolve() in chain:
            names = " -> ".join([s.display for s, _ in layers] + [parent.display])
            raise StylesheetError([problem(f"these stylesheets extend each other in a cycle: {names}")], warnings)
        if len(layers) >= MAX_EXTENDS:
            raise StylesheetError([problem(f"more than {MAX_EXTENDS} stylesheets extend one another")], warnings)
        source, document = parent, Document.read(parent.path, parent.display)
        if sum(doc.size for _, doc in layers) + document.size > MAX_VALUES:
            # one limit for the whole chain, so no chain of legal files costs more than one file may
            raise StylesheetError([problem(f"this stylesheet and those it extends hold more than {MAX_VALUES} "
                                           "values together, too many for a stylesheet")], warnings)


def _stylesheet_shaped(data) -> bool:
    """An object whose keys are all stylesheet keys (its problems may then be shown in full)."""
    return isinstance(data, dict) and all(key in validator().schema["properties"] for key in data)


def _load(source: Source, document: Document) -> Style:
    warnings: List[str] = []
    layers = _layers(source, document, warnings)
    data = layers[-1][1].data
    for _, child in reversed(layers[:-1]):
        if inherit_shaders(child.data, data):   # now its properties can be read and checked
            found, problems = _check_file(child)
            warnings.extend(w for w in found if w not in warnings)
            if problems:
                raise StylesheetError(problems, warnings)
        data = merge_stylesheets(data, child.data)
    shaderless = shaderless_problems([doc for _, doc in layers])
    if shaderless:
        raise StylesheetError(shaderless, warnings)

    def problem(path, message):
        # Reported where the value was written: the nearest file that has it.
        owner = next((doc for _, doc in layers if doc.has(path)), document)
        return owner.problem(path, message)

    # a single file was checked whole already; a merge is checked again (it may combine into nonsense)
    merged = schema_problems(Document("", document.file, data)) if len(layers) > 1 else []
    problems = merged or mapping_problems(data, problem)
    if problems:
        raise StylesheetError(problems, warnings)
    warnings.extend(w for w in unseen_warnings(data, [doc for _, doc in layers]) if w not in warnings)
    top_names = {inst.get("name") for inst in document.data.get("shaders", [])}
    for name in unused_instances(data):
        if name in top_names:
            warnings.append(str(Problem(document.file, f"shader instance {json.dumps(name)} is not used by the "
                                "mapping (name it in mapping.atom, mapping.connector or mapping.post_effects)",
                                warning=True)))
    return build_style(data, name=source.name, source=source.display, warnings=warnings)
