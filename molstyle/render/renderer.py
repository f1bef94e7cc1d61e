"""The Renderer: one molecule in one style, drawn by `render_frame` (DESIGN.md §1).

Data flows one way: Molecule + Style -> providers -> GPU objects -> pixels. The
renderer never sees JSON; a new style only rebuilds what it changes.
"""
from dataclasses import replace
from typing import Optional, Tuple

import moderngl
import numpy as np

from molstyle.molecule.model import Molecule
from molstyle.providers.camera import Camera, CameraProvider, View
from molstyle.providers.lights import MAX_LIGHTS, LightProvider
from molstyle.providers.shaders import ShaderProvider
from molstyle.render import meshes
from molstyle.render.antialias import FXAA
from molstyle.render.cartoon import CartoonDrawables
from molstyle.render.culling import SceneCulling
from molstyle.render.frame import Frame, SelectionRanges
from molstyle.render.hull import HullPass
from molstyle.render.impostors import ImpostorDrawables, choose_geometry
from molstyle.render.instances import build_geometry, framed_atoms, style_atoms
from molstyle.render.postchain import FULLSCREEN, PostChain
from molstyle.render.profiler import PassTimer
from molstyle.render.region import grown, molecule_rect
from molstyle.render.programs import ProgramCache, context_programs
from molstyle.render.scene import SceneDrawables, has_rim
from molstyle.render.shadows import ShadowPass, shadow_map_count
from molstyle.render.targets import GBuffer
from molstyle.render.upscale import Presenter
from molstyle.shading.properties import srgb_to_linear
from molstyle.style.model import Style


MIN_RENDER_SCALE = 0.2


def scaled_size(size: Tuple[int, int], scale: float) -> Tuple[int, int]:
    return max(1, int(round(size[0] * scale))), max(1, int(round(size[1] * scale)))


def gl_matrix(m: np.ndarray) -> bytes:
    """A numpy (row-major) matrix as the column-major bytes GL expects."""
    return np.asarray(m, "f4").T.tobytes()


