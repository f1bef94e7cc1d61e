"""The shadow pass: one depth map per light that casts (DESIGN.md §3, Shadows).

A directional light gets an orthographic map fitted to the molecule's bounding
sphere; a point light a perspective map aimed at it (none, with a warning, from
inside the bounds). Maps hold the depth of the back faces seen from the light
with a slope-scaled polygon offset: a lit surface is always in front of what the
map holds (no acne) and a surface behind an atom is behind it from the contact on
(no detached shadows). `soft` filters with PCF (common/shadows.glsl), `strength`
sets how dark. Lights live in view space, so a movable light's shadow follows
the camera and a fixed light's turns with the molecule.

Maps are created only for casting lights (at most MAX_CASTERS), kept while the
casters' sizes do not change, and bounded in memory by TEXEL_BUDGET. A map is
drawn again only when what it holds would change: the light or the molecule moved
relative to it (the light-space matrices), the geometry, the map or its offset. A
still frame (the window redrawing, the accumulation's jittered frames) reuses them;
a turning camera with a movable light redraws them every frame.

While the view moves (`frame.interacting`) a soft shadow degrades, not vanishes:
its map is drawn at INTERACTING_DETAIL of the size and read with one bilinear
comparison (a 2x2 PCF) instead of the PCF_TAPS disc, and the cartoon casts it
through a coarser tube (render/shadow_cartoon.py).
"""
import math
import warnings
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import moderngl
import numpy as np

from molstyle.providers.camera import orthographic, perspective
from molstyle.providers.lights import LightProvider, MAX_LIGHTS, PlacedLight, shadow_problem
from molstyle.render.programs import ProgramCache
from molstyle.render.scene import Drawables, vertex_array
from molstyle.render.shadow_cartoon import CartoonShadow
from molstyle.style.model import LightSettings

MAX_CASTERS = 4                      # samplers t_shadow0..3 in common/shadows.glsl
MAX_MAP_SIZE = 4096
TEXEL_BUDGET = 4 * 2048 * 2048       # all maps together: 64 MiB of 32-bit depth
FIRST_UNIT = 8                       # texture units of the maps, clear of the post passes'
SOFT_RADIUS = 0.005                  # PCF disc radius, a fraction of the map side, at most
SOFT_ANGSTROM = 0.15                 # ... and no wider than this, unless 1.5 texels are wider
SLOPE_OFFSET = (2.0, 4.0)            # glPolygonOffset(factor, units) of a hard shadow's pass
PCF_TAPS = 8                         # the soft shadow's disc (common/shadows.glsl: PCF_TAPS)
PCF_REACH = 1.15                     # the farthest PCF tap, in SOFT_RADIUS (common/shadows.glsl)
RECEIVER_BIAS = 1e-4                 # in map depth; the back-face map does the real work
MARGIN = 1.02                        # the map reaches a little past the bounding sphere
# Texels of a map across the molecule's bounding sphere per pixel it spans on screen:
# more are not seen (a soft shadow's PCF blurs over several anyway) and cost fill;
# C60 at 1024x768 asked 1024 texels for a 700-pixel disc.
TEXELS_PER_PIXEL = {"soft": 1.0, "hard": 2.0}
MIN_MAP_SIZE = 256
# While the view moves: the maps' share of their still size (on top of the renderer's
# `detail`), and the PCF disc's radius scale (0: the single bilinear tap of a hard map)
INTERACTING_DETAIL = 0.5
INTERACTING_SOFTNESS = 0.0

# Scene uniforms this module sets (beside the t_shadow<n> samplers).
SHADOW_UNIFORMS = frozenset({"u_shadow_index", "u_shadow_matrix", "u_shadow_params"})

# clip space [-1, 1] -> shadow-map texture coordinates and depth [0, 1]
CLIP_TO_MAP = np.array([[0.5, 0, 0, 0.5], [0, 0.5, 0, 0.5], [0, 0, 0.5, 0.5], [0, 0, 0, 1.0]])


class ShadowWarning(UserWarning):
    """A light asked for a shadow it cannot have."""


# -- pure geometry ------------------------------------------------------------------------

