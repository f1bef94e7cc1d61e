"""One stylesheet file: its text parsed as strict JSON, within limits, with positions.

Syntax errors point at file:line:col. Beyond what `json` checks we refuse NaN and
Infinity (not JSON), numbers too large to be finite, keys written twice (which
one would win is the kind of silent surprise a designer cannot see), files over
MAX_BYTES, nesting deeper than MAX_DEPTH (found by a flat scan of the text, so
any depth is one message, never a RecursionError) and more than MAX_VALUES
values, which bounds what every later step costs. `Document.problem` places a later
error (schema, reference) at the line and column of the value it is about.
"""
import json
import math
import os
import re
import stat
from functools import cached_property
from json.decoder import scanstring
from collections import Counter
from typing import Dict, Tuple

from molstyle.style.problems import Problem, StylesheetError

MAX_BYTES = 1 << 20
MAX_DEPTH = 32
MAX_VALUES = 4096   # numbers, texts, lists and objects, counted together

_WS = re.compile(r"[ \t\n\r]*")
_SCALAR = re.compile(r"-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][-+]?\d+)?|true|false|null")
_BRACKET = re.compile(r'"(?:\\.|[^"\\])*"|[\[\]{}]')


class _Object(dict):
    """A parsed JSON object that remembers keys it saw more than once."""

    duplicates: Tuple[str, ...] = ()


def _pairs(pairs):
    obj = _Object(pairs)
    if len(obj) != len(pairs):
        counts = Counter(key for key, _ in pairs)
        obj.duplicates = tuple(key for key in obj if counts[key] > 1)
    return obj


class _NotJSON(ValueError):
    """A number token that JSON (or a finite float) cannot hold; `token` is its text."""

    def __init__(self, message: str, token: str):
        super().__init__(message)
        self.token = token


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _NotJSON(f"the number {text} is too large", text)
    return value


def _reject_constant(name: str):
    raise _NotJSON(f"{name} is not a JSON number", name)


def _outside_strings(text: str, pattern: str):
    """Offset of the first match of `pattern` that is not inside a JSON string."""
    for match in re.finditer(r'"(?:\\.|[^"\\])*"|(' + pattern + ")", text):
        if match.group(1):
            return match.start(1)
    return None


def _too_large(file: str) -> StylesheetError:
    return StylesheetError([Problem(file, f"larger than {MAX_BYTES // 1024} KiB, too large for a stylesheet")])


