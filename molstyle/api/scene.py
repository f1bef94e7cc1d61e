"""molstyle.Scene: one molecule kept on the GPU, rendered again and again cheaply.

The Scene keeps its Renderer: a new view only sets a matrix, a new style of the
same representation only new uniforms, a new frame only new instance buffers
(programs, targets and the post chain stay). Each
render() fits the framing to the current rotation (as `molview render` does);
lock_framing() keeps the current scale and centre for a turntable.
"""
from pathlib import Path
from typing import Optional, Tuple

from molstyle.api import Image, check_size, frame_index, load_style, png_bytes, read, save_png
from molstyle.api.view import View, camera_view
from molstyle.views import resolve


class Scene:
    def __init__(self, molecule, style="default", size: Tuple[int, int] = (800, 600),
                 supersample: int = 2, view=None, frame: int = 1, geometry: Optional[str] = None,
                 antialias: bool = True):
        self.molecule = read(molecule) if isinstance(molecule, (str, Path)) else molecule
        self._style = load_style(style)
        self._size = check_size(size)
        self._supersample = self._check_supersample(supersample, self._size)
        self._frame = frame_index(frame, self.molecule) + 1
        self.view = View.from_camera(camera_view(view))
        self.geometry = geometry
        self.antialias = antialias   # FXAA after the effects, as molstyle.render and molview render
        self.renderer = None   # made at the first render, then kept

    # -- what can change --------------------------------------------------------------

    @property
    def style(self):
        return self._style

    @style.setter
    def style(self, value) -> None:
        """A built-in name, a path, a dict or a Style; only what it changes is rebuilt."""
        self._style = load_style(value)
        if self.renderer is not None:
            self.renderer.set_style(self._style)

    @property
    def frame(self) -> int:
        """The frame shown, counted from 1."""
        return self._frame

    @frame.setter
    def frame(self, value: int) -> None:
        self._frame = frame_index(value, self.molecule) + 1
        if self.renderer is not None:
            self.renderer.set_frame(self._frame - 1)

    @property
    def size(self) -> Tuple[int, int]:
        return self._size

    @size.setter
    def size(self, value) -> None:
        self._size = check_size(value)
        self._supersample = self._check_supersample(self._supersample, self._size)
        self._resize()

    @property
    def supersample(self) -> int:
        return self._supersample

    @supersample.setter
    def supersample(self, value: int) -> None:
        self._supersample = self._check_supersample(value, self._size)
        self._resize()

    # -- views that depend on the atoms -----------------------------------------------

    def current_view(self) -> View:
        """The view as the camera resolves it now: whole rotation, centre and extent
        filled in (save it, or pass it to render() to get the same picture)."""
        return View.from_camera(self._renderer().resolved_view(self.view.to_camera()))

    def lock_framing(self) -> View:
        """Keep the current centre and extent: later turns do not rescale the picture."""
        self.view = self.current_view()
        return self.view

    def center_on(self, selection, fit: bool = False) -> View:
        """Centre the view on the visible atoms a selection picks (the rules' syntax,
        like {"residue": ["HEM"]}); with fit, frame them tightly too."""
        resolve.check_selection(selection)
        aspect = self._size[0] / self._size[1]
        self.view = View.from_camera(resolve.centred(self.view.to_camera(), self.molecule, self._style,
                                                     aspect, selection, fit=fit, where="selection"))
        return self.view

    def fit(self, selection=None) -> View:
        """Frame the visible atoms (or a selection of them) tightly for the current rotation."""
        if selection is not None:
            resolve.check_selection(selection)
        aspect = self._size[0] / self._size[1]
        self.view = View.from_camera(resolve.fitted(self.view.to_camera(), self.molecule, self._style,
                                                    aspect, selection))
        return self.view

    # -- pictures ---------------------------------------------------------------------

    def render(self) -> Image:
        """The picture for the current style, view and frame: numpy (H, W, 3) uint8."""
        from molstyle.render.headless import downsample
        renderer = self._renderer()
        renderer.set_view(self.view.to_camera())
        renderer.set_frame(self._frame - 1)
        renderer.antialias = bool(self.antialias)
        return Image(downsample(renderer.render_image(), self._supersample))

    def save(self, path) -> Path:
        return save_png(self.render(), path)

    def _repr_png_(self) -> bytes:
        return png_bytes(self.render())

    def __repr__(self) -> str:
        return (f"<molstyle.Scene {self.molecule.name or '?'} in {self._style.name}, "
                f"{self._size[0]}x{self._size[1]} x{self._supersample}, frame {self._frame}>")

    def close(self) -> None:
        if self.renderer is not None:
            self.renderer.release()
            self.renderer = None

    def __enter__(self) -> "Scene":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- the renderer -----------------------------------------------------------------

    def _renderer(self):
        if self.renderer is None:
            from molstyle.render.context import headless_context
            from molstyle.render.renderer import Renderer
            n = self._supersample
            self.renderer = Renderer(headless_context(), self.molecule, self._style,
                                     size=(self._size[0] * n, self._size[1] * n), pixel_ratio=float(n),
                                     geometry=self.geometry)
            self.renderer.set_frame(self._frame - 1)
        return self.renderer

    def _resize(self) -> None:
        if self.renderer is not None:
            n = self._supersample
            self.renderer.resize((self._size[0] * n, self._size[1] * n), float(n))

    @staticmethod
    def _check_supersample(n, size) -> int:
        from molstyle.errors import MolstyleError
        largest = max(size)
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 8192 // largest:
            raise MolstyleError(f"--supersample {n!r}: needs a whole number from 1 to {8192 // largest} "
                                f"at {size[0]}x{size[1]}")
        return n
