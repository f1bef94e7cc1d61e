"""The stylesheet the editor changes: its own JSON, the Style it loads to, undo and save.

Edits name what the designer sees, the effective stylesheet (the file merged
over what it `extends`), and land in the file's own data: a property of an
inherited shader instance becomes an override of just that property, an
inherited list (lights, rules, post effects) is copied in before it changes.
Every edit goes through the loader before it is kept, so a value the loader
would refuse never reaches the window; its message is kept in `error` instead.
The text saved is the text that was loaded, so the file renders what the
window showed.
"""
import copy
import os
from pathlib import Path
from typing import List, Optional, Tuple

from molstyle.errors import MolstyleError
from molstyle.editor.jsontext import rewrite
from molstyle.resources import stylesheets_dir
from molstyle.style.document import Document
from molstyle.style.loader import load_style_text
from molstyle.style.merge import merge_stylesheets
from molstyle.style.model import Style
from molstyle.style.sources import Source, resolve, resolve_extends
from molstyle.style.problems import Problem

LISTS = {("lights",), ("rules",), ("mapping", "post_effects")}   # replaced whole by a child
HISTORY = 200

Snapshot = Tuple[dict, str]


class StyleDocument:
    def __init__(self, spec: str):
        source = resolve(spec)
        self.path: Path = source.path
        self.display = source.display
        self.builtin = source.path.parent.resolve() == stylesheets_dir().resolve()
        self.error: Optional[str] = None      # the last refused edit or failed reload
        self.undo_stack: List[Snapshot] = []
        self.redo_stack: List[Snapshot] = []
        self._gesture = None
        self._read()
        self.saved_text = self.text

    # -- reading ---------------------------------------------------------------------

    def _read(self) -> None:
        document = Document.read(self.path, self.display)
        style = self._load(document.text)   # raises MolstyleError for a broken file
        self.own, self.text, self.style = document.data, document.text, style
        self.inherited = self._inherited(self.own)
        self._signature = signature(self.path)

    def _load(self, text: str) -> Style:
        return load_style_text(text, self.display)

    def _inherited(self, own: dict) -> dict:
        """What the file extends, merged (raw JSON), or {}."""
        data, source, seen = {}, Source(self.path, self.path.stem, self.display), set()
        chain = []
        value = own.get("extends")
        while isinstance(value, str) and len(chain) < 16:
            source = resolve_extends(value, source, lambda message: Problem(self.display, message))
            if source.path.resolve() in seen:
                break
            seen.add(source.path.resolve())
            parent = Document.read(source.path, source.display).data
            chain.append(parent)
            value = parent.get("extends")
        for parent in reversed(chain):
            data = merge_stylesheets(data, parent)
        return data

    @property
    def effective(self) -> dict:
        """The stylesheet as the loader merges it (raw JSON, defaults not filled in)."""
        return merge_stylesheets(self.inherited, self.own) if self.inherited else self.own

    @property
    def modified(self) -> bool:
        return self.text != self.saved_text

    # -- edits -----------------------------------------------------------------------

    def apply(self, change, gesture=None) -> bool:
        """Run `change(own, effective)` on a copy of the file's data; keep it if it loads.
        Edits with the same `gesture` (one slider drag) make one undo step."""
        own = copy.deepcopy(self.own)
        try:
            change(own, self.effective)
            text = rewrite(self.text, own)
            style = self._load(text)
        except MolstyleError as error:
            self.error = str(error)
            return False
        except (KeyError, IndexError, TypeError, ValueError) as error:   # an edit that does not fit
            self.error = f"could not apply the change ({type(error).__name__}: {error})"
            return False
        if text == self.text:
            self.error = None
            return True
        if gesture is None or gesture != self._gesture:
            self._push(self.undo_stack)
            self.redo_stack.clear()
        self._gesture = gesture
        self.own, self.text, self.style, self.error = own, text, style, None
        self.inherited = self._inherited(own)
        return True

    def end_gesture(self) -> None:
        self._gesture = None

    def set(self, path: tuple, value, gesture=None) -> bool:
        """Set the value at `path` of the effective stylesheet; None removes an optional key."""
        def change(own, effective):
            container, key = self._own_container(own, effective, path)
            if value is None:
                container.pop(key, None)
            else:
                container[key] = copy.deepcopy(value)
        return self.apply(change, gesture)

    def reset(self, path: tuple) -> bool:
        """Remove the file's own value at `path`: it takes the inherited or default value."""
        return self.set(path, None)

    def list_edit(self, path: tuple, operation: str, index: int, value=None, to: int = None) -> bool:
        """"insert" value at index, "remove" the item at index, or "move" it to `to`."""
        def change(own, effective):
            container, key = self._own_container(own, effective, path)
            items = container.setdefault(key, [])
            if operation == "insert":
                items.insert(index, copy.deepcopy(value))
            elif operation == "remove":
                del items[index]
            elif operation == "move":
                items.insert(to, items.pop(index))
        return self.apply(change)

    def _own_container(self, own: dict, effective: dict, path: tuple):
        """(dict or list in `own`, key) that holds `path`, made where it is missing."""
        if path[0] == "shaders":
            return self._instance_container(own, effective, path)
        for n in range(1, len(path) + 1):
            head = path[:n]
            if head in LISTS and not _has(own, head):
                _make(own, head[:-1])[head[-1]] = copy.deepcopy(_get(effective, head) or [])
        container = own
        for key in path[:-1]:
            if isinstance(container, dict):
                container = container.setdefault(key, {})
            else:
                container = container[key]
        return container, path[-1]

    def _instance_container(self, own, effective, path):
        """Paths ("shaders", NAME, ...) name an instance; an inherited one gets an override."""
        name = path[1]
        shaders = own.setdefault("shaders", [])
        instance = next((i for i in shaders if i.get("name") == name), None)
        if instance is None:
            inherited = next((i for i in effective.get("shaders", []) if i.get("name") == name), None)
            # not written anywhere: the loader's implicit "default" instance
            shader = inherited["shader"] if inherited else self.style.shaders[name].shader
            instance = {"name": name, "shader": shader}
            shaders.append(instance)
        if path[2:] == ("shader",):
            instance.pop("properties", None)     # another shader's properties mean nothing
            return instance, "shader"
        container = instance
        for key in path[2:-1]:
            container = container.setdefault(key, {})
        return container, path[-1]

    # -- undo ------------------------------------------------------------------------

    def _push(self, stack: List[Snapshot]) -> None:
        stack.append((copy.deepcopy(self.own), self.text))
        del stack[:-HISTORY]

    def undo(self) -> bool:
        return self._step(self.undo_stack, self.redo_stack)

    def redo(self) -> bool:
        return self._step(self.redo_stack, self.undo_stack)

    def _step(self, source: List[Snapshot], target: List[Snapshot]) -> bool:
        if not source:
            return False
        self._push(target)
        self.own, self.text = source.pop()
        self.style = self._load(self.text)
        self.inherited = self._inherited(self.own)
        self._gesture, self.error = None, None
        return True

    # -- files -----------------------------------------------------------------------

    def save(self) -> Path:
        if self.builtin:
            raise MolstyleError(f"{self.display} is a built-in style and read-only: save it as a new file")
        _write(self.path, self.text)
        self.saved_text = self.text
        self._signature = signature(self.path)
        return self.path

    def save_as(self, path) -> Path:
        """Write to a new file and edit that from now on; a relative `extends` is rewritten
        to reach the same stylesheet from the new folder."""
        path = Path(path)
        if path.suffix.lower() != ".json":
            raise MolstyleError(f"{path}: a stylesheet file name ends in .json")
        if not path.parent.is_dir():
            raise MolstyleError(f"{path}: no such folder")
        own, text = self.own, self.text
        extends = own.get("extends")
        if isinstance(extends, str) and extends.lower().endswith(".json"):
            target = (self.path.parent / extends).resolve()
            own = {**own, "extends": os.path.relpath(target, path.parent.resolve())}
            text = rewrite(text, own)
        if "$schema" in own and self.builtin:
            own = {k: v for k, v in own.items() if k != "$schema"}   # relative to the package
            text = rewrite(text, own)
        _write(path, text)
        self.path, self.display, self.builtin = path, str(path), False
        self.own, self.text = own, text
        self.style = self._load(text)
        self.saved_text = text
        self._signature = signature(path)
        return path

    def poll_file(self) -> bool:
        """True when the file changed on disk (not by our save) and the document reloaded.
        The designer's edits before it stay one undo step away; a broken file leaves
        the document as it was, with the loader's message in `error`."""
        now = signature(self.path)
        if now == self._signature:
            return False
        self._signature = now
        before = (copy.deepcopy(self.own), self.text)
        try:
            self._read()
        except MolstyleError as error:
            self.error = f"the file changed on disk and does not load: {error}"
            return False
        if self.text != before[1]:
            self.undo_stack.append(before)
            self.redo_stack.clear()
        self.saved_text, self.error, self._gesture = self.text, None, None
        return True


def signature(path: Path):
    """(mtime in ns, size, inode), or None: how a save from outside is noticed."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size, st.st_ino


def _has(data, path) -> bool:
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return False
        data = data[key]
    return True


def _get(data, path):
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return None
        data = data[key]
    return data


def _make(data: dict, path) -> dict:
    for key in path:
        data = data.setdefault(key, {})
    return data


def _write(path: Path, text: str) -> None:
    """Write whole or not at all: a watcher never sees half a stylesheet."""
    temporary = path.with_name(f".{path.name}.saving")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)
