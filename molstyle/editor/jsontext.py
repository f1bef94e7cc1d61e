"""Write changed JSON data back into its original text, keeping what did not change.

`rewrite(text, new)` walks the old and the new data together: a value that did
not change keeps its text exactly (spacing, number spelling, line breaks); an
object keeps its members' order and the separators between them, a new member
goes at its end in the style of its siblings; a list whose items only changed
in place keeps its layout. Only values that changed are written afresh, short
ones on one line as the built-in stylesheets do.
"""
import json
import re
from typing import List, Tuple

_WS = re.compile(r"[ \t\r\n]*")
_DECODER = json.JSONDecoder()
INLINE_WIDTH = 88      # a new object or list on one line when it fits


def rewrite(text: str, new) -> str:
    """`text` (valid JSON) with its data replaced by `new`."""
    start = _WS.match(text).end()
    old, end = _DECODER.raw_decode(text, start)
    if isinstance(old, dict) and not old and isinstance(new, dict) and new:
        return text[:start] + block(new) + text[end:]   # a new file's first keys: one a line
    return text[:start] + _patch(text, start, end, old, new) + text[end:]


def _kind(value) -> str:
    """The JSON type (a dict subclass is an object; 1, 1.0 and true differ)."""
    for kind, types in (("bool", bool), ("object", dict), ("array", list), ("int", int), ("float", float)):
        if isinstance(value, types):
            return kind
    return type(value).__name__


def _same(a, b) -> bool:
    """Equal and of the same JSON types all the way down."""
    if _kind(a) != _kind(b):
        return False
    if isinstance(a, dict):
        return list(a) == list(b) and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b


def _patch(text: str, start: int, end: int, old, new) -> str:
    if _same(old, new):
        return text[start:end]
    if isinstance(old, dict) and isinstance(new, dict) and old:
        return _patch_object(text, start, end, old, new)
    if isinstance(old, list) and isinstance(new, list) and old:
        return _patch_list(text, start, end, old, new)
    return dumps(new, _indent_at(text, start))


# -- containers -----------------------------------------------------------------------

def _members(text: str, start: int, close: str, keyed: bool) -> List[Tuple[int, int, int, object, object]]:
    """(item start, value start, value end, key, value) for each member of the container at `start`."""
    found = []
    i = _WS.match(text, start + 1).end()
    while text[i] != close:
        item = i
        key = None
        if keyed:
            key, i = _DECODER.raw_decode(text, i)
            i = _WS.match(text, i).end() + 1            # past the colon
            i = _WS.match(text, i).end()
        value, after = _DECODER.raw_decode(text, i)
        found.append((item, i, after, key, value))
        i = _WS.match(text, after).end()
        if text[i] == ",":
            i = _WS.match(text, i + 1).end()
    return found


def _layout(text: str, start: int, end: int, members):
    """(opening text, separators between members, closing text, separator for a new member)."""
    opening = text[start:members[0][0]]
    separators = [text[a[2]:b[0]] for a, b in zip(members, members[1:])]
    closing = text[members[-1][2]:end]
    if separators:
        spare = separators[-1]
    elif "\n" in opening:
        spare = "," + opening[opening.index("\n"):]
    else:
        spare = ", "
    return opening, separators, closing, spare


def _patch_object(text, start, end, old, new) -> str:
    members = _members(text, start, "}", keyed=True)
    opening, separators, closing, spare = _layout(text, start, end, members)
    by_key = {m[3]: m for m in members}
    # members that stay keep their order; a moved one is treated as new
    kept = [k for k in old if k in new]
    order = [k for k in new if k in old]
    if kept != order:
        return dumps(new, _indent_at(text, start))
    pieces, previous = [], None
    indent = _indent_at(text, members[0][0])
    for key, value in new.items():
        member = by_key.get(key)
        if member is not None:
            item, vstart, vend, _, ovalue = member
            body = text[item:vstart] + _patch(text, vstart, vend, ovalue, value)
            index = members.index(member)
            sep = separators[index - 1] if previous is not None and index > 0 and previous == index - 1 else spare
            previous = index
        else:
            body = json.dumps(key, ensure_ascii=False) + ": " + dumps(value, indent)
            sep = spare
        pieces.append(body if not pieces else sep + body)
    if not pieces:
        return "{}"
    return opening + "".join(pieces) + closing


def _patch_list(text, start, end, old, new) -> str:
    members = _members(text, start, "]", keyed=False)
    opening, separators, closing, spare = _layout(text, start, end, members)
    if not new:
        return "[]"
    indent = _indent_at(text, members[0][0])
    pieces = []
    for i, (value, match) in enumerate(zip(new, _match_items(old, new))):
        if match is not None:
            _, vstart, vend, _, ovalue = members[match]
            body = _patch(text, vstart, vend, ovalue, value)
        else:
            body = dumps(value, indent)
        sep = separators[i - 1] if 0 < i <= len(separators) else spare
        pieces.append(body if not pieces else sep + body)
    return opening + "".join(pieces) + closing


def _match_items(old, new) -> list:
    """For each new item, the old item whose text it starts from, or None: an equal
    item (the same place first; moved, inserted or removed neighbours), else the
    unused old item at the same place (changed in place)."""
    matches, used = [], set()
    for i, value in enumerate(new):
        places = ([i] if i < len(old) else []) + list(range(len(old)))
        j = next((j for j in places if j not in used and _same(old[j], value)), None)
        matches.append(j)
        if j is not None:
            used.add(j)
    for i, j in enumerate(matches):
        if j is None and i < len(old) and i not in used and _kind(old[i]) == _kind(new[i]):
            matches[i] = i
            used.add(i)
    return matches


# -- new values -------------------------------------------------------------------------

def _indent_at(text: str, offset: int) -> str:
    """The whitespace that starts the line `offset` is on."""
    line = text.rfind("\n", 0, offset) + 1
    return _WS.match(text, line).group(0).replace("\n", "").replace("\r", "")


def dumps(value, indent: str = "", step: str = "  ") -> str:
    """A value written afresh: on one line when short, otherwise one member a line."""
    inline = _inline(value)
    if not isinstance(value, (dict, list)) or len(inline) + len(indent) <= INLINE_WIDTH:
        return inline
    inner = indent + step
    if isinstance(value, dict):
        body = (",\n" + inner).join(f"{json.dumps(k, ensure_ascii=False)}: {dumps(v, inner, step)}"
                                    for k, v in value.items())
        return "{\n" + inner + body + "\n" + indent + "}"
    body = (",\n" + inner).join(dumps(v, inner, step) for v in value)
    return "[\n" + inner + body + "\n" + indent + "]"


def _inline(value) -> str:
    """One line, spaced as the built-in stylesheets are: { "a": [1, 2] }."""
    if isinstance(value, dict):
        items = ", ".join(f"{json.dumps(k, ensure_ascii=False)}: {_inline(v)}" for k, v in value.items())
        return "{ " + items + " }" if items else "{}"
    if isinstance(value, list):
        return "[" + ", ".join(_inline(v) for v in value) + "]"
    return json.dumps(value, ensure_ascii=False)


def block(data: dict, step: str = "  ") -> str:
    """A top-level object written afresh: each section on its own line."""
    body = (",\n" + step).join(f"{json.dumps(k, ensure_ascii=False)}: {dumps(v, step, step)}"
                               for k, v in data.items())
    return "{\n" + step + body + "\n}"
