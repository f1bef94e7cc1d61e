"""Which atom is under the mouse: an exact ray-sphere test on the CPU.

The ray goes through the pixel with the camera the renderer draws with (its
projection, rotation, pan and zoom), against every visible atom of the current
frame at the radius it is drawn with (the style's representation and rules).
Vectorised numpy: 100k atoms take a few milliseconds, and it needs no GL, no
ID buffer and no change to the renderer.
"""
from dataclasses import dataclass, replace
from typing import Optional, Tuple

import numpy as np

from molstyle.molecule.model import Molecule
from molstyle.providers.camera import Camera, View
from molstyle.render.instances import style_atoms


def pixel_ray(camera: Camera, x: float, y: float, size: Tuple[float, float]):
    """(origin, direction) in view space for window position (x, y) (y down) in a
    window of `size`; the direction is unit length, pointing away from the viewer."""
    ndc_x = 2.0 * x / max(size[0], 1e-9) - 1.0
    ndc_y = 1.0 - 2.0 * y / max(size[1], 1e-9)
    p = camera.projection
    sx, sy = ndc_x / p[0, 0], ndc_y / p[1, 1]
    if camera.orthographic:
        # x_ndc = P00 x + P03; the orthographic matrices here are centred (P03 = 0)
        return np.array([sx - p[0, 3] / p[0, 0], sy - p[1, 3] / p[1, 1], 0.0]), np.array([0.0, 0.0, -1.0])
    direction = np.array([sx, sy, -1.0])
    return np.zeros(3), direction / np.linalg.norm(direction)


def pick(camera: Camera, positions: np.ndarray, radii: np.ndarray, visible: np.ndarray,
         x: float, y: float, size: Tuple[float, float]) -> Optional[int]:
    """The index of the nearest visible atom the ray through (x, y) hits, or None."""
    origin, direction = pixel_ray(camera, x, y, size)
    # float32 as the renderer draws; a contiguous float32 matrix keeps numpy on its fast path
    rotation = np.ascontiguousarray(camera.view[:3, :3].T, np.float32)
    shift = (camera.view[:3, 3] - origin).astype(np.float32)
    offset = np.asarray(positions, np.float32) @ rotation + shift   # view space, from the ray's origin
    along = offset @ direction.astype(np.float32)    # ray parameter of the closest approach
    miss2 = np.einsum("ij,ij->i", offset, offset) - along * along
    r2 = np.asarray(radii, np.float32) ** 2
    hit = visible & (miss2 <= r2)
    if not hit.any():
        return None
    half_chord = np.sqrt(np.maximum(r2 - miss2, 0.0))
    entry = np.where(hit & (along + half_chord > 0), along - half_chord, np.inf)   # in front only
    index = int(np.argmin(entry))
    return index if np.isfinite(entry[index]) else None


def centred_on(view: View, camera: Camera, point: np.ndarray, pan_unit: float) -> View:
    """The view panned so that `point` (molecule coordinates) lies on the view axis,
    so it shows at the centre in either projection; rotation and zoom stay."""
    in_view = camera.view[:3, :3] @ np.asarray(point, float) + camera.view[:3, 3]
    px, py = view.pan
    return replace(view, pan=(px - in_view[0] / pan_unit, py - in_view[1] / pan_unit))


@dataclass(frozen=True)
class AtomInfo:
    index: int
    element: str
    name: str
    residue: str
    chain: str

    def label(self) -> str:
        """One line naming the atom the way PDB users read it: element, name, residue, chain, number."""
        parts = [self.element]
        if self.name and self.name != self.element:
            parts.append(self.name)
        if self.residue:
            parts.append(self.residue)
        if self.chain:
            parts.append(f"chain {self.chain}")
        parts.append(f"atom {self.index + 1}")
        return " ".join(parts)


def atom_info(molecule: Molecule, index: int) -> AtomInfo:
    def field(array):
        return "" if array is None else str(array[index]).strip()
    residue = field(molecule.residue_names)
    if residue and molecule.residue_numbers is not None:
        residue += str(int(molecule.residue_numbers[index]))
    return AtomInfo(index, str(molecule.elements[index]), field(molecule.atom_names), residue,
                    field(molecule.chains))


class Picker:
    """Picks against what the renderer draws now: its camera, frame and style. The
    per-atom radii and visibility come from the style's rules, once per style."""

    def __init__(self, molecule: Molecule):
        self.molecule = molecule
        self._key = self._styling = None

    def atom_at(self, renderer, x: float, y: float, window_size) -> Optional[int]:
        style = renderer.style
        key = (style.representation, style.rules, style.mapping.atom, style.mapping.connector)
        if key != self._key:
            self._styling = style_atoms(self.molecule, style.representation, style.mapping.atom,
                                        style.mapping.connector, style.rules)
            self._key = key
        positions = self.molecule.positions(renderer.frame_index)
        return pick(renderer.camera(), positions, self._styling.radii, self._styling.visible,
                    x, y, window_size)
