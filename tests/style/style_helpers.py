"""Helpers for the stylesheet tests: load a stylesheet, collect its problems."""
import json

import pytest

from molstyle.style.loader import load_style_text
from molstyle.style.problems import StylesheetError


def problems_of(data, source="t.json"):
    """The error lines a stylesheet (dict or text) gives; fails if it loads."""
    text = data if isinstance(data, str) else json.dumps(data)
    with pytest.raises(StylesheetError) as caught:
        load_style_text(text, source=source)
    return list(caught.value.errors)


def only_problem(data, source="t.json"):
    found = problems_of(data, source)
    assert len(found) == 1, found
    return found[0]


def at(text: str, needle: str, last: bool = False, source: str = "t.json") -> str:
    """"t.json:1:COL", COL the 1-based column of `needle` (its last occurrence if `last`) in one-line `text`."""
    return f"{source}:1:{(text.rindex(needle) if last else text.index(needle)) + 1}"


def one_line(data) -> str:
    return json.dumps(data)
