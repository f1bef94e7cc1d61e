"""The interactive window: the headless renderer's frame, drawn into a glfw window.

`step()` handles pending input, polls the stylesheets and draws one frame if
something changed, so tests drive the real window one step at a time and `run()`
is only a loop around it. An idle window draws nothing: it sleeps in
glfw.wait_events_timeout until input arrives or the next stylesheet poll is due.
"""
import sys
import time
from pathlib import Path
from typing import Optional

import moderngl
import numpy as np

from molstyle import fileio, naming
from molstyle.errors import MolstyleError, printable
from molstyle.molecule.model import Molecule
from molstyle.providers.camera import View
from molstyle.render.accumulate import Accumulation
from molstyle.render.antialias import jitter
from molstyle.render.programs import release_context_programs
from molstyle.render.renderer import Renderer
from molstyle.window import controls
from molstyle.window.adaptive import AdaptiveResolution
from molstyle.window.controls import Controls
from molstyle.window.banner import ErrorBanner
from molstyle.window.display import open_window, suspend_egl_context
from molstyle.window.fpsmeter import FpsCounter, FpsOverlay
from molstyle.window.gestures import Fullscreen
from molstyle.window.overlay import TextOverlays
from molstyle.window.pointer import CLICK, DOUBLE, Pointer
from molstyle.window.styles import BROKEN, StyleSet

PLAYBACK_FPS = 15.0         # molecule frames per second while playing
TITLE_REFRESH = 0.5         # seconds between FPS updates in the title
MAX_ERROR_IN_TITLE = 160    # characters


