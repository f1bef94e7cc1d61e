"""The style editor panel in the window: ImGui over the window's own GL context.

The window hands the panel its input first (`on_key`, `on_mouse_button`, ...;
True: the panel used it) and calls `poll` each step and `draw` after each frame.
An edit is applied the way a live reload is: the window's live style becomes
the document's Style and the renderer's set_style rebuilds only what changed
(a property change updates uniforms only).
"""
import time
from pathlib import Path
from typing import List, Optional

from molstyle.editor import handles
from molstyle.editor.controls import panel_model
from molstyle.editor.document import StyleDocument, signature
from molstyle.editor.gl import ImGuiRenderer
from molstyle.editor.imgui_io import ImGuiInput
from molstyle.editor.sections import SectionDrawer
from molstyle.errors import MolstyleError

WIDTH = 380            # panel width in window units
SETTLE_FRAMES = 3      # frames drawn after an input, so ImGui's queued events all land
MAX_QUEUED_FRAMES = 240
LABELS = 130          # window units kept for the labels right of the widgets
HANDLE_RADIUS = 9.0    # light handle, window units
ERROR = (1.0, 0.45, 0.4, 1.0)


def load_imgui():
    try:
        from imgui_bundle import imgui
    except ImportError:
        raise MolstyleError("the style editor needs imgui-bundle: pip install 'molstyle[editor]'") from None
    return imgui


