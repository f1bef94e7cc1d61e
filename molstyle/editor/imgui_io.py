"""The window's glfw input, forwarded to Dear ImGui's IO.

The window keeps its own callbacks; while the panel is open it hands each event
here first and skips its own handling when ImGui wants the mouse or keyboard
(a drag on a slider must not also turn the molecule).
"""


def key_map(glfw, imgui):
    """glfw key code -> imgui.Key, for the keys widgets use (text editing, navigation)."""
    K = imgui.Key
    named = {
        glfw.KEY_TAB: K.tab, glfw.KEY_LEFT: K.left_arrow, glfw.KEY_RIGHT: K.right_arrow,
        glfw.KEY_UP: K.up_arrow, glfw.KEY_DOWN: K.down_arrow, glfw.KEY_PAGE_UP: K.page_up,
        glfw.KEY_PAGE_DOWN: K.page_down, glfw.KEY_HOME: K.home, glfw.KEY_END: K.end,
        glfw.KEY_INSERT: K.insert, glfw.KEY_DELETE: K.delete, glfw.KEY_BACKSPACE: K.backspace,
        glfw.KEY_SPACE: K.space, glfw.KEY_ENTER: K.enter, glfw.KEY_KP_ENTER: K.keypad_enter,
        glfw.KEY_ESCAPE: K.escape, glfw.KEY_MINUS: K.minus, glfw.KEY_PERIOD: K.period,
        glfw.KEY_LEFT_CONTROL: K.left_ctrl, glfw.KEY_RIGHT_CONTROL: K.right_ctrl,
        glfw.KEY_LEFT_SHIFT: K.left_shift, glfw.KEY_RIGHT_SHIFT: K.right_shift,
        glfw.KEY_LEFT_ALT: K.left_alt, glfw.KEY_RIGHT_ALT: K.right_alt,
        glfw.KEY_LEFT_SUPER: K.left_super, glfw.KEY_RIGHT_SUPER: K.right_super,
    }
    for i in range(26):
        named[glfw.KEY_A + i] = getattr(K, chr(ord("a") + i))
    for i in range(10):
        named[glfw.KEY_0 + i] = getattr(K, f"_{i}")
    return named


class ImGuiInput:
    def __init__(self, glfw, imgui):
        self.glfw, self.imgui = glfw, imgui
        self.io = imgui.get_io()
        self.keys = key_map(glfw, imgui)
        self._buttons = {glfw.MOUSE_BUTTON_LEFT: 0, glfw.MOUSE_BUTTON_RIGHT: 1, glfw.MOUSE_BUTTON_MIDDLE: 2}

    def key(self, key, action, mods) -> None:
        g, io, K = self.glfw, self.io, self.imgui.Key
        if action == g.REPEAT:
            action = g.PRESS
        down = action == g.PRESS
        io.add_key_event(K.mod_ctrl, bool(mods & g.MOD_CONTROL))
        io.add_key_event(K.mod_shift, bool(mods & g.MOD_SHIFT))
        io.add_key_event(K.mod_alt, bool(mods & g.MOD_ALT))
        io.add_key_event(K.mod_super, bool(mods & g.MOD_SUPER))
        if key in self.keys:
            io.add_key_event(self.keys[key], down)

    def char(self, codepoint: int) -> None:
        self.io.add_input_character(codepoint)

    def cursor(self, x: float, y: float) -> None:
        self.io.add_mouse_pos_event(float(x), float(y))

    def button(self, button, action) -> None:
        if button in self._buttons:
            self.io.add_mouse_button_event(self._buttons[button], action == self.glfw.PRESS)

    def scroll(self, dx: float, dy: float) -> None:
        self.io.add_mouse_wheel_event(float(dx), float(dy))

    @property
    def wants_mouse(self) -> bool:
        return bool(self.io.want_capture_mouse)

    @property
    def wants_keyboard(self) -> bool:
        return bool(self.io.want_capture_keyboard)
