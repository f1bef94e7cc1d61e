"""Opening the glfw window with an OpenGL 3.3 core context, or one clear error line.

Every failure here is a MolstyleError (exit 2, no traceback) that says what is
missing and points to `molview render`, which needs no display.
"""
import ctypes
import ctypes.util
import os
import sys
from typing import Callable, Tuple

from molstyle.errors import MolstyleError

NO_WINDOW_HINT = "render without a window instead: molview render MOLECULE -o image.png"


def _glfw():
    try:
        import glfw
    except ImportError as error:   # pyGLFW raises ImportError when libglfw is missing
        raise MolstyleError(f"cannot open a window: the glfw library is not available ({error}); "
                            f"{NO_WINDOW_HINT}") from None
    glfw.ERROR_REPORTING = "ignore"   # failures are read with get_error and reported here
    return glfw


def check_display() -> None:
    """On X11/Wayland systems, fail early and plainly when there is no display."""
    if sys.platform.startswith(("linux", "freebsd", "openbsd", "netbsd")) \
            and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        raise MolstyleError("no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY "
                            f"is set); {NO_WINDOW_HINT}")


def _last_error(glfw) -> str:
    code, description = glfw.get_error()
    if isinstance(description, bytes):
        description = description.decode("utf-8", "replace")
    return " ".join(str(description or f"glfw error {code}").split())


def open_window(size: Tuple[int, int], title: str, visible: bool = True):
    """A glfw window whose OpenGL 3.3 core context is current; returns (glfw, handle)."""
    check_display()
    glfw = _glfw()
    if not glfw.init():
        raise MolstyleError(f"cannot open a window: {_last_error(glfw)}; {NO_WINDOW_HINT}")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
    glfw.window_hint(glfw.VISIBLE, visible)
    glfw.window_hint(glfw.SCALE_TO_MONITOR, True)          # HiDPI: size in screen units
    glfw.window_hint(glfw.COCOA_RETINA_FRAMEBUFFER, True)  # HiDPI: full-resolution framebuffer
    glfw.window_hint(glfw.DEPTH_BITS, 0)                   # the renderer has its own depth target
    handle = glfw.create_window(int(size[0]), int(size[1]), title, None, None)
    if not handle:
        reason = _last_error(glfw)
        glfw.terminate()
        raise MolstyleError(f"cannot open an OpenGL 3.3 core window: {reason}; {NO_WINDOW_HINT}")
    glfw.make_context_current(handle)
    glfw.swap_interval(1)
    return glfw, handle


def suspend_egl_context() -> Callable[[], None]:
    """Unbind an EGL context current in this thread; returns what rebinds it.

    A headless render earlier in the same process (a script, a test session)
    leaves its EGL context current, and Mesa then refuses the window's
    glXMakeCurrent (X error BadAccess, which ends the process). The window
    unbinds it while it lives and gives it back when it closes.
    """
    name = ctypes.util.find_library("EGL") if sys.platform.startswith("linux") else None
    try:
        egl = ctypes.CDLL(name or "libEGL.so.1") if name else None
    except OSError:
        egl = None
    if egl is None:
        return lambda: None
    for function in ("eglGetCurrentContext", "eglGetCurrentDisplay", "eglGetCurrentSurface"):
        getattr(egl, function).restype = ctypes.c_void_p
    egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
    context = egl.eglGetCurrentContext()
    if not context:
        return lambda: None
    display = egl.eglGetCurrentDisplay()
    draw, read = egl.eglGetCurrentSurface(0x3059), egl.eglGetCurrentSurface(0x305A)  # EGL_DRAW, EGL_READ
    egl.eglMakeCurrent(display, None, None, None)
    return lambda: egl.eglMakeCurrent(display, draw, read, context)
