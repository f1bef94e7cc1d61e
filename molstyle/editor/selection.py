"""The selection editor: the common keys as plain fields, any selection as raw JSON.

Names (element, residue, chain, atom_name) are typed as comma-separated words,
the flags (protein, ligand, ...) pick any / true / false; everything else
(ranges, not / any / all) is edited as the selection's JSON text, checked
before it is used.
"""
import json
from typing import Dict, Optional

from molstyle.molecule.selection import KEYS

NAME_KEYS = tuple(k for k, (kind, _) in KEYS.items() if kind == "strings")
FLAG_KEYS = tuple(k for k, (kind, _) in KEYS.items() if kind == "flag")
ANY = "any"

_drafts: Dict[str, str] = {}   # raw JSON being typed, by control id


def with_names(selection: Optional[dict], key: str, text: str) -> dict:
    """The selection with `key` set to the comma-separated names in `text` (none: removed)."""
    names = [word.strip() for word in text.replace(";", ",").split(",") if word.strip()]
    updated = {k: v for k, v in (selection or {}).items() if k != key}
    if names:
        updated[key] = names
    return updated


def with_flag(selection: Optional[dict], key: str, word: str) -> dict:
    updated = {k: v for k, v in (selection or {}).items() if k != key}
    if word in ("true", "false"):
        updated[key] = word == "true"
    return updated


def parse_raw(text: str):
    """(selection, None) or (None, what is wrong with the text)."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        return None, f"not JSON: {error.msg} at line {error.lineno} column {error.colno}"
    if not isinstance(value, dict):
        return None, "a selection is a JSON object, e.g. {\"residue\": [\"HEM\"]}"
    unknown = [k for k in value if k not in KEYS]
    if unknown:
        return None, f"unknown selection key {unknown[0]!r} (known: {', '.join(KEYS)})"
    return value, None


def draw_selection(imgui, control, edit) -> None:
    selection = dict(control.value) if control.value else {}
    if not imgui.tree_node(control.label):
        imgui.set_item_tooltip(control.help)
        return
    imgui.set_item_tooltip(control.help)
    for key in NAME_KEYS:
        shown = ", ".join(selection.get(key, [])) if isinstance(selection.get(key), (list, tuple)) else ""
        entered, text = imgui.input_text(key, shown, imgui.InputTextFlags_.enter_returns_true)
        imgui.set_item_tooltip(KEYS[key][1] + "\n(comma-separated; Enter applies)")
        if entered:
            edit(control, with_names(selection, key, text))
    for key in FLAG_KEYS:
        current = {True: "true", False: "false"}.get(selection.get(key), ANY)
        items = [ANY, "true", "false"]
        changed, index = imgui.combo(key, items.index(current), items)
        imgui.set_item_tooltip(KEYS[key][1])
        if changed:
            edit(control, with_flag(selection, key, items[index]))
    raw = json.dumps(_plain(selection))
    draft = _drafts.get(control.id, raw)
    _, draft = imgui.input_text_multiline("JSON", draft, imgui.ImVec2(-1, 54))
    imgui.set_item_tooltip("the whole selection as JSON (docs/rules.md); Apply checks and uses it")
    _drafts[control.id] = draft
    if draft != raw:
        if imgui.small_button("Apply"):
            value, problem = parse_raw(draft)
            if problem:
                _drafts[control.id + "!"] = problem
            else:
                _drafts.pop(control.id, None)
                _drafts.pop(control.id + "!", None)
                edit(control, value)
        imgui.same_line()
        if imgui.small_button("Revert"):
            _drafts.pop(control.id, None)
    problem = _drafts.get(control.id + "!")
    if problem:
        imgui.text_colored(imgui.ImVec4(1.0, 0.45, 0.4, 1.0), problem)
    imgui.tree_pop()


def _plain(value):
    if isinstance(value, dict) or hasattr(value, "items"):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value
