"""The panel's sections: camera, representation, mapping, shaders, lights, rules.

Each section is a collapsing header; a shader instance, a light or a rule is a
tree node inside it with its own buttons (remove, move up / down, the shader
it is an instance of). The controls themselves are widgets.draw_control's.
"""
from typing import List

from molstyle.editor.controls import Group, new_instance_name, new_light
from molstyle.editor.widgets import draw_control, record
from molstyle.shading.registry import POST, registry
from molstyle.style.sources import builtin_names

NO_PARENT = "(none)"
OPEN_AT_START = ("Mapping", "Shaders", "Lights")


class SectionDrawer:
    def __init__(self, panel):
        self.panel = panel

    @property
    def imgui(self):
        return self.panel.imgui

    def draw(self, groups: List[Group]) -> None:
        by_id = {g.id: g for g in groups}
        self._file()
        for key in ("camera", "representation", "mapping"):
            self._plain(by_id[key])
        self._list("Shaders", [g for g in groups if g.shader is not None], self._shader_tools, self._add_shader)
        self._list("Lights", [g for g in groups if g.list_path == ("lights",)], self._item_tools, self._add_light)
        self._list("Rules", [g for g in groups if g.list_path == ("rules",)], self._item_tools, self._add_rule)

    def _header(self, title: str) -> bool:
        imgui = self.imgui
        flags = imgui.TreeNodeFlags_.default_open if title in OPEN_AT_START else 0
        opened = imgui.collapsing_header(title, flags)
        record(imgui, f"header.{title}")
        return opened

    def _controls(self, group: Group) -> None:
        panel = self.panel
        for control in group.controls:
            draw_control(self.imgui, control, panel.edit, panel.reset, panel.done)

    def _plain(self, group: Group) -> None:
        if self._header(group.title):
            self.imgui.push_id(group.id)
            self._controls(group)
            self.imgui.pop_id()

    def _list(self, title, groups, tools, add) -> None:
        imgui = self.imgui
        if not self._header(title):
            return
        imgui.push_id(title)
        for group in groups:
            imgui.push_id(group.id)
            # "###" keeps the node's id (and so its open state) when its summary changes
            opened = imgui.tree_node_ex(f"{group.title}###{group.id}", imgui.TreeNodeFlags_.default_open
                                        if group.shader else 0)
            record(imgui, group.id)
            tools(group)
            if opened:
                self._controls(group)
                imgui.tree_pop()
            imgui.pop_id()
        add()
        imgui.pop_id()

    def _file(self) -> None:
        """The keys about the file itself: its description and what it extends."""
        imgui, panel = self.imgui, self.panel
        document = panel.document
        if not self._header("Stylesheet"):
            return
        entered, text = imgui.input_text("description", document.own.get("description", ""),
                                         imgui.InputTextFlags_.enter_returns_true)
        record(imgui, "description")
        imgui.set_item_tooltip("a line about the style (Enter applies)")
        if entered:
            panel.change(_set_or_drop("description", text.strip()))
        current = document.own.get("extends") or NO_PARENT
        choices = [NO_PARENT] + [n for n in builtin_names() if n != document.path.stem or not document.builtin]
        if current not in choices:
            choices.append(current)
        changed, index = imgui.combo("extends", choices.index(current), choices)
        imgui.set_item_tooltip("the style this one starts from: its own keys override the parent's")
        if changed and choices[index] != current:
            panel.change(_set_or_drop("extends", "" if choices[index] == NO_PARENT else choices[index]))

    # -- per item ------------------------------------------------------------------

    def _item_tools(self, group: Group) -> None:
        """Move up, move down, remove: a light or a rule."""
        imgui, panel = self.imgui, self.panel
        imgui.same_line()
        if imgui.small_button("^") and group.index > 0:
            panel.list_edit(group.list_path, "move", group.index, to=group.index - 1)
        imgui.set_item_tooltip("move up (earlier)")
        imgui.same_line()
        if imgui.small_button("v") and group.index + 1 < group.count:
            panel.list_edit(group.list_path, "move", group.index, to=group.index + 1)
        imgui.set_item_tooltip("move down (later)")
        imgui.same_line()
        if imgui.small_button("x"):
            panel.list_edit(group.list_path, "remove", group.index)
        imgui.set_item_tooltip("remove")

    def _shader_tools(self, group: Group) -> None:
        """The shader an instance is of (same kind only), and remove when nothing inherits it."""
        imgui, panel = self.imgui, self.panel
        kind = registry()[group.shader].kind
        names = [name for name, cls in registry().items() if cls.kind == kind]
        imgui.same_line()
        imgui.set_next_item_width(110)
        changed, index = imgui.combo("##shader", names.index(group.shader), names)
        imgui.set_item_tooltip(registry()[group.shader].summary or "the shader this instance is of")
        if changed and names[index] != group.shader:
            panel.document.set(("shaders", group.title, "shader"), names[index])
            panel._sync()
        if group.removable:
            imgui.same_line()
            if imgui.small_button("x"):
                panel.change(_remove_instance(group.title))
            imgui.set_item_tooltip("remove this shader instance (and its uses in the mapping and rules)")

    # -- adding ----------------------------------------------------------------------

    def _add_shader(self) -> None:
        imgui, panel = self.imgui, self.panel
        names = list(registry())
        imgui.set_next_item_width(160)
        changed, index = imgui.combo("add shader", -1, names)
        imgui.set_item_tooltip("a new instance; a post effect is also appended to mapping.post_effects")
        if changed and index >= 0:
            panel.change(_add_instance(names[index], new_instance_name(panel.document.style, names[index])))

    def _add_light(self) -> None:
        panel = self.panel
        if self.imgui.button("add light"):
            count = len(panel.document.style.lights)
            panel.list_edit(("lights",), "insert", count, new_light())

    def _add_rule(self) -> None:
        panel = self.panel
        if self.imgui.button("add rule"):
            count = len(panel.document.effective.get("rules", []))
            panel.list_edit(("rules",), "insert", count, {"select": {}})


def _set_or_drop(key: str, value: str):
    def change(own, effective):
        if value:
            own[key] = value
        else:
            own.pop(key, None)
    return change


def _add_instance(shader: str, name: str):
    def change(own, effective):
        own.setdefault("shaders", []).append({"name": name, "shader": shader})
        if registry()[shader].kind == POST:
            mapping = own.setdefault("mapping", {})
            if "post_effects" not in mapping:
                mapping["post_effects"] = list(effective.get("mapping", {}).get("post_effects", []))
            mapping["post_effects"].append(name)
    return change


def _remove_instance(name: str):
    def change(own, effective):
        own["shaders"] = [i for i in own.get("shaders", []) if i.get("name") != name]
        mapping = own.get("mapping", {})
        if name in mapping.get("post_effects", []):
            mapping["post_effects"] = [n for n in mapping["post_effects"] if n != name]
        for key in ("atom", "connector"):
            if mapping.get(key) == name:
                del mapping[key]
        for rule in own.get("rules", []):
            for key in ("atom", "connector"):
                if rule.get(key) == name:
                    del rule[key]
    return change
