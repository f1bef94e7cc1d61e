"""LightProvider: the style's lights (or a default rig), and where they are each frame.

Positions follow DESIGN.md §2: a fixed light is in the molecule's frame (centred,
x right, y up, z toward the viewer in the initial view) and turns with it; a
movable light uses the same axes relative to the camera. A directional light
shines from its position toward the molecule's centre.
"""
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from molstyle.shading.properties import srgb_to_linear
from molstyle.style.model import LightSettings

MAX_LIGHTS = 8

# Key light from the upper left in front, a dimmer fill from the right: the usual
# two-light rig of molecular viewers. Both movable, so shading stays readable as
# the molecule turns.
DEFAULT_RIG: Tuple[LightSettings, ...] = (
    LightSettings(type="directional", position=(-6.0, 7.0, 10.0), intensity=0.85, movable=True),
    LightSettings(type="directional", position=(8.0, -2.0, 5.0), intensity=0.35, movable=True),
)


@dataclass(frozen=True)
class PlacedLight:
    """A light in view space, ready for the shaders."""
    settings: LightSettings
    vector: Tuple[float, float, float, float]   # directional: (to-light dir, 0); point: (position, 1)
    color: Tuple[float, float, float]           # linear RGB times intensity


class LightProvider:
    def place_lights(self, lights: Sequence[LightSettings]) -> Tuple[LightSettings, ...]:
        """The stylesheet's lights replace the default rig; none given: the rig."""
        chosen = tuple(lights) or DEFAULT_RIG
        return chosen[:MAX_LIGHTS]

    def in_view(self, lights: Sequence[LightSettings], rotation: np.ndarray,
                center_view: np.ndarray) -> Tuple[PlacedLight, ...]:
        return tuple(_place(light, rotation, center_view) for light in lights)


def _place(light: LightSettings, rotation: np.ndarray, center_view: np.ndarray) -> PlacedLight:
    offset = np.asarray(light.position, float)
    if not light.movable:
        offset = np.asarray(rotation, float) @ offset
    if light.type == "directional":
        norm = np.linalg.norm(offset)
        direction = offset / norm if norm > 0 else np.array([0.0, 0.0, 1.0])
        vector = (*direction, 0.0)
    else:
        vector = (*(np.asarray(center_view, float) + offset), 1.0)
    color = tuple(srgb_to_linear(c) * light.intensity for c in light.color)
    return PlacedLight(light, tuple(float(v) for v in vector), color)


def shadow_problem(light: PlacedLight, center_view: np.ndarray, radius: float) -> Optional[str]:
    """Why a casting light gets no shadow map, or None. A point light inside the
    molecule's bounding sphere cannot see all of it from one perspective map."""
    if light.settings.type != "point":
        return None
    distance = np.linalg.norm(np.asarray(light.vector[:3]) - np.asarray(center_view, float))
    if distance <= radius:
        return (f"point light at {list(light.settings.position)} is inside the molecule's bounds "
                f"({distance:.1f} Å from the centre, radius {radius:.1f} Å): it casts no shadow")
    return None
