"""OpenGL contexts: headless through EGL (Mesa llvmpipe where there is no GPU)."""
import moderngl

from molstyle.errors import MolstyleError

REQUIRED_VERSION = 330
EGL_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri"


_shared = None


def headless_context() -> moderngl.Context:
    """The process's headless OpenGL 3.3 core context through EGL, or one clear error line.

    One context per process, made on first use and never released by its users:
    moderngl does not switch contexts per call, so a second context made (and
    released) in between would leave later calls on a dead one. Each call makes
    it current in this thread.
    """
    global _shared
    if _shared is None:
        _shared = _create()
    # current in this thread again: a window's context may have been current since
    _shared.__enter__()
    return _shared


def _create() -> moderngl.Context:
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl", require=REQUIRED_VERSION)
    except Exception as error:  # glcontext raises plain Exceptions with driver text
        reason = " ".join(str(error).split())
        raise MolstyleError(
            f"no headless OpenGL {REQUIRED_VERSION // 100}.{REQUIRED_VERSION // 10 % 10} context through EGL "
            f"({reason}); on Debian install: apt-get install {EGL_PACKAGES}") from None
    return ctx


def renderer_name(ctx: moderngl.Context) -> str:
    return f"{ctx.info.get('GL_RENDERER', '?')} / {ctx.info.get('GL_VERSION', '?')}"
