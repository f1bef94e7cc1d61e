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

from molstyle.errors import MolstyleError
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
from molstyle.window.styles import BROKEN, StyleSet

PLAYBACK_FPS = 15.0         # molecule frames per second while playing
TITLE_REFRESH = 0.5         # seconds between FPS updates in the title
MAX_ERROR_IN_TITLE = 160    # characters


class Window:
    def __init__(self, molecule: Molecule, styles: StyleSet, size=(1024, 768), view: View = View(),
                 frame: int = 0, screenshot_dir: Path = Path("."), visible: bool = True,
                 out=None, err=None, clock=time.monotonic, geometry=None):
        self.molecule, self.styles = molecule, styles
        self.screenshot_dir = Path(screenshot_dir)
        self.out, self.err = out or sys.stdout, err or sys.stderr
        self.clock = clock
        if not 0 <= frame < molecule.n_frames:
            raise MolstyleError(f"--frame {frame}: {molecule.source} has frames 0 to {molecule.n_frames - 1}")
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
        self.playing = False
        self._next_frame_at = 0.0
        self._texture: Optional[moderngl.Texture] = None
        self._cursor = tuple(self.glfw.get_cursor_pos(self.handle))
        self._title_fixed, self._title_fps, self._title_at = None, None, 0.0
        self.dirty = True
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
        if not refine:
            self.accumulation.reset()
        full = scale >= 1.0 and self.accumulate
        if not (refine and self.accumulation.done and self._texture is not None):
            # (a finished mean is presented again as it is, under the FPS meter)
            first = self.accumulation.count == 0
            self.renderer.jitter = jitter(self.accumulation.count) if full else (0.0, 0.0)
            self.renderer.antialias = first     # the jittered frames' mean needs no FXAA
            shown = self.renderer.render_frame()
            self.renderer.jitter, self.renderer.antialias = (0.0, 0.0), True
            self._texture = self.accumulation.add(self.renderer.unfiltered, shown) if full else shown
        self.renderer.present(self._texture, self.ctx.screen)
        if self.show_fps:
            self.overlay.draw(self.renderer, self.ctx.screen, self.fb_size, self.fps.fps, self.pixel_ratio)
        error = self.styles.current.error
        if error:
            self.banner.draw(self.renderer, self.ctx.screen, self.fb_size,
                             f"STYLE ERROR: {error} (showing the last good style)", self.pixel_ratio)
        pixels = self._read_screen() if capture else None
        self.glfw.swap_buffers(self.handle)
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

    def screenshot(self) -> Path:
        """The current frame at framebuffer resolution, as a new PNG; prints its path."""
        from molstyle.render.headless import save_png
        if self._texture is None or self.dirty or self.renderer.render_scale < 1.0:
            self.draw(capture=True)   # full quality, whatever the view is doing
        stem = f"{self._molecule_name()}-{self.styles.current.name}"
        path = next(p for p in (self.screenshot_dir / f"{stem}-{n:03d}.png" for n in range(1, 100000))
                    if not p.exists())
        save_png(self.renderer.read_pixels(self._texture), path)
        print(path, file=self.out, flush=True)
        return path

    def print_help(self) -> None:
        print(controls.key_help(), file=self.out, flush=True)

    def quit(self) -> None:
        self.glfw.set_window_should_close(self.handle, True)

    # -- title ------------------------------------------------------------------------

    def title(self) -> str:
        head, fps, tail = self._title_parts()
        return " \u2014 ".join([*head, fps, *tail])

    def _title_parts(self):
        """(molecule and style, frames per second, error): the FPS part alone is rate-limited."""
        live = self.styles.current
        name = self._molecule_name()
        if self.molecule.n_frames > 1:
            name += f" [frame {self.renderer.frame_index + 1}/{self.molecule.n_frames}]"
        style = live.name if len(self.styles) == 1 else \
            f"{live.name} ({self.styles.index + 1}/{len(self.styles)})"
        fps = self.fps.fps
        errors = [s.error for s in self.styles.styles if s.error][:1]
        tail = [f"STYLE ERROR: {_shorten(e, MAX_ERROR_IN_TITLE)}" for e in errors]
        return (name, style), (f"{fps:.0f} fps" if fps is not None else "- fps"), tuple(tail)

    def _update_title(self) -> None:
        """Changes of molecule, style or error show at once; FPS changes twice a second."""
        head, fps, tail = self._title_parts()
        now = self.clock()
        if (head, tail) == self._title_fixed and \
                (fps == self._title_fps or now - self._title_at < TITLE_REFRESH):
            return
        self.glfw.set_window_title(self.handle, " \u2014 ".join([*head, fps, *tail]))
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

    def on_key(self, handle, key, scancode, action, mods) -> None:
        g = self.glfw
        if action not in (g.PRESS, g.REPEAT):
            return
        action_for = _key_action(g, key, scancode, mods)
        if action_for is None or (action == g.REPEAT and action_for[0] != "step_frame"):
            return
        name, *arguments = action_for
        getattr(self, name)(*arguments)

    def on_mouse_button(self, handle, button, action, mods) -> None:
        g = self.glfw
        names = {g.MOUSE_BUTTON_LEFT: "left", g.MOUSE_BUTTON_RIGHT: "right", g.MOUSE_BUTTON_MIDDLE: "middle"}
        if action == g.PRESS and button in names:
            self.controls.press(names[button], bool(mods & g.MOD_SHIFT), self._cursor)
        elif action == g.RELEASE:
            self.controls.release()

    def on_cursor_pos(self, handle, x, y) -> None:
        self._cursor = (float(x), float(y))
        window_size = self.glfw.get_window_size(self.handle)
        self._set_view(self.controls.move(self._cursor, window_size, self._pan_scale(window_size)))

    def on_scroll(self, handle, dx, dy) -> None:
        self._set_view(self.controls.scroll(dy))

    def on_framebuffer_size(self, handle, width, height) -> None:
        self._resize()

    def on_content_scale(self, handle, sx, sy) -> None:
        self._resize()

    def on_refresh(self, handle) -> None:
        self.dirty = True

    def _pan_scale(self, window_size) -> float:
        camera = self.renderer.camera()
        framed = camera.radius * self.renderer.style.camera.margin / max(self.controls.view.zoom, 1e-6)
        return controls.pan_per_unit(camera.viewport_height, framed, window_size[1])

    # -- the end ----------------------------------------------------------------------

    def close(self) -> None:
        if self.handle is None:
            return
        self.glfw.make_context_current(self.handle)
        self.overlay.release()
        self.banner.release()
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
    named = {g.KEY_ESCAPE: ("quit",), g.KEY_TAB: ("cycle_style", -1 if shift else 1),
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
    letters = {"r": ("reset_view",), "o": ("toggle_orthographic",), "s": ("screenshot",),
               "f": ("toggle_fps",), "h": ("print_help",), "q": ("quit",)}
    return letters.get(char)


def _shorten(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[:limit - 3] + "..."