class Window:
    still_size = None          # (W, H) of a Shift+S still; None: twice the window's size
    still_supersample = 2      # its supersampling

    def __init__(self, molecule: Molecule, styles: StyleSet, size=(1024, 768), view: View = View(),
                 frame: int = 0, screenshot_dir: Path = Path("."), visible: bool = True,
                 out=None, err=None, clock=time.monotonic, geometry=None):
        self.molecule, self.styles = molecule, styles
        self.screenshot_dir = Path(screenshot_dir)
        self.out, self.err = out or sys.stdout, err or sys.stderr
        self.clock = clock
        if not 0 <= frame < molecule.n_frames:
            raise MolstyleError(f"--frame {frame + 1}: {molecule.source} has frames 1 to {molecule.n_frames} "
                                "(counted from 1)")
        self._restore_egl = suspend_egl_context()
        try:
            self.glfw, self.handle = open_window(size, "molview", visible)
        except MolstyleError:
            self._restore_egl()
            raise
        try:
            self.ctx = moderngl.create_context(require=330)
            self.fb_size, self.pixel_ratio = self._framebuffer_geometry()
            self.ctx.screen.viewport = (0, 0, *self.fb_size)
            self.renderer = Renderer(self.ctx, molecule, styles.current.style,
                                     size=self.fb_size, pixel_ratio=self.pixel_ratio,
                                     geometry=geometry, antialias=True)
        except Exception:
            self.glfw.destroy_window(self.handle)
            self.glfw.terminate()
            self._restore_egl()
            raise
        view = self.renderer.resolved_view(view)   # framing fixed now: turning does not rescale
        self.controls = Controls(view)
        self.renderer.set_view(view)
        self.renderer.set_frame(frame)
        self.fps = FpsCounter()
        self.adaptive = AdaptiveResolution()   # reduced render scale while the view moves
        # a resting view refines: jittered frames averaged toward a supersampled image
        self.accumulation = Accumulation(self.ctx, self.renderer.programs)
        self.accumulate = True
        self.overlay = FpsOverlay(self.ctx)
        self.banner = ErrorBanner(self.ctx)
        self.show_fps = False
        self.texts = TextOverlays(self.ctx)   # the picked atom's label, the key list (H)
        self.show_help = False
        self.pointer = Pointer(molecule)    # the atom pointed at, clicked, double-clicked
        self.fullscreen = Fullscreen(self.glfw, self.handle)
        self.playing = False
        self._next_frame_at = 0.0
        self._texture: Optional[moderngl.Texture] = None
        self._cursor = tuple(self.glfw.get_cursor_pos(self.handle))
        self._title_fixed, self._title_fps, self._title_at = None, None, 0.0
        self.dirty = True
        self.editor = None   # the style editor panel (molstyle.editor), made on first use
        self._register_callbacks()

    # -- the loop ---------------------------------------------------------------------

    def run(self) -> int:
        print("molview: press H in the window for the keys", file=self.err)
        while not self.should_close:
            self.step(self.wait_time())
        return 0

    def step(self, wait: float = 0.0) -> bool:
        """Input, stylesheet polls, playback, then one frame if anything changed.
        Returns True when it drew."""
        if wait > 0.0:
            self.glfw.wait_events_timeout(wait)
        else:
            self.glfw.poll_events()
        self._poll_styles()
        if self.editor is not None and self.editor.poll():
            self.dirty = True
        if self.pointer.update(self.renderer, self.glfw.get_window_size(self.handle)):
            self.dirty = True
        self._advance_playback()
        if self.adaptive.full_frame_due(self.clock()):
            self.dirty = True    # the view came to rest: one frame at full quality
        drew = False
        if self.dirty and min(self.fb_size) > 0:
            self.draw()
            drew = True
        elif (self.refining() or self.show_fps) and min(self.fb_size) > 0:
            self.draw(refine=True)
            drew = True
        self._update_title()
        return drew

    def wait_time(self) -> float:
        """How long the loop may sleep in glfw: until the next stylesheet poll or
        playback frame, or not at all when a frame is due (minimised: never due)."""
        if (self.dirty or self.show_fps or self.refining()) and min(self.fb_size) > 0:
            return 0.0
        wait = self.styles.next_poll_in()
        if self.playing:
            wait = min(wait, self._next_frame_at - self.clock())
        settle = self.adaptive.wait_s(self.clock())
        if settle is not None:
            wait = min(wait, settle)
        return max(wait, 0.001)

    @property
    def should_close(self) -> bool:
        return bool(self.glfw.window_should_close(self.handle))

    def refining(self) -> bool:
        """The view rests on a full-quality frame and the accumulation is not done."""
        return (self.accumulate and self._texture is not None and not self.dirty and not self.playing
                and self.renderer.render_scale >= 1.0 and not self.accumulation.done
                and not self.adaptive.moving(self.clock()))

    def draw(self, capture: bool = False, refine: bool = False) -> Optional[np.ndarray]:
        """Render and present one frame. With capture, return the window's
        framebuffer as (H, W, 3) uint8, read back before the buffer swap (always
        at full quality; otherwise a moving view draws at a reduced scale). With
        refine, one more jittered frame for the accumulated mean; otherwise the
        mean starts again from this frame."""
        start = self.clock()
        scale = 1.0 if capture else self.adaptive.scale_for_frame(start)
        self.renderer.set_render_scale(scale)
        # a moving view (drawn reduced, so a full frame follows when it rests): the
        # effects' cheaper variants (Frame.interacting)
        self.renderer.set_interacting(scale < 1.0)
        if not refine:
            self.accumulation.reset()
        full = scale >= 1.0 and self.accumulate
        rendered = not (refine and self.accumulation.done and self._texture is not None)
        if rendered:
            # (a finished mean is presented again as it is, under the FPS meter)
            first = self.accumulation.count == 0
            self.renderer.jitter = jitter(self.accumulation.count) if full else (0.0, 0.0)
            # the jittered frames' mean needs no FXAA, nor does a reduced frame: the
            # depth-aware upscale draws its silhouettes anti-aliased (render/upscale.py)
            self.renderer.antialias = first and scale >= 1.0
            shown = self.renderer.render_frame()
            self.renderer.jitter, self.renderer.antialias = (0.0, 0.0), True
            self._texture = self.accumulation.add(self.renderer.unfiltered, shown) if full else shown
        self.renderer.present(self._texture, self.ctx.screen)
        if self.show_fps:
            self.overlay.draw(self.renderer, self.ctx.screen, self.fb_size, self.fps.fps, self.pixel_ratio,
                              self.fps.last_ms if self.fps.resting(start) else None)
        error = self.styles.error_line()
        if error:
            self.banner.draw(self.renderer, self.ctx.screen, self.fb_size, error, self.pixel_ratio)
        self.texts.draw(self.renderer, self.ctx.screen, self.fb_size, self.pixel_ratio, self.pointer.label(),
                        controls.BINDINGS if self.show_help else None)
        if self.editor is not None:
            self.editor.draw()   # the panel over everything else
        pixels = self._read_screen() if capture else None
        self.glfw.swap_buffers(self.handle)
        if rendered:   # a frame presented again is no render (fpsmeter.py)
            self.fps.frame(start, self.clock())
        self.adaptive.frame_done(scale, self.clock() - start, self.clock())
        self.dirty = False
        return pixels

    def _read_screen(self) -> np.ndarray:
        width, height = self.fb_size
        data = self.ctx.screen.read(viewport=(0, 0, width, height), components=3, alignment=1)
        return np.frombuffer(data, np.uint8).reshape(height, width, 3)[::-1].copy()

    # -- what changes -----------------------------------------------------------------

    def _set_view(self, changed: bool = True) -> None:
        if changed:
            self.renderer.set_view(self.controls.view)
            self.adaptive.view_changed(self.clock())
            self.dirty = True

    def _poll_styles(self) -> None:
        for index, event in self.styles.poll():
            live = self.styles.styles[index]
            if event == BROKEN:
                print(f"molview: error: {live.error} (showing the last good style until the next save)",
                      file=self.err, flush=True)
                self.dirty = self.dirty or index == self.styles.index   # the banner shows it
                continue
            print(f"molview: {live.spec}: reloaded", file=self.err, flush=True)
            if index == self.styles.index:
                self._apply_style()

    def _apply_style(self) -> None:
        self.renderer.set_style(self.styles.current.style)
        self.dirty = True

    def _advance_playback(self) -> None:
        if not self.playing:
            return
        now = self.clock()
        if now >= self._next_frame_at:
            self.renderer.set_frame(self.renderer.frame_index + 1)
            # a slow frame delays playback instead of making it skip frames
            self._next_frame_at = max(self._next_frame_at + 1.0 / PLAYBACK_FPS, now)
            self.dirty = True

    def _framebuffer_geometry(self):
        """The framebuffer size drives the render targets; the pixel ratio scales
        pixel-sized style properties. HiDPI shows as a framebuffer larger than the
        window (macOS, Wayland) or, on X11 and Windows, as the content scale."""
        fb = tuple(self.glfw.get_framebuffer_size(self.handle))
        window = self.glfw.get_window_size(self.handle)
        content_scale = self.glfw.get_window_content_scale(self.handle)[0]
        ratio = max(fb[0] / window[0] if window[0] > 0 else 1.0, content_scale or 1.0)
        return fb, ratio

    def _resize(self) -> None:
        fb, ratio = self._framebuffer_geometry()
        if (fb, ratio) == (self.fb_size, self.pixel_ratio):
            return
        self.fb_size, self.pixel_ratio = fb, ratio
        if min(fb) > 0:   # minimised: keep the targets until the window comes back
            self.ctx.screen.viewport = (0, 0, *fb)
            self.renderer.resize(fb, ratio)
        self.dirty = True

    # -- actions (keys) ---------------------------------------------------------------

    def select_style(self, index: int) -> None:
        if self.styles.select(index):
            self._apply_style()

    def cycle_style(self, step: int = 1) -> None:
        if self.styles.cycle(step):
            self._apply_style()

    def step_frame(self, step: int) -> None:
        self.playing = False
        if self.molecule.n_frames > 1:
            self.renderer.set_frame(self.renderer.frame_index + step)
            self.dirty = True

    def toggle_playing(self) -> None:
        if self.molecule.n_frames > 1:
            self.playing = not self.playing
            self._next_frame_at = self.clock()

    def toggle_fps(self) -> None:
        self.show_fps = not self.show_fps
        self.dirty = True

    def toggle_orthographic(self) -> None:
        self._set_view(self.controls.toggle_orthographic(self.renderer.style.camera.orthographic))

    def reset_view(self) -> None:
        self._set_view(self.controls.reset())

    def screenshot(self) -> Optional[Path]:
        """The current frame at framebuffer resolution, as a new PNG; prints its path.
        A failed save (folder gone, disk full) is reported and the window goes on."""
        from molstyle.render.headless import png_writer
        if self._texture is None or self.dirty or self.renderer.render_scale < 1.0:
            self.draw(capture=True)   # full quality, whatever the view is doing
        pixels = self.renderer.read_pixels(self._texture)
        try:
            # a new file only, never through a link planted in the folder
            path = fileio.create_numbered(self.screenshot_dir, self.file_stem(), ".png", png_writer(pixels))
        except OSError as error:
            print(printable(f"molview: error: screenshot not saved in {self.screenshot_dir}: "
                            f"{fileio.reason(error)}"), file=self.err, flush=True)
            return None
        print(printable(str(path)), file=self.out, flush=True)
        return path

    def save_view(self) -> Optional[Path]:
        """The current view as MOLECULE-STYLE-NNN.view.json, with its `molview render` line."""
        from molstyle.window.stills import save_current_view
        return save_current_view(self)

    def save_still(self) -> Optional[Path]:
        """The current view rendered off screen at still_size and still_supersample."""
        from molstyle.window.stills import save_still
        return save_still(self, self.clock)

    def file_stem(self) -> str:
        """MOLECULE-STYLE (naming.py): what screenshots, stills and views are named after."""
        return naming.stem(self._molecule_name(), self.styles.current.name)

    def toggle_editor(self) -> None:
        """Show or hide the style editor panel (E)."""
        if self.editor is None:
            from molstyle.editor.panel import EditorPanel
            try:
                self.editor = EditorPanel(self)
            except MolstyleError as error:
                print(f"molview: error: {error}", file=self.err, flush=True)
                return
        else:
            self.editor.visible = not self.editor.visible
        self.dirty = True

    def print_help(self) -> None:
        print(controls.key_help(), file=self.out, flush=True)

    def toggle_help(self) -> None:
        """H: the key list over the picture (and on the terminal, to copy from)."""
        self.show_help = not self.show_help
        if self.show_help:
            self.print_help()
        self.dirty = True

    def toggle_fullscreen(self) -> None:
        self.fullscreen.toggle()
        self.dirty = True

    def escape(self) -> None:
        """Esc closes what is open (fullscreen, then the help); it never quits: Q does."""
        if self.fullscreen.leave() or self.show_help:
            self.show_help = False
            self.dirty = True
        else:
            print("molview: press Q to quit", file=self.err, flush=True)

    # -- picking ----------------------------------------------------------------------

    def atom_at(self, position) -> Optional[int]:
        return self.pointer.atom_at(self.renderer, position, self.glfw.get_window_size(self.handle))

    def click(self, position) -> None:
        """A click names the atom under the pointer on stdout and in the label."""
        line = self.pointer.click(self.renderer, position, self.glfw.get_window_size(self.handle))
        if line:
            print(line, file=self.out, flush=True)
        self.dirty = True

    def centre_on_atom(self, position) -> None:
        """A double-click pans the view so that the atom under the pointer is at the centre."""
        view = self.pointer.centred(self.renderer, self.controls.view, position,
                                    self.glfw.get_window_size(self.handle))
        if view is not None:
            self.controls.view = view
            self._set_view()

    def quit(self) -> None:
        self.glfw.set_window_should_close(self.handle, True)

    # -- title ------------------------------------------------------------------------

    def title(self) -> str:
        head, fps, tail = self._title_parts()
        return printable(" \u2014 ".join([*head, fps, *tail]))

    def _title_parts(self):
        """(molecule and style, frames per second, error): the FPS part alone is rate-limited."""
        live = self.styles.current
        name = self._molecule_name()
        if self.molecule.n_frames > 1:
            name += f" [frame {self.renderer.frame_index + 1}/{self.molecule.n_frames}]"
        style = live.name if len(self.styles) == 1 else \
            f"{live.name} ({self.styles.index + 1}/{len(self.styles)})"
        orthographic = self.controls.view.orthographic
        if orthographic is None:
            orthographic = self.renderer.style.camera.orthographic
        fps = self.fps.fps
        rest = self.fps.last_ms if self.fps.resting(self.clock()) else None
        errors = [s.error for s in self.styles.styles if s.error][:1]
        tail = [f"STYLE ERROR: {_shorten(e, MAX_ERROR_IN_TITLE)}" for e in errors]
        head = (name, style, "orthographic" if orthographic else "perspective")
        if rest is not None:
            return head, f"at rest ({rest:.0f} ms a frame)", tuple(tail)
        return head, (f"{fps:.0f} fps" if fps is not None else "- fps"), tuple(tail)

    def _update_title(self) -> None:
        """Changes of molecule, style or error show at once; FPS changes twice a second."""
        head, fps, tail = self._title_parts()
        now = self.clock()
        if (head, tail) == self._title_fixed and \
                (fps == self._title_fps or now - self._title_at < TITLE_REFRESH):
            return
        self.glfw.set_window_title(self.handle, printable(" \u2014 ".join([*head, fps, *tail])))
        self._title_fixed, self._title_fps, self._title_at = (head, tail), fps, now

    def _molecule_name(self) -> str:
        return self.molecule.name or Path(self.molecule.source or "molecule").stem

    # -- glfw callbacks (a test may call them directly, as glfw would) ---------------

    def _register_callbacks(self) -> None:
        g, h = self.glfw, self.handle
        g.set_key_callback(h, self.on_key)
        g.set_mouse_button_callback(h, self.on_mouse_button)
        g.set_cursor_pos_callback(h, self.on_cursor_pos)
        g.set_scroll_callback(h, self.on_scroll)
        g.set_framebuffer_size_callback(h, self.on_framebuffer_size)
        g.set_window_content_scale_callback(h, self.on_content_scale)
        g.set_window_refresh_callback(h, self.on_refresh)
        g.set_char_callback(h, self.on_char)

    def on_key(self, handle, key, scancode, action, mods) -> None:
        g = self.glfw
        if self.editor is not None and self.editor.on_key(key, scancode, action, mods):
            return
        if action not in (g.PRESS, g.REPEAT):
            return
        action_for = _key_action(g, key, scancode, mods)
        if action_for is None or (action == g.REPEAT and action_for[0] != "step_frame"):
            return
        name, *arguments = action_for
        getattr(self, name)(*arguments)

    def on_mouse_button(self, handle, button, action, mods) -> None:
        g = self.glfw
        if self.editor is not None and self.editor.on_mouse_button(button, action, mods):
            return
        names = {g.MOUSE_BUTTON_LEFT: "left", g.MOUSE_BUTTON_RIGHT: "right", g.MOUSE_BUTTON_MIDDLE: "middle"}
        if action == g.PRESS and button in names:
            self.controls.press(names[button], bool(mods & g.MOD_SHIFT), self._cursor)
            if self.pointer.pressed(self._cursor, button == g.MOUSE_BUTTON_LEFT):
                self.dirty = True   # a drag hides the label
        elif action == g.RELEASE:
            self.controls.release()
            gesture = self.pointer.released(self._cursor, button == g.MOUSE_BUTTON_LEFT, self.clock())
            if gesture == CLICK:
                self.click(self._cursor)
            elif gesture == DOUBLE:
                self.centre_on_atom(self._cursor)

    def on_cursor_pos(self, handle, x, y) -> None:
        self._cursor = (float(x), float(y))
        if self.editor is not None and self.editor.on_cursor(x, y):
            return
        self.pointer.moved(self._cursor, dragging=self.controls.drag is not None)
        window_size = self.glfw.get_window_size(self.handle)
        self._set_view(self.controls.move(self._cursor, window_size, self._pan_scale(window_size)))

    def on_scroll(self, handle, dx, dy) -> None:
        if self.editor is not None and self.editor.on_scroll(dx, dy):
            return
        self._set_view(self.controls.scroll(dy))

    def on_char(self, handle, codepoint) -> None:
        if self.editor is not None:
            self.editor.on_char(codepoint)

    def on_framebuffer_size(self, handle, width, height) -> None:
        self._resize()

    def on_content_scale(self, handle, sx, sy) -> None:
        self._resize()

    def on_refresh(self, handle) -> None:
        self.dirty = True

    def _pan_scale(self, window_size) -> float:
        camera = self.renderer.camera()
        return controls.pan_per_unit(camera.viewport_height, camera.pan_unit, window_size[1])

    # -- the end ----------------------------------------------------------------------

    def close(self) -> None:
        if self.handle is None:
            return
        self.glfw.make_context_current(self.handle)
        self.overlay.release()
        self.banner.release()
        self.texts.release()
        if self.editor is not None:
            self.editor.release()
        self.accumulation.release()
        self.renderer.release()
        release_context_programs(self.ctx)   # the programs every renderer on it shared
        self.ctx.release()
        self.glfw.destroy_window(self.handle)
        self.glfw.terminate()
        self.handle = None
        self._restore_egl()

    def __enter__(self) -> "Window":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _key_action(g, key, scancode, mods):
    """(method name, arguments...) for a key, or None. Letters and digits go by the
    character the keyboard layout gives, so Q quits on an AZERTY keyboard too."""
    shift = bool(mods & g.MOD_SHIFT)
    named = {g.KEY_ESCAPE: ("escape",), g.KEY_F11: ("toggle_fullscreen",), g.KEY_TAB: ("cycle_style", -1 if shift else 1),
             g.KEY_SPACE: ("toggle_playing",), g.KEY_LEFT: ("step_frame", -1),
             g.KEY_RIGHT: ("step_frame", 1)}
    if key in named:
        return named[key]
    char = g.get_key_name(key, scancode) if key != g.KEY_UNKNOWN or scancode else None
    if isinstance(char, bytes):
        char = char.decode("utf-8", "replace")
    char = (char or "").lower()
    if not char and (g.KEY_0 <= key <= g.KEY_9 or g.KEY_A <= key <= g.KEY_Z):
        char = chr(key).lower()   # no layout information: glfw's codes are US ASCII
    if len(char) == 1 and char in "123456789":
        return ("select_style", int(char) - 1)
    if char == "s" and shift:
        return ("save_still",)
    letters = {"v": ("save_view",), "r": ("reset_view",), "o": ("toggle_orthographic",), "s": ("screenshot",),
               "f": ("toggle_fps",), "h": ("toggle_help",), "q": ("quit",), "e": ("toggle_editor",)}
    return letters.get(char)


def _shorten(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[:limit - 3] + "..."
