"""The pass of `edgePost` (declared in molstyle/shading/edge.py): image-space
outlines from the normal and depth buffers.

Three full-screen passes, inside the molecule's rectangle (render/region.py):
  1. shaders/post/edge_seed.frag: neighbouring pixels compared, so a line starts
     exactly where the depth or the normal steps (silhouettes, atom-bond
     junctions, creases with `creases`), whatever the stride; at a stride of one
     pixel that is the line, drawn by this pass alone (the default styles' case);
  2. edge_spread.frag and 3. edge.frag: an exact Euclidean distance transform
     over a radius that grows with the stride (rows, then columns), so every
     line is as wide as the stride says, single and unbroken. A silhouette's
     ink lies on its far side (the object in front keeps its colour: small
     atoms and thin bonds stay atoms and bonds); a junction's on both sides.
At a stride of one pixel the seed is drawn only where a line can start: a first
pass (edge_tiles.frag, a texel per 8x8 tile) marks the tiles whose pixels or
ring hold a covered pixel, and those whose colour is not the background the
pass fills the output with; a point per tile (edge_tiles.vert) then draws the
seed on the first kind and a copy on the second (edge_keep.frag); the others
keep the fill. On llvmpipe only geometry skips work: a discard or a branch
leaves the surviving blocks' fetches masked and costs more than it saves
(bench/edge_cost.py).
Lines are about 2 * stride pixels wide. The stride is in pixels of a
768-pixel-high image and scales with the target, so a 2048-wide still has the
lines of the 1024 one; a line is two pixels at least, so a small image keeps
its outlines. Lines also fade with the drawn objects' size on screen
(`fade_below`): line density control for proteins.
"""
import moderngl
import numpy as np

from molstyle.render.effects import EffectPass, register_pass
from molstyle.render.programs import set_uniforms

EDGE_FRAGMENT = "post/edge.frag"
SEED_FRAGMENT = "post/edge_seed.frag"
SPREAD_FRAGMENT = "post/edge_spread.frag"
TILES_FRAGMENT = "post/edge_tiles.frag"
KEEP_FRAGMENT = "post/edge_keep.frag"
TILES_VERTEX = "post/edge_tiles.vert"
TILE = 8                           # pixels a side of a tile (edge_tiles.frag, .vert)
SEED, COPY = 2, 1                  # the tiles' kinds (edge_tiles.frag, .vert); 0: nothing to draw
REFERENCE_HEIGHT = 768.0


def stride_width(sample_distance: float, height: int) -> float:
    """The stride in pixels of the target (before rounding)."""
    return float(sample_distance) * height / REFERENCE_HEIGHT


def stride_pixels(sample_distance: float, height: int) -> int:
    return max(1, int(round(stride_width(sample_distance, height))))


def line_radii(stride: int):
    """(silhouette, centred) radii in pixels around the pixels a line starts on: a
    silhouette starts on the pixel pair across it and spreads on its far side to
    2 * stride pixels; a centred line starts on two pixels too and spreads both ways."""
    return 2 * stride - 2, stride - 1


def full_height(post) -> float:
    """The target's height at full scale: a frame drawn smaller while the view
    moves (adaptive resolution) keeps the lines' look, upscaled."""
    return post.size[1] / max(getattr(post.frame, "render_scale", 1.0), 1e-6)


def feature_pixels(post) -> float:
    """The median radius on screen of what is drawn, in pixels at full scale: the
    spheres, and the cartoon by its ribbon or tube (not the atoms under it)."""
    if not post.frame.selections.visible.any():
        return float("inf")
    camera = post.camera
    scale = camera.projection[1, 1] * full_height(post) / 2.0  # pixels per view unit at depth 1
    per_unit = scale if camera.orthographic else scale / max(camera.distance, 1e-6)
    return float(post.frame.feature_radius) * per_unit


def line_opacity(properties, post) -> float:
    """1, or less where the atoms are small on screen (`fade_below`)."""
    fade = float(properties["fade_below"])
    if fade <= 0.0:
        return 1.0
    t = np.clip((feature_pixels(post) - fade / 3.0) / (fade - fade / 3.0), 0.0, 1.0)
    return float(t * t * (3.0 - 2.0 * t))


