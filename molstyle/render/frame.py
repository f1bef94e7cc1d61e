"""The per-frame object every pass of a frame reads (Renderer.render_frame makes it).

One value instead of a list of arguments: the shadow, scene, hull and post passes
all take a Frame, so a pass that needs one more per-frame quantity reads a field
here instead of growing every signature between the renderer and itself.
"""
from dataclasses import dataclass
from functools import cached_property
from typing import Mapping, Optional, Sequence, Tuple

import numpy as np

from molstyle.molecule.selection import select
from molstyle.providers.camera import Bounds, Camera
from molstyle.render.region import Rect
from molstyle.style.model import LightSettings
from molstyle.style.rules import selection_key


class SelectionRanges:
    """Front and back view distances of the visible atoms a selection picks (an
    effect may focus on a selection). The mask is made once per selection and
    style, the range once per view."""

    def __init__(self, molecule, visible: np.ndarray, radii: np.ndarray):
        self.molecule, self.visible, self.radii = molecule, visible, radii
        self._masks: dict = {}
        self._ranges: dict = {}

    @cached_property
    def median_visible_radius(self) -> float:
        """The median radius of the visible atoms (0 if none): made once per style,
        not per frame (a median over 9BHH's 93k atoms is a millisecond)."""
        radii = self.radii[self.visible]
        return float(np.median(radii)) if len(radii) else 0.0

    def mask(self, selection: Mapping) -> np.ndarray:
        """The visible atoms `selection` picks (made once per selection and style)."""
        name = selection_key(selection)
        mask = self._masks.get(name)
        if mask is None:
            mask = self._masks[name] = select(self.molecule, selection) & self.visible
        return mask

    def depth_range(self, selection: Mapping, camera: Camera,
                    frame_index: int) -> Optional[Tuple[float, float]]:
        name = selection_key(selection)
        mask = self.mask(selection)
        key = (name, camera.view.tobytes(), frame_index)
        if key not in self._ranges:
            if len(self._ranges) > 16:   # views change: keep only recent ones
                self._ranges.clear()
            self._ranges[key] = self._range_of(mask, camera, frame_index) if mask.any() else None
        return self._ranges[key]

    def _range_of(self, mask, camera: Camera, frame_index: int) -> Tuple[float, float]:
        positions = self.molecule.positions(frame_index)[mask]
        distance = -(positions @ camera.view[2, :3] + camera.view[2, 3])
        radii = self.radii[mask]
        return float((distance - radii).min()), float((distance + radii).max())


@dataclass(frozen=True)
class Frame:
    camera: Camera
    gbuffer: object                       # render.targets.GBuffer: the scene's target this frame
    drawables: object                     # render.scene.Drawables: the molecule's geometry
    depth_range: Tuple[float, float]      # the molecule's own front and back, view distances
    region: Optional[Rect]                # where the molecule lies on the target (None: anywhere)
    selections: SelectionRanges
    pixel_scale: float                    # device pixels per style pixel: pixel ratio x render scale
    timer: object                         # render.profiler.PassTimer (measure(name) per pass)
    lights: Sequence[LightSettings]       # the style's lights, placed (LightProvider.place_lights)
    bounds: Bounds                        # the molecule's bounding sphere
    frame_index: int = 0                  # the molecule's frame (model) drawn
    render_scale: float = 1.0             # the G-buffer's size over the target's (adaptive resolution)
    feature_radius: float = 0.5           # median radius of what is drawn (spheres, cartoon ribbons)
    # the view is moving (a drag, a turn): the frame is seen for a moment, at a reduced
    # render scale, and an effect may take a cheaper variant of itself (its look kept)
    interacting: bool = False

    @property
    def size(self) -> Tuple[int, int]:
        return self.gbuffer.size

    def selection_depth_range(self, selection: Mapping) -> Optional[Tuple[float, float]]:
        """Front and back view distances of the visible atoms `selection` picks; None: none."""
        return self.selections.depth_range(selection, self.camera, self.frame_index)
