"""The Style: an immutable, typed, fully defaulted stylesheet.

The loader (loader.py) builds it from JSON; the providers turn it into a scene.
Nothing here knows about JSON files or OpenGL.
"""
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping, Optional, Tuple

RGB = Tuple[int, int, int]


def frozen_map(values=None) -> Mapping:
    return MappingProxyType(dict(values or {}))


@dataclass(frozen=True)
class CameraSettings:
    orthographic: bool = False
    bgcolor: RGB = (255, 255, 255)
    fov: float = 30.0        # vertical field of view in degrees (perspective)
    margin: float = 1.1      # the bounding sphere fills 1/margin of the smaller image side


@dataclass(frozen=True)
class ShaderInstance:
    name: str                 # local to the stylesheet
    shader: str               # registry name ("toon", "ssaoPost", ...)
    properties: Mapping[str, object] = field(default_factory=frozen_map)  # every declared property


@dataclass(frozen=True)
class ShaderMapping:
    atom: str = "default"
    connector: str = "default"
    post_effects: Tuple[str, ...] = ()


@dataclass(frozen=True)
class LightSettings:
    type: str = "directional"            # "point" | "directional"
    position: Tuple[float, float, float] = (10.0, 10.0, 10.0)
    color: RGB = (255, 255, 255)
    intensity: float = 1.0
    shadow: str = "none"                 # "none" | "hard" | "soft"
    strength: float = 0.6                # shadow darkness 0..1
    movable: bool = True                 # True: moves with the camera
    shadow_map_size: int = 2048          # texels per side of the shadow map


@dataclass(frozen=True)
class Representation:
    atom_radius: str = "vdw"             # "covalent" | "vdw"
    atom_scale: float = 0.25             # radius = source radius * scale
    bond_radius: float = 0.15            # ångström; 0 hides bonds
    bond_coloring: str = "split"         # "split" (half after each atom) | "uniform"
    bond_color: RGB = (160, 160, 160)    # used when bond_coloring is "uniform"
    element_colors: Mapping[str, RGB] = field(default_factory=frozen_map)
    element_radii: Mapping[str, float] = field(default_factory=frozen_map)  # ångström, before scale


@dataclass(frozen=True)
class Style:
    name: str = "default"
    source: Optional[str] = None         # the file it came from, for messages
    description: str = ""
    camera: CameraSettings = CameraSettings()
    shaders: Mapping[str, ShaderInstance] = field(default_factory=frozen_map)
    mapping: ShaderMapping = ShaderMapping()
    lights: Tuple[LightSettings, ...] = ()   # empty: the LightProvider's default rig
    representation: Representation = Representation()
    # How the loader read near-misses ("true" for true, "#ff8800"), one line each;
    # not part of the style's identity, so not compared.
    warnings: Tuple[str, ...] = field(default=(), compare=False)