def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """4x4 view matrix from `eye` toward `target` (looking down -z)."""
    forward = target - eye
    forward = forward / np.linalg.norm(forward)
    up = np.array([0.0, 1.0, 0.0]) if abs(forward[1]) < 0.99 else np.array([1.0, 0.0, 0.0])
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = right, up, -forward
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def light_matrices(light: PlacedLight, center: np.ndarray, radius: float
                   ) -> Tuple[np.ndarray, np.ndarray]:
    """(view, projection) of the light's map; view maps camera view space to the light's."""
    reach = radius * MARGIN
    vector = np.asarray(light.vector[:3], float)
    if light.vector[3] == 0.0:  # directional: from 2 radii out along the light
        view = look_at(center + vector * 2.0 * radius, center)
        return view, orthographic(reach, reach, 2.0 * radius - reach, 2.0 * radius + reach)
    distance = float(np.linalg.norm(vector - center))
    half_angle = math.asin(min(reach / distance, 0.999))
    near = max(distance - reach, distance * 0.01)
    return look_at(vector, center), perspective(half_angle, 1.0, near, distance + reach)


def map_sizes(requested: Sequence[int], max_texture_size: int = MAX_MAP_SIZE) -> List[int]:
    """Texels per side for each caster: as asked, within the per-map and total budgets."""
    if not requested:
        return []
    fair = int(math.isqrt(TEXEL_BUDGET // len(requested)))
    cap = min(MAX_MAP_SIZE, max_texture_size, fair)
    return [max(16, min(int(size), cap)) for size in requested]


def soft_radius(kind: str, size: int, reach: float) -> float:
    """The PCF disc radius in map uv (0: hard) for a map `size` texels across 2 * `reach` Å.

    A fraction of the map alone grows with the molecule: on a protein-sized
    bounding sphere it reached 0.5 Å, wider than a ball-and-stick atom, and washed
    the shadow an atom casts on its neighbour out to a faint smudge. So the
    penumbra is held to SOFT_ANGSTROM, but never under 1.5 texels (their steps)."""
    if kind != "soft":
        return 0.0
    return min(SOFT_RADIUS, max(SOFT_ANGSTROM / (2.0 * reach), 1.5 / size))


def slope_offset(radius_uv: float, size: int) -> Tuple[float, float]:
    """glPolygonOffset of a map: a soft shadow's taps compare a lit surface with the
    map up to PCF_REACH * its radius away, where a surface sloped to the light is
    that many texels' slope nearer; thin ribbons (0.5 Å) shadowed their own lit
    side in patches. The slope-scaled factor covers the farthest tap."""
    return max(SLOPE_OFFSET[0], 1.0 + PCF_REACH * radius_uv * size), SLOPE_OFFSET[1]


def screen_span(camera, radius: float, size: Tuple[int, int]) -> float:
    """Pixels across the bounding sphere (of `radius` around the view centre) on screen,
    at its centre's depth."""
    scale = camera.projection[1, 1] * size[1] / 2.0
    if not camera.orthographic:
        scale /= max(camera.distance, camera.near)
    return 2.0 * radius * scale


def seen_size(settings: LightSettings, span: float, detail: float = 1.0) -> int:
    """A light's map side: as asked (times `detail`), but no more texels across the
    molecule than TEXELS_PER_PIXEL for each pixel it spans (rounded up to 64)."""
    asked = max(1, int(settings.shadow_map_size * detail))
    if not math.isfinite(span):
        return asked
    seen = math.ceil(span * TEXELS_PER_PIXEL.get(settings.shadow, 2.0) / 64.0) * 64
    return min(asked, max(MIN_MAP_SIZE, seen))


@dataclass(frozen=True)
class Caster:
    light: int                  # index among the placed lights (the shaders' i)
    settings: LightSettings
    matrices: Tuple[np.ndarray, np.ndarray]


def shadow_map_count(lights: Sequence) -> int:
    """How many shadow maps the lights can ask for: at most one per light with a
    shadow, MAX_CASTERS in all (casters() fills the slots from 0 on)."""
    return min(MAX_CASTERS, sum(1 for light in lights if light.shadow != "none"))


def casters(placed: Sequence[PlacedLight], center: np.ndarray, radius: float
            ) -> Tuple[List[Caster], List[str]]:
    """The lights that cast a shadow this frame, and why others asking for one do not."""
    found, problems = [], []
    for i, light in enumerate(placed):
        if light.settings.shadow not in ("hard", "soft"):
            continue
        problem = shadow_problem(light, center, radius)
        if problem is None and len(found) >= MAX_CASTERS:
            problem = f"light {i}: at most {MAX_CASTERS} lights cast shadows; it casts none"
        if problem:
            problems.append(problem)
        else:
            found.append(Caster(i, light.settings, light_matrices(light, center, radius)))
    return found, problems


# -- GL -----------------------------------------------------------------------------------

class ShadowMap:
    def __init__(self, ctx: moderngl.Context, size: int):
        self.size = size
        self.texture = ctx.depth_texture((size, size))
        self.texture.repeat_x = self.texture.repeat_y = False
        self.texture.compare_func = "<="
        self.fbo = ctx.framebuffer(depth_attachment=self.texture)

    def set_soft(self, soft: bool) -> None:
        # LINEAR on a comparison sampler is a 2x2 PCF per tap; a hard shadow stays crisp
        mode = moderngl.LINEAR if soft else moderngl.NEAREST
        self.texture.filter = (mode, mode)

    def release(self) -> None:
        self.fbo.release()
        self.texture.release()


class ShadowPass:
    """Owns the shadow maps and the depth-only vertex arrays over the scene's instances."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache):
        self.ctx = ctx
        self.programs = programs
        self.maps: List[ShadowMap] = []
        self.warnings: List[str] = []
        self._casters: List[Caster] = []
        self._vaos: List[Tuple[moderngl.VertexArray, int, moderngl.Program]] = []
        self._vao_source: Optional[Drawables] = None
        self._cartoon: Optional[CartoonShadow] = None
        self._cartoon_source = None
        # fraction of each light's shadow_map_size drawn: the renderer lowers it with
        # its render scale while the view moves (a cheaper, blurrier shadow)
        self.detail = 1.0
        self._reach = 1.0
        self._interacting = False
        self._drawn = None        # what the maps hold (draw_key); None: nothing yet
        self.redraws = 0          # maps drawn since created (a still frame adds none)

    def render(self, frame) -> None:
        """Draws every casting light's map for this frame's camera (render/frame.py)."""
        camera, bounds, drawables = frame.camera, frame.bounds, frame.drawables
        placed = LightProvider().in_view(frame.lights, camera.rotation, camera.center_view)
        center = (camera.view @ np.append(np.asarray(bounds.center, float), 1.0))[:3]
        self._casters, problems = casters(placed, center, bounds.radius)
        self._reach = bounds.radius * MARGIN   # the maps' half-width (light_matrices)
        self._warn(problems)
        self._interacting = bool(getattr(frame, "interacting", False))
        scale = INTERACTING_DETAIL if self._interacting else 1.0   # of the texels across the molecule
        span = screen_span(camera, bounds.radius, frame.size) * scale
        self._fit_maps([c.settings for c in self._casters], span, self.detail * scale)
        if not self._casters:
            return
        self._build_vaos(drawables)
        draws = [self._draw_key(caster, shadow_map, camera) for caster, shadow_map in zip(self._casters, self.maps)]
        key = (drawables, drawables.cartoon, tuple(self.maps), tuple(draws))
        if key == self._drawn:
            return   # the maps already hold this: nothing moved relative to the lights
        self._drawn = None
        self.ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        self.ctx.disable(moderngl.BLEND)
        self.ctx.cull_face = "front"           # back faces only: see the module docstring
        for shadow_map, (object_to_light, projection, offset) in zip(self.maps, draws):
            self._draw_map(shadow_map, drawables, object_to_light, projection, offset)
        self.ctx.polygon_offset = (0.0, 0.0)
        self.ctx.cull_face = "back"
        self._drawn = key

    def _draw_key(self, caster: Caster, shadow_map: "ShadowMap", camera) -> Tuple[bytes, bytes, Tuple]:
        """(object-to-light matrix, projection, polygon offset) a map is drawn with."""
        view, projection = caster.matrices
        return ((view @ camera.view).T.astype("f4").tobytes(), projection.T.astype("f4").tobytes(),
                slope_offset(self._soft(caster, shadow_map), shadow_map.size))

    def _draw_map(self, shadow_map, drawables, object_to_light: bytes, projection: bytes, offset) -> None:
        self.ctx.polygon_offset = offset
        shadow_map.fbo.use()
        shadow_map.fbo.clear(depth=1.0)
        for vao, count, program in self._vaos:
            program["u_view"].write(object_to_light)
            program["u_projection"].write(projection)
            vao.render(moderngl.TRIANGLES, instances=count)
        if self._cartoon is not None:
            self._cartoon.draw(object_to_light, projection, self._interacting)
        self.redraws += 1

    def add_uniforms(self, values: Dict[str, object], blocks: Dict[str, bytes]) -> None:
        """The scene pass's shadow uniforms (and the maps bound to their units)."""
        index = np.zeros(MAX_LIGHTS, "i4")
        matrices = np.zeros((MAX_CASTERS, 4, 4), "f4")
        params = np.zeros((MAX_CASTERS, 4), "f4")
        for slot, (caster, shadow_map) in enumerate(zip(self._casters, self.maps)):
            index[caster.light] = slot + 1
            view, projection = caster.matrices
            matrices[slot] = (CLIP_TO_MAP @ projection @ view).T
            params[slot] = (np.clip(caster.settings.strength, 0.0, 1.0), self._soft(caster, shadow_map),
                            RECEIVER_BIAS, 0.0)
            shadow_map.texture.use(location=FIRST_UNIT + slot)
        for slot in range(MAX_CASTERS):
            values[f"t_shadow{slot}"] = FIRST_UNIT + slot
        blocks.update({"u_shadow_index": index.tobytes(), "u_shadow_matrix": matrices.tobytes(),
                       "u_shadow_params": params.tobytes()})

    def taps(self) -> List[int]:
        """Comparisons (bilinear taps) the scene's shader makes per fragment for each
        map this frame: the PCF disc where the radius is above 0, else one."""
        return [PCF_TAPS if self._soft(c, m) > 0.0 else 1 for c, m in zip(self._casters, self.maps)]

    def _soft(self, caster: Caster, shadow_map: ShadowMap) -> float:
        radius = soft_radius(caster.settings.shadow, shadow_map.size, self._reach)
        return radius * (INTERACTING_SOFTNESS if self._interacting else 1.0)

    def _fit_maps(self, settings: Sequence[LightSettings], span: float = math.inf, detail: float = 1.0) -> None:
        max_size = int(self.ctx.info.get("GL_MAX_TEXTURE_SIZE", MAX_MAP_SIZE))
        sizes = map_sizes([seen_size(s, span, detail) for s in settings], max_size)
        if sizes != [m.size for m in self.maps]:
            self._release_maps()
            self.maps = [ShadowMap(self.ctx, size) for size in sizes]
        for shadow_map, light in zip(self.maps, settings):
            shadow_map.set_soft(light.shadow == "soft")

    def _build_vaos(self, drawables: Drawables) -> None:
        """Depth-only vertex arrays over the scene's own instance buffers (no copies);
        impostors ray-cast their far side into the light's projection instead."""
        if drawables is self._vao_source and drawables.cartoon is self._cartoon_source:
            return
        self._release_vaos()
        cartoon = drawables.cartoon
        if cartoon is not None and cartoon.mesh is not None and cartoon.groups:
            self._cartoon = CartoonShadow(self.ctx, self.programs, cartoon)
        self._cartoon_source = cartoon
        for group in drawables.groups:
            program = self.programs.get(*drawables.shadow_programs[int(group.connector)])
            mesh = drawables.cylinder if group.connector else drawables.sphere
            vao = vertex_array(self.ctx, program, mesh, group.instances, group.connector, colour=False)
            self._vaos.append((vao, group.count, program))
        self._vao_source = drawables

    def _warn(self, problems: Sequence[str]) -> None:
        for problem in problems:
            if problem not in self.warnings:
                self.warnings.append(problem)
                warnings.warn(problem, ShadowWarning, stacklevel=3)

    def _release_vaos(self) -> None:
        for vao, _, _ in self._vaos:
            vao.release()
        self._vaos.clear()
        self._vao_source = None
        if self._cartoon is not None:
            self._cartoon.release()
        self._cartoon = self._cartoon_source = None

    def _release_maps(self) -> None:
        for shadow_map in self.maps:
            shadow_map.release()
        self.maps = []
        self._drawn = None

    def release(self) -> None:
        self._release_vaos()
        self._release_maps()
