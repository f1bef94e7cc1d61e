"""One ImGui widget per Control (controls.py); what the designer changes goes to `edit`.

`draw_control` returns nothing: a change calls `edit(control, value)` with the
widget's value already brought inside what the loader accepts (controls.coerce),
and the end of a drag calls `done()` so that one drag is one undo step. Help
text is each widget's tooltip; right-click on a value the file sets itself
offers to reset it to the inherited or default value.
"""

from molstyle.editor.controls import coerce, drag_range
from molstyle.editor.selection import draw_selection

KEEP = "(keep)"   # a rule's combo entry that leaves the key out


# where each control (and each entry of an open combo) was last drawn, in window
# units: (x0, y0, x1, y1) by control id, for the tests' simulated input
RECTS = {}


def draw_control(imgui, control, edit, reset, done) -> None:
    imgui.push_id(control.id)
    try:
        _WIDGETS[control.widget](imgui, control, edit)
        record(imgui, control.id)
        _after(imgui, control, reset, done)
    finally:
        imgui.pop_id()


def record(imgui, key: str) -> None:
    low, high = imgui.get_item_rect_min(), imgui.get_item_rect_max()
    RECTS[key] = (low.x, low.y, high.x, high.y)


def _after(imgui, control, reset, done) -> None:
    imgui.set_item_tooltip(control.help + _range_note(control))
    if imgui.is_item_deactivated():
        done()
    if control.own and imgui.begin_popup_context_item("reset"):
        if imgui.selectable("Reset to the inherited or default value", False)[0]:
            reset(control)
        imgui.end_popup()


def _range_note(control) -> str:
    text = control.prop.range_text()
    return f"\n({text})" if text and control.widget not in ("combo", "color") else ""


def _slider(imgui, control, edit) -> None:
    prop, value = control.prop, control.value
    if control.optional and value is None:
        if imgui.button(f"set {control.label}"):
            edit(control, coerce(prop, 1.0))
        return
    if control.optional:
        if imgui.small_button("keep"):
            edit(control, None)
            return
        imgui.same_line()
    flags = imgui.SliderFlags_.always_clamp
    if prop.kind == "int":
        changed, new = imgui.slider_int(control.label, int(value), int(prop.min), int(prop.max), "%d", flags)
    else:
        changed, new = imgui.slider_float(control.label, float(value), prop.min, prop.max, "%.4g", flags)
    if changed:
        edit(control, coerce(prop, new))


def _drag(imgui, control, edit) -> None:
    prop, value = control.prop, control.value
    lo, hi = drag_range(prop, value)
    flags = imgui.SliderFlags_.always_clamp
    if prop.kind == "int":
        changed, new = imgui.drag_int(control.label, int(value), 1.0, int(lo), int(hi), "%d", flags)
    else:
        speed = max(abs(float(value)) * 0.01, 0.001)
        changed, new = imgui.drag_float(control.label, float(value), speed, lo, hi, "%.4g", flags)
    if changed:
        edit(control, coerce(prop, new))


def _checkbox(imgui, control, edit) -> None:
    if control.optional:
        _combo_of(imgui, control, edit, [KEEP, "true", "false"],
                  {None: KEEP, True: "true", False: "false"}.get(control.value, KEEP),
                  lambda word: {"true": True, "false": False}.get(word))
        return
    changed, new = imgui.checkbox(control.label, bool(control.value))
    if changed:
        edit(control, coerce(control.prop, new))


def _color(imgui, control, edit) -> None:
    if control.optional:
        if control.value is None:
            if imgui.button(f"set {control.label}"):
                edit(control, [255, 128, 0])
            return
        if imgui.small_button("keep"):
            edit(control, None)
            return
        imgui.same_line()
    rgb = [c / 255.0 for c in control.value]
    changed, new = imgui.color_edit3(control.label, rgb)
    if changed:
        edit(control, coerce(control.prop, [c * 255.0 for c in new]))


def _combo(imgui, control, edit) -> None:
    items = list(control.choices)
    current = control.value
    if control.optional:
        items = [KEEP] + items
        current = KEEP if current is None else current
    _combo_of(imgui, control, edit, items, current, lambda word: None if word == KEEP else word)


def _combo_of(imgui, control, edit, items, current, value_of) -> None:
    if current not in items:
        items = items + [current]
    if imgui.begin_combo(control.label, str(current)):
        for item in items:
            if imgui.selectable(item, item == current)[0] and item != current:
                edit(control, value_of(item))
            record(imgui, f"{control.id}={item}")
        imgui.end_combo()


