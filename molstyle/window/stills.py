"""What the window saves of its view: the view document (key V) and a poster still
(Shift+S), each beside the screenshots, with the `molview render` line that
makes the same picture.

The still is rendered off screen in the window's own GL context by the same code
as `molview render` (render_array), so the window, the still and the command
line agree pixel for pixel at equal sizes. Both are written as new files only
(fileio.create_numbered: never over an existing name, never through a link); a
file that cannot be written is reported on stderr and the window goes on.
"""
import shlex
import time
from pathlib import Path
from typing import Optional, Tuple

from molstyle import fileio
from molstyle.errors import MolstyleError, printable
from molstyle.views.document import SUFFIX, ViewDocument, view_text

DEFAULT_STILL_SUPERSAMPLE = 2
STILL_SCALE = 2          # default still: twice the window's size each way


def create_new(window, suffix: str, write, what: str) -> Optional[Path]:
    """The first free MOLECULE-STYLE-NNN`suffix` beside the screenshots, written new;
    None (and one line on stderr) when it cannot be written."""
    try:
        return fileio.create_numbered(window.screenshot_dir, window.file_stem(), suffix, write)
    except OSError as error:
        print(printable(f"molview: error: {what} not saved in {window.screenshot_dir}: {fileio.reason(error)}"),
              file=window.err, flush=True)
        return None


def current_view(window) -> ViewDocument:
    """The window's view as a document: whole rotation, centre, extent, pan, zoom,
    the projection shown, the frame (from 1) and the framebuffer size."""
    from dataclasses import replace
    camera = window.renderer.camera()
    view = replace(window.controls.view, orthographic=camera.orthographic, margin=None)
    return ViewDocument(view, window.renderer.frame_index + 1, tuple(window.fb_size))


def render_command(window, view_file: Path, output: Path, size: Tuple[int, int],
                   supersample: int = 1) -> str:
    words = ["molview", "render", str(window.molecule.source or window.molecule.name),
             "--style", window.styles.current.spec, "--view-file", str(view_file),
             "--size", f"{size[0]}x{size[1]}"]
    if supersample != 1:
        words += ["--supersample", str(supersample)]
    if window.renderer.geometry_override:
        words += ["--geometry", window.renderer.geometry_override]
    return " ".join(shlex.quote(w) for w in words + ["-o", str(output)])


def save_current_view(window) -> Optional[Path]:
    """Key V: the view as MOLECULE-STYLE-NNN.view.json; prints it, its path and the command."""
    document = current_view(window)
    text = view_text(document)
    path = create_new(window, SUFFIX, lambda handle: handle.write(text.encode("utf-8")), "view")
    if path is None:
        return None
    output = path.with_name(path.name[:-len(SUFFIX)] + ".render.png")
    print(text, end="", file=window.out)
    print(printable(str(path)), file=window.out)
    print(printable(render_command(window, path, output, document.size)), file=window.out, flush=True)
    return path


def still_size(window) -> Tuple[int, int]:
    if window.still_size is not None:
        return tuple(window.still_size)
    return window.fb_size[0] * STILL_SCALE, window.fb_size[1] * STILL_SCALE


def save_still(window, clock=time.monotonic) -> Optional[Path]:
    """Shift+S: the current view rendered off screen at the still size and supersampling,
    saved as MOLECULE-STYLE-NNN.png beside the screenshots, with a progress line."""
    from molstyle.render.headless import png_writer, render_array
    size, n = still_size(window), int(window.still_supersample or DEFAULT_STILL_SUPERSAMPLE)
    document = current_view(window)
    print(f"molview: rendering a {size[0]}x{size[1]} still (supersample {n}: "
          f"{size[0] * n}x{size[1] * n} pixels) ...", file=window.err, flush=True)
    start = clock()
    try:
        image = render_array(window.molecule, window.renderer.style, size=size,
                             frame=window.renderer.frame_index, view=document.view, ctx=window.ctx,
                             geometry=window.renderer.geometry_override, supersample=n,
                             antialias=True)
    except MolstyleError as error:
        print(f"molview: error: {error}", file=window.err, flush=True)
        return None
    finally:
        window.ctx.screen.use()
        window.dirty = True
    path = create_new(window, ".png", png_writer(image), "still")
    if path is None:
        return None
    print(printable(f"molview: still saved in {clock() - start:.1f} s: {path}"), file=window.err, flush=True)
    print(printable(str(path)), file=window.out, flush=True)
    return path
