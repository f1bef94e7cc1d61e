"""OpenGL contexts: headless through EGL (Mesa llvmpipe where there is no GPU)."""
import moderngl

from molstyle.errors import MolstyleError

REQUIRED_VERSION = 330
EGL_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri"


def headless_context() -> moderngl.Context:
    """A standalone OpenGL 3.3 core context through EGL, or one clear error line."""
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