class EditorPanel:
    def __init__(self, window):
        self.window = window
        self.imgui = imgui = load_imgui()
        self.context = imgui.create_context()
        io = imgui.get_io()
        io.set_ini_filename(None)              # no imgui.ini in the designer's folder
        io.config_error_recovery_enable_assert = False   # a fault mid-frame is recovered, not raised
        imgui.style_colors_dark()
        imgui.get_style().set_color_(imgui.Col_.window_bg, imgui.ImVec4(0.11, 0.11, 0.12, 0.94))
        try:
            self.gl = ImGuiRenderer(window.ctx, imgui)
        except Exception:
            imgui.destroy_context(self.context)
            raise
        self.input = ImGuiInput(window.glfw, imgui)
        self.visible = True
        self.document: Optional[StyleDocument] = None
        self._documents = {}
        self.load_error: Optional[str] = None
        self.status = ""
        self.save_as_path = ""
        self._open_save_as = False
        self.popup = None        # the modal dialog open now, if any
        self._spec = None
        self._broken_signature = None
        self._frames = SETTLE_FRAMES
        self._last_time = time.monotonic()
        self._rect = (0.0, 0.0, 0.0, 0.0)
        self._cursor = tuple(window.glfw.get_cursor_pos(window.handle))
        self._handles: List[tuple] = []        # (light index, x, y) on screen
        self._dragging: Optional[int] = None   # the light whose handle is held
        self.sections = SectionDrawer(self)
        self._open()

    # -- the document ----------------------------------------------------------------

    def _open(self) -> None:
        live = self.window.styles.current
        self._spec = live.spec
        try:
            # each --style keeps its document, unsaved edits and undo while another is shown
            self.document = self._documents.get(live.spec) or StyleDocument(live.spec)
            self._documents[live.spec] = self.document
            self.document.poll_file()
            self.load_error = None
            self._sync()
            self.save_as_path = str(Path.cwd() / f"{self.document.path.stem}.json") \
                if self.document.builtin else str(self.document.path)
        except MolstyleError as error:
            self.document, self.load_error = None, str(error)
            self._broken_signature = _signature_of(live.spec)

    def _sync(self) -> None:
        """The document's Style on screen, through the live-reload path."""
        live = self.window.styles.current
        if self.document is None or live.style is self.document.style:
            return
        live.style = self.document.style
        self.window.renderer.set_style(self.document.style)
        self.window.dirty = True

    def edit(self, control, value) -> None:
        self.document.set(control.path, value, gesture=control.id)
        self._sync()

    def reset(self, control) -> None:
        self.document.reset(control.path)
        self._sync()

    def done(self) -> None:
        if self.document is not None:
            self.document.end_gesture()

    def list_edit(self, path, operation, index, value=None, to=None) -> None:
        self.document.list_edit(path, operation, index, value, to)
        self._sync()

    def change(self, change) -> None:
        self.document.apply(change)
        self._sync()

    def undo(self) -> None:
        if self.document is not None and self.document.undo():
            self._sync()

    def redo(self) -> None:
        if self.document is not None and self.document.redo():
            self._sync()

    def save(self) -> None:
        if self.document is None:
            return
        if self.document.builtin:
            self._open_save_as = True
            return
        try:
            self.status = f"saved {self.document.save()}"
        except (OSError, MolstyleError) as error:
            self.status = f"not saved: {error}"

    def save_as(self, path: str) -> bool:
        from molstyle.window.styles import LiveStyle
        try:
            saved = self.document.save_as(Path(path).expanduser())
        except (OSError, MolstyleError) as error:
            self.status = f"not saved: {error}"
            return False
        styles = self.window.styles
        styles.styles[styles.index] = LiveStyle(str(saved))   # the window now watches the new file
        self._spec = str(saved)
        self._documents[self._spec] = self.document
        self.document.display = str(saved)
        self.status = f"saved {saved}"
        self._sync()
        return True

    # -- the window's calls ----------------------------------------------------------

    def poll(self) -> bool:
        """Follow the current style and the file on disk; True while a frame is wanted."""
        if not self.visible:
            return False
        if self.window.styles.current.spec != self._spec:
            self._open()
            self._frames = SETTLE_FRAMES
        elif self.document is None:
            if _signature_of(self._spec) != self._broken_signature:
                self._open()
                self._frames = SETTLE_FRAMES
        elif self.document.poll_file():
            self.status = "reloaded: the file changed on disk (Ctrl+Z brings back the panel's edits)"
            self._sync()
            self._frames = SETTLE_FRAMES
        return self._frames > 0

    def on_key(self, key, scancode, action, mods) -> bool:
        if not self.visible:
            return False
        g = self.window.glfw
        self.input.key(key, action, mods)
        self._wake()
        if action in (g.PRESS, g.REPEAT) and mods & g.MOD_CONTROL:
            shift = bool(mods & g.MOD_SHIFT)
            command = {g.KEY_Z: self.redo if shift else self.undo, g.KEY_Y: self.redo,
                       g.KEY_S: (lambda: setattr(self, "_open_save_as", True)) if shift else self.save}.get(key)
            if command is not None:
                command()
                return True
        return self.input.wants_keyboard

    def on_char(self, codepoint: int) -> None:
        if self.visible:
            self.input.char(codepoint)
            self._wake()

    def on_mouse_button(self, button, action, mods) -> bool:
        if not self.visible:
            return False
        g = self.window.glfw
        self.input.button(button, action)
        self._wake()
        if action == g.RELEASE:
            if self._dragging is not None:
                self._dragging = None
                self.done()
            return False
        x, y = self._cursor
        if button == g.MOUSE_BUTTON_LEFT and not self._over_panel(x, y):
            hit = next((i for i, hx, hy in self._handles
                        if (hx - x) ** 2 + (hy - y) ** 2 <= HANDLE_RADIUS ** 2), None)
            if hit is not None:
                self._dragging = hit
                return True
        return self._over_panel(x, y) or self.input.wants_mouse

    def on_cursor(self, x, y) -> bool:
        if not self.visible:
            return False
        self._cursor = (float(x), float(y))
        self.input.cursor(x, y)
        self._wake()
        if self._dragging is not None:
            self._drag_light(self._dragging, (x, y))
            return True
        return self.input.wants_mouse

    def on_scroll(self, dx, dy) -> bool:
        if not self.visible:
            return False
        self.input.scroll(dx, dy)
        self._wake()
        return self.input.wants_mouse or self._over_panel(*self._cursor)

    def _wake(self) -> None:
        """ImGui takes queued input at most one change of a key or button a frame: draw
        enough frames for everything queued, and a few more to settle."""
        self._frames = min(max(self._frames, SETTLE_FRAMES) + 2, MAX_QUEUED_FRAMES)

    def _over_panel(self, x, y) -> bool:
        left, top, width, height = self._rect
        return left <= x < left + width and top <= y < top + height

    def _drag_light(self, index: int, xy) -> None:
        style = self.document.style if self.document else None
        if style is None or index >= len(style.lights):
            return
        camera = self.window.renderer.camera()
        size = self.window.glfw.get_window_size(self.window.handle)
        position = handles.dragged_position(style.lights[index], camera, xy, size)
        self.document.set(("lights", index, "position"), position, gesture=f"handle.{index}")
        self._sync()

    # -- drawing ---------------------------------------------------------------------

    def draw(self) -> None:
        """One frame of the panel over the window's frame. A fault in the panel hides
        it with a message rather than taking the window down."""
        if not self.visible:
            return
        try:
            self._frame()
        except Exception as error:   # noqa: BLE001  (the window must stay up)
            self.visible = False
            try:
                self.imgui.end_frame()   # the frame it was in: ImGui recovers its stacks
            except Exception:            # noqa: BLE001
                pass
            print(f"molview: error: the style editor stopped ({type(error).__name__}: {error}); "
                  "press E to open it again", file=self.window.err, flush=True)

    def _frame(self) -> None:
        imgui, window = self.imgui, self.window
        imgui.set_current_context(self.context)
        size = window.glfw.get_window_size(window.handle)
        if min(size) <= 0:
            return
        io = imgui.get_io()
        io.display_size = imgui.ImVec2(*size)
        scale = (window.fb_size[0] / size[0], window.fb_size[1] / size[1])
        io.display_framebuffer_scale = imgui.ImVec2(*scale)
        now = time.monotonic()
        io.delta_time = max(now - self._last_time, 1e-4)
        self._last_time = now
        imgui.new_frame()
        self._build(size)
        imgui.render()
        self.gl.render(imgui.get_draw_data(), window.ctx.screen, window.fb_size, scale)
        self._frames = max(0, self._frames - 1)

    def _build(self, size) -> None:
        imgui = self.imgui
        width = min(WIDTH, size[0] * 0.6)
        imgui.set_next_window_pos(imgui.ImVec2(size[0] - width, 0))
        imgui.set_next_window_size(imgui.ImVec2(width, size[1]))
        flags = imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_resize | imgui.WindowFlags_.no_collapse
        imgui.begin("Style editor", None, flags)
        pos, extent = imgui.get_window_pos(), imgui.get_window_size()
        self._rect = (pos.x, pos.y, extent.x, extent.y)
        self._header()
        imgui.push_item_width(-LABELS)
        if self.document is not None:
            self.sections.draw(panel_model(self.document))
            self._draw_handles(size)
        imgui.pop_item_width()
        self._save_as_popup()
        imgui.end()

    def _header(self) -> None:
        imgui, doc = self.imgui, self.document
        if doc is None:
            imgui.text_colored(imgui.ImVec4(*ERROR), "The stylesheet does not load:")
            imgui.text_wrapped(self.load_error or "")
            imgui.text_wrapped("Fix the file: the panel reloads when it is saved.")
            return
        name = doc.display + (" (built-in, read-only)" if doc.builtin else "") + (" *" if doc.modified else "")
        imgui.text_wrapped(name)
        if imgui.button("Save" if not doc.builtin else "Save as..."):
            self.save()
        imgui.set_item_tooltip("Ctrl+S")
        imgui.same_line()
        if not doc.builtin and imgui.button("Save as..."):
            self._open_save_as = True
        imgui.same_line()
        imgui.begin_disabled(not doc.undo_stack)
        if imgui.button("Undo"):
            self.undo()
        imgui.set_item_tooltip("Ctrl+Z")
        imgui.end_disabled()
        imgui.same_line()
        imgui.begin_disabled(not doc.redo_stack)
        if imgui.button("Redo"):
            self.redo()
        imgui.set_item_tooltip("Ctrl+Shift+Z")
        imgui.end_disabled()
        if doc.error:
            imgui.text_colored(imgui.ImVec4(*ERROR), "Not applied:")
            imgui.text_wrapped(doc.error)
        elif self.status:
            imgui.text_wrapped(self.status)
        imgui.separator()

    def _save_as_popup(self) -> None:
        imgui = self.imgui
        if self._open_save_as:
            imgui.open_popup("Save stylesheet as")
            self._open_save_as = False
        opened, _ = imgui.begin_popup_modal("Save stylesheet as", None, imgui.WindowFlags_.always_auto_resize)
        self.popup = "save as" if opened else None
        if not opened:
            return
        imgui.text("A new stylesheet file (.json):")
        _, self.save_as_path = imgui.input_text("##path", self.save_as_path)
        if imgui.button("Save") and self.save_as(self.save_as_path):
            imgui.close_current_popup()
        imgui.same_line()
        if imgui.button("Cancel"):
            imgui.close_current_popup()
        imgui.end_popup()

    def _draw_handles(self, size) -> None:
        """A ring per light where it shines from; drag it to move the light."""
        imgui = self.imgui
        camera = self.window.renderer.camera()
        draw = imgui.get_background_draw_list()
        self._handles = []
        for i, light in enumerate(self.document.style.lights):
            xy = handles.to_screen(handles.handle_view_point(light, camera), camera, size)
            if xy is None or self._over_panel(*xy):
                continue
            self._handles.append((i, *xy))
            fill = imgui.get_color_u32(imgui.ImVec4(*(c / 255 for c in light.color), 0.9))
            ring = imgui.get_color_u32(imgui.ImVec4(0.1, 0.1, 0.1, 1.0))
            draw.add_circle_filled(imgui.ImVec2(*xy), HANDLE_RADIUS, fill)
            draw.add_circle(imgui.ImVec2(*xy), HANDLE_RADIUS, ring, 0, 2.0)
            draw.add_text(imgui.ImVec2(xy[0] + HANDLE_RADIUS + 2, xy[1] - 7), ring, f"L{i + 1}")

    def release(self) -> None:
        for document in self._documents.values():
            if document.modified:
                print(f"molview: warning: the style editor's changes to {document.display} were not saved",
                      file=self.window.err, flush=True)
        self.imgui.set_current_context(self.context)
        self.gl.release()
        self.imgui.destroy_context(self.context)


def _signature_of(spec):
    try:
        from molstyle.style.sources import resolve
        return signature(resolve(spec).path)
    except MolstyleError:
        return None