def tile_area(post):
    """(first tile x, y, tiles across, down) over the pass's region (or the target)."""
    x, y, w, h = post.region or (0, 0, *post.size)
    first = (x // TILE, y // TILE)
    return (*first, -(-(x + w) // TILE) - first[0], -(-(y + h) // TILE) - first[1])


def tiles_fit(ctx) -> bool:
    """Whether the context draws points a tile wide (GL guarantees one pixel)."""
    return ctx.info["GL_POINT_SIZE_RANGE"][1] >= TILE


def prefilled(post):
    """The output filled with the background inside the region, as the chain fills it
    outside (postchain._background): the tiles that need nothing keep that. Its colour."""
    r, g, b = (c / 255.0 for c in post.camera.bgcolor)
    post.output.scissor = post.region
    post.output.clear(r, g, b, 0.0)
    post.output.scissor = None
    return r, g, b, 0.0


def line_tiles(post, background):
    """The tile target (edge_tiles.frag) over the pass's region."""
    texture, fbo = post.scratch.get("edge-tiles", tuple(-(-n // TILE) for n in post.size), components=1)
    post.draw(post.program(TILES_FRAGMENT), fbo, {"normal": post.normal, "color": post.color},
              {"u_background": background}, grow=0)
    return texture


@register_pass("edgePost")
class EdgePass(EffectPass):
    glsl = (SEED_FRAGMENT, SPREAD_FRAGMENT, EDGE_FRAGMENT, TILES_FRAGMENT)
    # a stride of one pixel: the seed draws the lines, on the tiles where they can start, or
    # everywhere where the context's points are smaller than a tile
    glsl_variants = ((TILES_VERTEX, SEED_FRAGMENT, {"INK": True, "TILED": True}),
                     (TILES_VERTEX, KEEP_FRAGMENT, {}), (SEED_FRAGMENT, {"INK": True}))
    internal_uniforms = frozenset({"u_radius", "u_silhouette_radius", "u_centred_radius",
                                   "u_line_opacity", "u_first_tile", "u_across", "u_kind", "u_background"})

    seed = (SEED_FRAGMENT, {"INK": True, "TILED": True})   # the tiles where a line can start (bench: floors)

    def __init__(self):
        self._vaos = {}

    def reach(self, post, properties):
        # ink lies at most 2 * stride pixels outside a silhouette
        return 2 * stride_pixels(properties["sample_distance"], post.size[1]) + 2

    def run(self, post, properties) -> None:
        silhouette, centred = line_radii(stride_pixels(properties["sample_distance"], post.size[1]))
        radius = max(silhouette, centred)
        declared = {**self.uniforms(properties), "u_line_opacity": line_opacity(properties, post)}
        textures = {"normal": post.normal, "depth": post.depth}
        if radius == 0:   # a stride of one pixel: the lines are the pixels that start them
            textures["color"] = post.color
            if tiles_fit(post.ctx):
                self.ink(post, textures, declared)
            else:
                post.draw(post.program(SEED_FRAGMENT, {"INK": True}), post.output, textures, declared)
            return
        seed, seed_fbo = post.scratch.get("edge-seed", post.size, dtype="f4")
        post.draw(post.program(SEED_FRAGMENT), seed_fbo, textures, declared, grow=2 * radius + 1)
        spread, spread_fbo = post.scratch.get("edge-spread", post.size, dtype="f4")
        post.draw(post.program(SPREAD_FRAGMENT), spread_fbo, {"seed": seed}, {"u_radius": radius},
                  grow=radius + 1)
        post.draw(post.program(EDGE_FRAGMENT), post.output,
                  {"color": post.color, "depth": post.depth, "spread": spread},
                  {**declared, "u_radius": radius, "u_silhouette_radius": float(silhouette),
                   "u_centred_radius": float(centred)})

    def ink(self, post, textures, declared) -> None:
        """The seed with INK on the tiles where a line can start, the colour copied on the
        others where the output does not hold it already."""
        tiles = line_tiles(post, prefilled(post))
        x, y, across, down = tile_area(post)
        area = {"u_first_tile": (x, y), "u_across": across}
        self.points(post, KEEP_FRAGMENT, {}, {"color": post.color, "tiles": tiles},
                    {**area, "u_kind": COPY}, across * down)
        self.points(post, *self.seed, {**textures, "tiles": tiles},
                    {**declared, **area, "u_kind": SEED}, across * down)

    def points(self, post, fragment, defines, textures, uniforms, count) -> None:
        """`count` tile points (edge_tiles.vert) into the output, inside the region."""
        program = post.programs.get(TILES_VERTEX, fragment, defines)
        for unit, (name, texture) in enumerate(textures.items()):
            texture.use(location=unit)
            set_uniforms(program, {f"t_{name}": unit})
        set_uniforms(program, {**post.common_uniforms(post.output.size), **uniforms})
        if program.glo not in self._vaos:
            self._vaos[program.glo] = post.ctx.vertex_array(program, [])
        target, size = post.output, post.ctx.point_size
        target.scissor = post.region
        target.use()
        post.ctx.point_size = TILE   # where the context leaves gl_PointSize off
        self._vaos[program.glo].render(moderngl.POINTS, vertices=count)
        post.ctx.point_size, target.scissor = size, None

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