class Document:
    """A parsed stylesheet file. `data` is plain dicts, lists and scalars."""

    def __init__(self, text: str, file: str, data=None):
        """Parse `text`; or, given `data` (a merge of files), keep it: no text, no positions."""
        self.text = text
        self.file = file
        self.size = 0   # how many values the file holds (set by parsing)
        self.data = self._parse() if data is None else data

    @classmethod
    def read(cls, path, file: str) -> "Document":
        """Read a stylesheet file; `file` is how messages name it."""
        try:
            # non-blocking: a FIFO must not hang the open; it is then refused as not a regular file
            with open(os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0)), "rb") as handle:
                if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                    raise StylesheetError([Problem(file, "not a regular file (a stylesheet is a JSON text file)")])
                raw = handle.read(MAX_BYTES + 1)
        except OSError as error:
            raise StylesheetError([Problem(file, f"cannot read: {error.strerror or error}")]) from None
        if len(raw) > MAX_BYTES:
            raise _too_large(file)
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as error:
            line = raw[:error.start].count(b"\n") + 1
            col = error.start - raw.rfind(b"\n", 0, error.start)
            raise StylesheetError([Problem(file, "not UTF-8 text (a stylesheet is a JSON text file)",
                                           line=line, col=col)]) from None
        return cls(text, file)

    def _parse(self):
        if len(self.text) > MAX_BYTES:   # characters: at least as many bytes
            raise _too_large(self.file)
        try:
            data = json.loads(self.text, object_pairs_hook=_pairs, parse_float=_finite,
                              parse_constant=_reject_constant)
        except json.JSONDecodeError as error:
            raise self._syntax(error.msg, error.lineno, error.colno) from None
        except RecursionError:
            raise self._too_deep() from None
        except _NotJSON as error:
            offset = _outside_strings(self.text, re.escape(error.token))
            raise self._error(f"invalid JSON: {error}", offset) from None
        except ValueError:   # an integer past Python's digit limit
            raise self._error("invalid JSON: a number with far too many digits",
                              _outside_strings(self.text, r"-?\d{1000,}")) from None
        self.size = self._check_depth(data)
        self._check_duplicates(data)
        return data

    def _syntax(self, message: str, line: int, col: int) -> StylesheetError:
        if not self.text.strip():
            return StylesheetError([Problem(self.file, "the file is empty (the smallest stylesheet is {})")])
        hint = " (JSON has no trailing commas or comments, and keys need double quotes)" \
            if message.startswith(("Expecting property name", "Expecting value")) else ""
        return StylesheetError([Problem(self.file, f"invalid JSON: {message}{hint}", line=line, col=col)])

    def _error(self, message: str, offset=None, path=()) -> StylesheetError:
        return StylesheetError([self.problem(path, message, offset)])

    def _check_depth(self, data) -> int:
        """How many values data holds; refuses too deep or too many."""
        stack, count = [(data, 1)], 0
        while stack:
            value, depth = stack.pop()
            count += 1
            if depth > MAX_DEPTH:
                raise self._too_deep()
            if count > MAX_VALUES:
                raise StylesheetError([Problem(self.file, f"more than {MAX_VALUES} values (numbers, texts, "
                                               "lists and objects), too many for a stylesheet")])
            children = value.values() if isinstance(value, dict) else value if isinstance(value, list) else ()
            stack.extend((child, depth + 1) for child in children)
        return count

    def _too_deep(self) -> StylesheetError:
        """Placed at the first bracket past MAX_DEPTH, found without recursion."""
        depth, offset = 0, None
        for match in _BRACKET.finditer(self.text):
            char = match.group()
            depth += char in "[{"
            depth -= char in "]}"
            if depth > MAX_DEPTH:
                offset = match.start()
                break
        return self._error(f"nested deeper than {MAX_DEPTH} levels", offset if offset is not None else 0)

    def _check_duplicates(self, data):
        message = "this key is written twice in the same object, keep one of them"
        problems = [self.problem(path + (key,), message, at_key=True)
                    for path, obj in _objects(data) for key in obj.duplicates]
        if problems:
            raise StylesheetError(problems)

    # --- positions --------------------------------------------------------------

    def problem(self, path: tuple, message: str, offset=None, *, at_key: bool = False) -> Problem:
        """A Problem at `path`, placed at its value (or its key) in the text where it is there."""
        if offset is None:
            offset = (self._keys if at_key else self._values).get(tuple(path))
        if offset is None:
            return Problem(self.file, message, tuple(path))
        line = self.text.count("\n", 0, offset) + 1
        col = offset - self.text.rfind("\n", 0, offset)
        return Problem(self.file, message, tuple(path), line, col)

    def has(self, path: tuple) -> bool:
        return tuple(path) in self._values

    @cached_property
    def _positions(self) -> Tuple[Dict[tuple, int], Dict[tuple, int]]:
        values: Dict[tuple, int] = {}
        keys: Dict[tuple, int] = {}
        if self.text:
            _Locator(self.text, values, keys).value(0, ())
        return values, keys

    @property
    def _values(self):
        return self._positions[0]

    @property
    def _keys(self):
        return self._positions[1]


def _objects(data, path=()):
    """(path, object) for every _Object in the data that saw duplicate keys."""
    if isinstance(data, _Object) and data.duplicates:
        yield path, data
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for key, child in items:
        yield from _objects(child, path + (key,))


class _Locator:
    """Records the offset of every value and key of a text already known to be valid JSON."""

    def __init__(self, text: str, values: Dict[tuple, int], keys: Dict[tuple, int]):
        self.text, self.values, self.keys = text, values, keys

    def _skip(self, i: int) -> int:
        return _WS.match(self.text, i).end()

    def value(self, i: int, path: tuple) -> int:
        i = self._skip(i)
        self.values[path] = i
        char = self.text[i]
        if char == "{":
            return self._container(i, path, "}", self._member)
        if char == "[":
            return self._container(i, path, "]", self._item)
        if char == '"':
            return scanstring(self.text, i + 1)[1]
        return _SCALAR.match(self.text, i).end()

    def _container(self, i: int, path: tuple, close: str, member) -> int:
        i = self._skip(i + 1)
        if self.text[i] == close:
            return i + 1
        index = 0
        while True:
            i = self._skip(member(i, path, index))
            if self.text[i] == close:
                return i + 1
            i, index = i + 1, index + 1   # past the comma

    def _member(self, i: int, path: tuple, _index: int) -> int:
        i = self._skip(i)
        key, end = scanstring(self.text, i + 1)
        self.keys[path + (key,)] = i
        colon = self._skip(end)
        return self.value(colon + 1, path + (key,))

    def _item(self, i: int, path: tuple, index: int) -> int:
        return self.value(i, path + (index,))