class Renderer:
    # programs from the context's shared cache (render/programs.py); False: this
    # renderer compiles its own (the bench compares the two)
    share_programs = True

    def __init__(self, ctx: moderngl.Context, molecule: Molecule, style: Style,
                 size: Tuple[int, int] = (1024, 768), pixel_ratio: float = 1.0,
                 profile: bool = False, geometry: Optional[str] = None, culling: bool = True,
                 antialias: bool = False):
        self.ctx = ctx
        # FXAA after the post effects (render/antialias.py); the front ends turn it on
        self.antialias = antialias
        self.jitter = (0.0, 0.0)    # sub-pixel projection offset, pixels (render/accumulate.py)
        self.unfiltered = None      # the last frame before FXAA
        self.molecule = molecule
        self.size = tuple(size)
        self.pixel_ratio = pixel_ratio
        # "mesh" | "impostor" | "auto" over the style's representation.geometry; None: the style's
        self.geometry_override = geometry
        self.culling = culling      # draw only what can be seen (culling.py); the image is the same
        self._culling: Optional[SceneCulling] = None
        self.view = View()
        self.frame_index = 0
        self.programs = context_programs(ctx) if self.share_programs else ProgramCache(ctx)
        self._fxaa = FXAA(ctx, self.programs)
        self.timer = PassTimer(ctx, enabled=profile)
        self.gbuffer = GBuffer(ctx, self.size)
        self.render_scale = 1.0                       # set_render_scale: fewer pixels while interacting
        self.interacting = False                      # set_interacting: the view is moving
        self._spare_gbuffer: Optional[GBuffer] = None  # the other scale's, kept for the switch back
        self.presenter = Presenter(ctx, self.programs)
        self.last_frame: Optional[Frame] = None     # the frame render_frame drew last (present)
        self._drawables: Optional[SceneDrawables] = None
        self._geometry_key = None
        self._chain: Optional[PostChain] = None
        self.hull: Optional[HullPass] = None
        self.shadows = ShadowPass(ctx, self.programs)
        self._depth_range_key = None
        self.post_regions = True    # effects only where the molecule is (render/region.py)
        self._region_key = None
        self._styling_key = self._styling = None
        self._selections: Optional[SelectionRanges] = None
        self.set_style(style)

    # -- the frame --------------------------------------------------------------------

    def render_frame(self) -> moderngl.Texture:
        """Shadow maps, the scene pass into the G-buffer, hull outlines, then the post
        effects in stylesheet order; every pass reads the same Frame."""
        frame = self.last_frame = self.frame()
        self.timer.start_frame()
        with self.timer.measure("shadow"):
            self.shadows.render(frame)
        with self.timer.measure("scene"):
            self.scene_pass(frame)
        with self.timer.measure("hull"):
            self.hull.draw(frame)
        self._gl_state(depth=False)
        color = self.unfiltered = self._chain.run(frame)   # before FXAA (accumulate.py)
        if self.antialias:
            with self.timer.measure("fxaa"):
                # FXAA reads +-1 pixel and its edge search stays on the molecule's edges
                region = grown(getattr(self._chain, "last_region", None), 2, self.gbuffer.size)
                color = self._fxaa.run(self.gbuffer, color, region)
        return color

    def frame(self) -> Frame:
        """This frame's per-frame values (render/frame.py)."""
        camera = self.camera()
        return Frame(camera=camera, gbuffer=self.gbuffer, drawables=self._drawables,
                     depth_range=self.depth_range(camera), region=self.screen_region(camera),
                     selections=self._selections, pixel_scale=self.pixel_ratio * self.render_scale,
                     timer=self.timer, lights=self.lights, bounds=self._drawables_bounds,
                     frame_index=self.frame_index, render_scale=self.render_scale,
                     feature_radius=self._feature_radius, interacting=self.interacting)

    def scene_pass(self, frame: Frame) -> None:
        self.gbuffer.use_id(self._chain.needs_id)
        with self.timer.measure("clear"):
            self.gbuffer.clear(frame.camera.bgcolor)
        self.gbuffer.fbo.use()
        self._gl_state(depth=True)
        values, blocks = self._scene_uniforms(frame.camera)
        values["u_pixel_scale"] = frame.pixel_scale   # screen-space sizes (hatch strokes) per style pixel
        culled = self._culling.update(frame.camera, self.gbuffer.size) if self.culling else None
        if self._drawables.cartoon is not None:   # first: the atoms' depth pre-pass tests against it
            self._drawables.cartoon.draw_scene(values, blocks)
        self._drawables.draw_scene(frame, values, blocks, culled)

    # -- what the frame needs ---------------------------------------------------------

    def camera(self) -> Camera:
        aspect = self.size[0] / self.size[1]
        camera = self.camera_provider.camera(self._drawables_bounds, aspect, self.view)
        if self.jitter == (0.0, 0.0):
            return camera
        # move the image by the jitter: clip x, y shift by 2 * pixels / size, times w
        projection = camera.projection.copy()
        for axis, (offset, pixels) in enumerate(zip(self.jitter, self.gbuffer.size)):
            projection[axis] += 2.0 * offset / pixels * projection[3]
        return replace(camera, projection=projection)

    def resolved_view(self, view: Optional[View] = None) -> View:
        """The view (default: the current one) with its whole rotation, centre and
        extent filled in, as the camera fits them now: a front end keeps it so that
        turning the molecule does not rescale it."""
        aspect = self.size[0] / self.size[1]
        return self.camera_provider.resolve(self._drawables_bounds, aspect, view or self.view)

    def depth_range(self, camera: Camera) -> Tuple[float, float]:
        """The molecule's own front and back as view distances (for DoF)."""
        key = (camera.view.tobytes(), self.frame_index)
        if key != self._depth_range_key:
            positions = self._drawn_positions()
            distance = -(positions @ camera.view[2, :3] + camera.view[2, 3])
            reach = self._max_radius
            self._depth_range = (float(distance.min() - reach), float(distance.max() + reach))
            self._depth_range_key = key
        return self._depth_range

    def screen_region(self, camera: Camera):
        """Where the molecule (hull outlines included) lies on the render target, for
        the post effects (None: anywhere, or `post_regions` off). Once per view."""
        if not self.post_regions:
            return None
        key = (camera.view.tobytes(), camera.projection.tobytes(), self.frame_index, self.gbuffer.size)
        if key != self._region_key:
            # 1.3: the hull outline is at most 0.3 of an atom's radius (render/hull.py)
            self._region = molecule_rect(self._drawn_positions(),
                                         1.3 * self._max_radius + 0.01, camera, self.gbuffer.size)
            self._region_key = key
        return self._region

    def _drawn_positions(self) -> np.ndarray:
        """This frame's positions of what is drawn (all atoms where nothing is): the
        spheres and the cartoon's trace atoms (instances.AtomStyling.framed), so hidden
        waters and the side chains under a cartoon do not stretch the depth range or
        the post effects' region."""
        positions = self.molecule.positions(self.frame_index)
        drawn = self._framed_mask
        return positions[drawn] if drawn.any() and not drawn.all() else positions   # no copy of all

    def _scene_uniforms(self, camera: Camera):
        """Per-frame scene uniforms: plain values, and matrices/arrays as raw bytes."""
        placed = self.light_provider.in_view(self.lights, camera.rotation, camera.center_view)
        vectors = np.zeros((MAX_LIGHTS, 4), "f4")
        colors = np.zeros((MAX_LIGHTS, 3), "f4")
        for i, light in enumerate(placed):
            vectors[i], colors[i] = light.vector, light.color
        values = {"u_orthographic": camera.orthographic, "u_light_count": len(placed),
                  # what X-Toon fades far atoms into, and over which depths
                  "u_background": tuple(srgb_to_linear(c) for c in camera.bgcolor),
                  "u_depth_range": self.depth_range(camera)}
        blocks = {"u_view": gl_matrix(camera.view), "u_projection": gl_matrix(camera.projection),
                  "u_light_vector": vectors.tobytes(), "u_light_color": colors.tobytes()}
        self.shadows.add_uniforms(values, blocks)
        return values, blocks

    def _gl_state(self, depth: bool) -> None:
        if depth:
            self.ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
            self.ctx.cull_face = "back"
        else:
            self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        self.ctx.disable(moderngl.BLEND)

    # -- changes ----------------------------------------------------------------------

    def set_style(self, style: Style) -> None:
        """Apply a (re)loaded style, rebuilding only what it changes."""
        self.style = style
        self.camera_provider = CameraProvider(style.camera)
        self.light_provider = LightProvider()
        self.lights = self.light_provider.place_lights(style.lights)
        shaders = ShaderProvider().resolve(style)
        by_name = dict(shaders.objects)   # the mapping's instances and the rules'
        # the grouping changes with the rules and with which shader draws each group
        # (and with what the programs compile in: a rim light or none, the shadow maps, the lights)
        key = (style.representation, style.rules, style.mapping.atom, style.mapping.connector,
               tuple((name, r.shader.name, has_rim(r)) for name, r in by_name.items()), shadow_map_count(style.lights),
               tuple(light.type for light in self.lights))
        if key != self._geometry_key:
            self._build_geometry(by_name, key)
        else:
            self._drawables.update_shaders(by_name)
        if self._chain is not None and self._chain.signature() == tuple(
                (r.instance, r.shader.name) for r in shaders.post_effects):
            self._chain.update_properties(shaders.post_effects)
        else:
            if self._chain is not None:
                self._chain.release()
            self._chain = PostChain(self.ctx, self.programs, shaders.post_effects)

    def set_frame(self, index: int) -> None:
        index = int(index) % self.molecule.n_frames
        if index != self.frame_index:
            self.frame_index = index
            self._geometry_key = None
            self.set_style(self.style)

    def set_view(self, view: View) -> None:
        self.view = view

    def resize(self, size: Tuple[int, int], pixel_ratio: float = None) -> None:
        size = (max(1, int(size[0])), max(1, int(size[1])))
        if pixel_ratio is not None:
            self.pixel_ratio = pixel_ratio
        if size != self.size:
            self.size = size
            self.gbuffer.release()
            self.gbuffer = GBuffer(self.ctx, scaled_size(size, self.render_scale))
            self._release_spare_gbuffer()
            self._chain.scratch.release()

    def set_render_scale(self, scale: float) -> None:
        """Draw at `scale` times the size (present() upscales to the target): a cheaper
        frame while the view moves, 1 for full quality. Pixel-sized style properties
        shrink with it, so lines keep their width on screen. The G-buffers of the last
        two scales are kept, so switching back and forth allocates nothing."""
        self.render_scale = float(min(1.0, max(MIN_RENDER_SCALE, scale)))
        self.shadows.detail = max(self.render_scale, 0.5)
        size = scaled_size(self.size, self.render_scale)
        if size == self.gbuffer.size:
            return
        spare = self._spare_gbuffer
        if spare is not None and spare.size == size:
            self._spare_gbuffer, self.gbuffer = self.gbuffer, spare
            return
        self._release_spare_gbuffer()
        self._spare_gbuffer, self.gbuffer = self.gbuffer, GBuffer(self.ctx, size)
        self._chain.scratch.release()   # the effects' targets of a size not used again

    def set_interacting(self, moving: bool) -> None:
        """The view is moving (the window's drag, bench/interactive.py): the frames'
        Frame.interacting, so effects may draw a cheaper variant of themselves
        until a still frame (False) draws them in full."""
        self.interacting = bool(moving)

    def _release_spare_gbuffer(self) -> None:
        if self._spare_gbuffer is not None:
            self._spare_gbuffer.release()
            self._spare_gbuffer = None

    def _build_geometry(self, shaders, key) -> None:
        rep, mapping = self.style.representation, self.style.mapping
        styling_key = (rep, self.style.rules, mapping.atom, mapping.connector)
        if styling_key != self._styling_key:  # the rules' masks: once per style, not per frame
            self._styling = style_atoms(self.molecule, rep, mapping.atom, mapping.connector,
                                        self.style.rules)
            self._styling_key = styling_key
            self._selections = SelectionRanges(self.molecule, self._styling.visible, self._styling.radii)
        geometry = build_geometry(self.molecule, rep, mapping.atom, mapping.connector,
                                  self.frame_index, styling=self._styling)
        self._drawables_bounds = geometry.bounds
        radii = [a.radii for a in geometry.atoms.values() if len(a.radii)]
        self._max_radius = float(max((r.max() for r in radii), default=0.0))
        typical = float(np.median(np.concatenate(radii))) if radii else 0.5
        radius_px = typical / (geometry.bounds.radius * self.style.camera.margin) * min(self.size) / 2
        level = meshes.sphere_level(self.molecule.n_atoms, radius_px * self.view.zoom)
        if self._drawables is not None:
            self._drawables.release()
            self._culling.release()
            self.hull.release()
        self._drawables = self._make_drawables(geometry, shaders, level)
        self._drawables.cartoon = CartoonDrawables(self.ctx, self.programs, geometry.cartoon, self.molecule,
                                                   self._styling, rep, shaders, shadow_map_count(self.style.lights),
                                                   self.lights)
        cartoon = self._drawables.cartoon
        if cartoon.groups:   # the ribbons reach past the trace atoms
            self._max_radius = max(self._max_radius, cartoon.reach)
        framed_radii, self._framed_mask = framed_atoms(self.molecule, self._styling, rep)
        # the typical size of what is drawn (spheres; the cartoon by its ribbon or tube, not
        # the atoms under it): edgePost's line density follows it
        drawn = framed_radii[self._framed_mask]
        self._feature_radius = float(np.median(drawn)) if len(drawn) else 0.5
        self._culling = SceneCulling(self.ctx, self._drawables)
        self.hull = HullPass(self.ctx, self.programs, self._drawables, self.molecule, rep, self.frame_index)
        self._geometry_key = key

    def geometry_mode(self) -> str:
        """"mesh" or "impostor": what draws the molecule (impostors.choose_geometry)."""
        mode = self.geometry_override or getattr(self.style.representation, "geometry", "auto")
        return choose_geometry(mode, self.molecule.n_atoms)

    def _make_drawables(self, geometry, shaders, level):
        # the scene programs leave out the shadow maps the style cannot cast
        maps, lights = shadow_map_count(self.style.lights), self.lights
        if self.geometry_mode() == "impostor":
            return ImpostorDrawables(self.ctx, self.programs, geometry, shaders, maps, lights)
        return SceneDrawables(self.ctx, self.programs, geometry, shaders, level, maps, lights)

    # -- output -----------------------------------------------------------------------

    def read_pixels(self, texture: moderngl.Texture) -> np.ndarray:
        """(H, W, 3) uint8 RGB, top row first."""
        data = np.frombuffer(texture.read(), np.uint8).reshape(texture.height, texture.width, 4)
        return np.ascontiguousarray(data[::-1, :, :3])

    def present(self, texture: moderngl.Texture, target: moderngl.Framebuffer,
                viewport: Optional[Tuple[int, int, int, int]] = None) -> None:
        """Draw `texture` onto `target`, filling it or only `viewport` (x, y, w, h),
        as the window's overlays (FPS meter, error strip) do. A frame drawn at a
        reduced render scale is upscaled by its depth (render/upscale.py)."""
        frame = self.last_frame
        # where the frame differs from the flat background, +-1 texel for the 2x2 reads
        region = None if frame is None else grown(getattr(self._chain, "last_region", None), 2, frame.gbuffer.size)
        self.presenter.draw(texture, target, viewport, frame, region)

    def render_image(self) -> np.ndarray:
        return self.read_pixels(self.render_frame())

    def release(self) -> None:
        self._release_spare_gbuffer()
        for part in (self._drawables, self._culling, self.hull, self.shadows, self._chain, self.gbuffer, self.timer,
                     self._fxaa, self.presenter):
            if part is not None:
                part.release()
        if not self.programs.shared:
            self.programs.release()