def _vector(imgui, control, edit) -> None:
    prop, value = control.prop, [float(v) for v in control.value]
    lo, hi = drag_range(prop, value[0] if value else 0)
    draw = {2: imgui.drag_float2, 3: imgui.drag_float3, 4: imgui.drag_float4}.get(len(value))
    flags = imgui.SliderFlags_.always_clamp
    if draw is None or getattr(prop, "length", None) is None:
        _float_list(imgui, control, edit, value, lo, hi)
        return
    speed = 0.005 if (hi - lo) <= 1.0 else 0.1
    changed, new = draw(control.label, value, speed, lo, hi, "%.3g", flags)
    if changed:
        edit(control, coerce(prop, new))


def _float_list(imgui, control, edit, value, lo, hi) -> None:
    """A list of numbers of any length: one drag box each, remove, add."""
    prop = control.prop
    if not imgui.tree_node(f"{control.label} ({len(value)})"):
        return
    flags = imgui.SliderFlags_.always_clamp
    for i, item in enumerate(value):
        imgui.push_id(i)
        if imgui.small_button("x"):
            edit(control, coerce(prop, value[:i] + value[i + 1:]))
        imgui.same_line()
        changed, new = imgui.drag_float(f"[{i}]", item, max((hi - lo) / 500.0, 0.001), lo, hi, "%.3g", flags)
        if changed:
            edit(control, coerce(prop, value[:i] + [new] + value[i + 1:]))
        imgui.pop_id()
    if imgui.small_button("+"):
        edit(control, coerce(prop, value + [value[-1] if value else max(lo, 0.0)]))
    imgui.tree_pop()


def _names(imgui, control, edit) -> None:
    """An ordered list of instance names: reorder, remove, add from the choices."""
    names = list(control.value)
    imgui.text(control.label)
    imgui.set_item_tooltip(control.help)
    for i, name in enumerate(names):
        imgui.push_id(i)
        imgui.bullet_text(name)
        imgui.same_line()
        if imgui.small_button("^") and i > 0:
            names[i - 1], names[i] = names[i], names[i - 1]
            edit(control, names)
        imgui.same_line()
        if imgui.small_button("v") and i + 1 < len(names):
            names[i + 1], names[i] = names[i], names[i + 1]
            edit(control, names)
        imgui.same_line()
        if imgui.small_button("x"):
            edit(control, names[:i] + names[i + 1:])
        imgui.pop_id()
    spare = [c for c in control.choices if c not in names]
    if spare:
        changed, index = imgui.combo("add effect", -1, spare)
        if changed and index >= 0:
            edit(control, names + [spare[index]])


def _map(imgui, control, edit) -> None:
    """Element symbol -> colour or radius, with add and remove."""
    values = dict(control.value or {})
    entry = control.prop.entry
    if imgui.tree_node(control.label):
        for symbol in sorted(values):
            imgui.push_id(symbol)
            if imgui.small_button("x"):
                edit(control, {k: v for k, v in values.items() if k != symbol})
            imgui.same_line()
            if entry.kind == "color":
                changed, new = imgui.color_edit3(symbol, [c / 255.0 for c in values[symbol]])
                new = [c * 255.0 for c in new]
            else:
                changed, new = imgui.slider_float(symbol, float(values[symbol]), entry.min, entry.max, "%.3g",
                                                  imgui.SliderFlags_.always_clamp)
            if changed:
                edit(control, {**_plain(values), symbol: coerce(entry, new)})
            imgui.pop_id()
        imgui.set_next_item_width(60)
        entered, text = imgui.input_text("add element", "", imgui.InputTextFlags_.enter_returns_true)
        symbol = text.strip().capitalize()
        if entered and symbol and symbol not in values:
            default = [128, 128, 128] if entry.kind == "color" else 1.0
            edit(control, {**_plain(values), symbol: default})
        imgui.tree_pop()


def _plain(values) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()}


def _selection(imgui, control, edit) -> None:
    draw_selection(imgui, control, edit)


_WIDGETS = {"slider": _slider, "drag": _drag, "checkbox": _checkbox, "color": _color, "combo": _combo,
            "vector": _vector, "names": _names, "map": _map, "selection": _selection}
