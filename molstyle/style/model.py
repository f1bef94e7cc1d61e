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
    margin: float = 1.1      # the atoms' outline fills 1/margin of the image (its tighter direction)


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
    shadow_map_size: int = 1024          # texels per side of the shadow map (soft PCF hides the texels)


@dataclass(frozen=True)
class Representation:
    atom_radius: str = "vdw"             # "covalent" | "vdw"
    atom_scale: float = 0.25             # radius = source radius * scale
    bond_radius: float = 0.15            # ångström; 0 hides bonds
    bond_coloring: str = "split"         # "split" (half after each atom) | "uniform"
    bond_color: RGB = (160, 160, 160)    # used when bond_coloring is "uniform"
    element_colors: Mapping[str, RGB] = field(default_factory=frozen_map)
    element_radii: Mapping[str, float] = field(default_factory=frozen_map)  # ångström, before scale
    geometry: str = "auto"               # "auto" | "mesh" | "impostor" (render/impostors.py)
    mode: str = "ball-and-stick"         # one of MODES: how every atom is drawn (rules override)
    cartoon_coloring: str = "chain"      # "chain" | "secondary" | "rainbow" | "uniform"
    cartoon_color: RGB = (200, 200, 200)  # cartoon_coloring "uniform"
    helix_color: RGB = (230, 90, 120)    # cartoon_coloring "secondary"
    strand_color: RGB = (250, 200, 70)
    coil_color: RGB = (220, 220, 220)
    tube_radius: float = 0.35            # ångström: the coil's tube
    helix_width: float = 2.4             # ångström: the helix ribbon
    helix_thickness: float = 0.5
    strand_width: float = 2.0            # ångström: the strand arrow (its head 1.5x wider)
    strand_thickness: float = 0.5


# how atoms are drawn (representation.mode, a rule's representation)
MODES = ("ball-and-stick", "spacefill", "licorice", "cartoon", "hidden")


@dataclass(frozen=True)
class Rule:
    """One entry of the stylesheet's `rules`: what to change for the atoms `select` picks.

    None keeps what earlier rules (or the mapping and representation) gave.
    `connector` draws the half-bond at each selected atom; `visible` false hides
    the atoms and every bond that touches them.
    """
    select: Mapping[str, object] = field(default_factory=frozen_map)  # molstyle.molecule.selection
    atom: Optional[str] = None            # object-shader instance for the atoms
    connector: Optional[str] = None       # object-shader instance for their half-bonds
    color: Optional[RGB] = None           # 0-255, over the element colour
    radius_scale: Optional[float] = None  # multiplies the atom's radius
    visible: Optional[bool] = None
    representation: Optional[str] = None  # one of MODES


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
    rules: Tuple[Rule, ...] = ()             # applied in order, later rules win
    # How the loader read near-misses ("true" for true, "#ff8800"), one line each;
    # not part of the style's identity, so not compared.
    warnings: Tuple[str, ...] = field(default=(), compare=False)
