"""Culling: the scene pass draws only the instances that can change a pixel.

Exact by construction: an instance is dropped only where it provably writes no
fragment that survives, so the image is the same with culling on or off
(tests/render/test_culling.py). Two tests, both per instance, in numpy:

- Frustum and pixel centres. From the view, the projection and the target size,
  each instance's proxy (the impostor's quad exactly as its vertex shader lays it
  out, or a ball around the mesh) gets a screen box. GL rasterises a fragment
  only at a pixel centre inside a triangle, so a box holding no pixel centre of
  the target (outside the frustum, or between centres: a small or distant atom,
  most half-bonds at a reduced render scale) draws nothing.
- Occlusion (impostors with the depth pre-pass). After the pre-pass the depth of
  every pixel is final; the shading pass keeps only fragments at that depth
  (scene_impostor.frag, DEPTH_TESTED). An instance whose nearest point lies behind
  the deepest pixel of its box by a margin has none, so the shading pass skips it.
  The depth is read back once per view. Off by default (SceneCulling.occlusion):
  on llvmpipe it costs what it saves (docs/benchmark.md, "Culling").

Kept instances stay in their original order (a masked copy), so ties in depth
resolve as without culling. Work is done when the view, the projection or the
target size changes (and not at all where it would not pay: SceneCulling); a
frame with none of those changed only draws. The shadow
and hull passes draw the full groups: the light sees other atoms than the
camera, and a hull can poke out from behind the atom in front.
"""
from dataclasses import dataclass
from typing import List, Optional, Tuple

import moderngl
import numpy as np

PIXEL_MARGIN = 0.05        # pixels: float rounding and llvmpipe's 1/256 px vertex snapping
DEPTH_MARGIN = 1e-4        # window depth: 5x scene_impostor.frag's DEPTH_EPSILON
EYE_MARGIN = 1e-4          # fraction of the depth: a proxy this close to the eye is always kept



@dataclass
class ScreenBoxes:
    """Per instance: drawn at all, the pixel-centre range of its box, its nearest window depth."""
    keep: np.ndarray                          # (n,) bool
    columns: Tuple[np.ndarray, np.ndarray]    # first and last pixel-centre column (int32)
    rows: Tuple[np.ndarray, np.ndarray]       # first and last row
    near: np.ndarray                          # (n,) window depth of the object's nearest point

    def subset(self, index: np.ndarray) -> "ScreenBoxes":
        return ScreenBoxes(self.keep[index], (self.columns[0][index], self.columns[1][index]),
                           (self.rows[0][index], self.rows[1][index]), self.near[index])


@dataclass
class Proxies:
    """Screen boxes of one group's proxies, from its view-space geometry."""
    box: Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]   # x0, x1, y0, y1 in NDC
    undecided: np.ndarray      # (n,) bool: reaches the eye plane, no box: always kept
    depth_range: Tuple[np.ndarray, np.ndarray]   # nearest and farthest proxy vertex (view distance)
    gone: np.ndarray           # (n,) bool: the shader puts it out of clip space itself
    nearest: np.ndarray        # (n,) view distance of the object's own nearest point


# -- proxies, one function per shape -----------------------------------------------------

def _view_points(points: np.ndarray, view: np.ndarray) -> np.ndarray:
    return points @ view[:3, :3].T.astype(np.float32) + view[:3, 3].astype(np.float32)


def sphere_proxies(data: np.ndarray, view, orthographic: bool, impostor: bool) -> Proxies:
    """Atoms (rows: centre, radius, ...). Impostor: the quad of geometry/sphere_impostor.vert
    (its FRONT_PLANE quad lies on the same rays, nearer). Mesh: the icosphere lies
    inside the ball of radius r."""
    c = _view_points(data[:, 0:3], view)
    r = data[:, 3]
    depth = -c[:, 2]
    nothing = np.zeros(len(c), bool)
    if orthographic:   # the quad faces +z: a square of half side r, at depth (depth - r in front)
        box = (c[:, 0] - r, c[:, 0] + r, c[:, 1] - r, c[:, 1] + r)
        span = (depth - r, depth + (0.0 if impostor else r))
        return Proxies(box, nothing, span, nothing, depth - r)
    if impostor:
        box, undecided, span = _quad_box(c, r, depth)
        return Proxies(box, undecided, span, nothing, depth - r)
    box, undecided = _ball_box(c, r, depth)
    return Proxies(box, undecided, (depth - r, depth + r), nothing, depth - r)


def bond_proxies(data: np.ndarray, view, orthographic: bool, impostor: bool) -> Proxies:
    """Half-bonds (rows: start, end, radius, ...). Impostor: the rectangle of
    geometry/cylinder_impostor.vert; mesh: the ball around the open cylinder."""
    start, end = _view_points(data[:, 0:3], view), _view_points(data[:, 3:6], view)
    r = data[:, 6]
    nearest = np.minimum(-start[:, 2], -end[:, 2]) - r
    if not impostor:
        middle = 0.5 * (start + end)
        reach = np.sqrt(np.einsum("ij,ij->i", end - middle, end - middle) + r * r)
        depth = -middle[:, 2]
        if orthographic:
            box = (middle[:, 0] - reach, middle[:, 0] + reach, middle[:, 1] - reach, middle[:, 1] + reach)
            nothing = np.zeros(len(r), bool)
            return Proxies(box, nothing, (depth - reach, depth + reach), nothing, nearest)
        box, undecided = _ball_box(middle, reach, depth)
        return Proxies(box, undecided, (depth - reach, depth + reach), np.zeros(len(r), bool), nearest)
    near_end = np.minimum(-start[:, 2], -end[:, 2])
    if orthographic:
        ax, ay, bx, by, reach = start[:, 0], start[:, 1], end[:, 0], end[:, 1], r
    else:
        ax, ay, a_reach = _image(start, r)
        bx, by, b_reach = _image(end, r)
        reach = np.maximum(a_reach, b_reach)
    # the rectangle along the image of the axis, reach wider all round: its box is
    # the ends' box grown by reach * (|along.x| + |along.y|) (along: the unit axis)
    dx, dy = bx - ax, by - ay
    length = np.sqrt(dx * dx + dy * dy)
    grow = reach * np.where(length > 2e-12, (np.abs(dx) + np.abs(dy)) / np.maximum(length, np.float32(1e-30)),
                            np.float32(1.0))
    box = (np.minimum(ax, bx) - grow, np.maximum(ax, bx) + grow,
           np.minimum(ay, by) - grow, np.maximum(ay, by) + grow)
    mean = -(start[:, 2] + end[:, 2]) * np.float32(0.5)
    # the shader moves a half-bond with an end at or behind the eye out of clip space
    gone = np.zeros(len(r), bool) if orthographic else ~(near_end > r)
    return Proxies(box, np.zeros(len(r), bool), (nearest, mean), gone, nearest)


def _image(p, r):
    """Tan-space image (x, y) of a point and image_radius of geometry/cylinder_impostor.vert,
    with |p.xy| bounded by |x| + |y| (a reach no smaller than the shader's)."""
    depth = -p[:, 2]
    inverse = np.float32(1.0) / depth
    x, y = p[:, 0], p[:, 1]
    reach = r * (depth + np.abs(x) + np.abs(y)) * inverse / np.maximum(depth - r, np.float32(1e-6) * depth)
    return x * inverse, y * inverse, reach


def _quad_box(c, r, depth):
    """A tan-space box around the sphere impostor's quad, as the shader lays it out.

    The quad's half side is h = r d / sqrt(d^2 - r^2) along right and up, made from
    to_eye t and the helper (0, 1, 0): right = (tz, 0, -tx) / n, up = (-tx ty, n^2,
    -ty tz) / n with n = |(tx, tz)|. Its corners are within h (|Rx| + |Ux|) of the
    centre in x, h |Uy| in y and h (|Rz| + |Uz|) in depth: a box, seen from the eye.
    Where the shader takes the other helper (|ty| >= 0.99) the instance is kept."""
    d = np.sqrt(np.einsum("ij,ij->i", c, c))
    safe = d > r * np.float32(1.0001)
    half = r * d / np.sqrt(np.maximum(d * d - r * r, np.float32(1e-30)))
    t = c / -np.maximum(d, np.float32(1e-20))[:, None]
    tx, ty, tz = np.abs(t[:, 0]), np.abs(t[:, 1]), np.abs(t[:, 2])
    n = np.sqrt(tx * tx + tz * tz)
    per_n = half / np.maximum(n, np.float32(1e-20))
    ax, ay, az = per_n * (tz + tx * ty), half * n, per_n * (tx + ty * tz)
    near, far = depth - az, depth + az
    undecided = ~safe | (ty >= 0.99) | (near <= EYE_MARGIN * depth)
    near = np.maximum(near, np.float32(1e-30))
    (x0, x1), (y0, y1) = _extent(c[:, 0], ax, near, far), _extent(c[:, 1], ay, near, far)
    front = np.minimum((d - r) / np.maximum(d, np.float32(1e-20)), np.float32(1.0))
    # FRONT_PLANE scales the corners' rays by `front`: nearer, on the same rays
    return (x0, x1, y0, y1), undecided, (near * front, far)


def _extent(x, reach, near, far):
    """Tan-space interval of [x - reach, x + reach] over depths near..far (> 0)."""
    low, high = x - reach, x + reach
    return (np.where(low < 0, low / near, low / far), np.where(high > 0, high / near, high / far))


def _ball_box(c, r, depth):
    """A conservative tan-space box of a ball: the box around it, seen from the eye."""
    near, far = depth - r, depth + r
    undecided = near <= EYE_MARGIN * depth
    near = np.maximum(near, np.float32(1e-30))
    (x0, x1), (y0, y1) = _extent(c[:, 0], r, near, far), _extent(c[:, 1], r, near, far)
    return (x0, x1, y0, y1), undecided


# -- from proxies to kept instances -------------------------------------------------------

def pixel_ranges(proxies: Proxies, projection, orthographic: bool, size) -> ScreenBoxes:
    """Which instances can draw a fragment in a target of `size`, and where."""
    projection = np.asarray(projection, np.float32)
    x0, x1, y0, y1 = proxies.box
    undecided = proxies.undecided | ~np.isfinite(x0 + x1 + y0 + y1)
    scale_x, scale_y = projection[0, 0], projection[1, 1]
    offset_x, offset_y = (projection[0, 3], projection[1, 3]) if orthographic else (0.0, 0.0)
    columns = _centres(x0 * scale_x + offset_x, x1 * scale_x + offset_x, size[0])
    rows = _centres(y0 * scale_y + offset_y, y1 * scale_y + offset_y, size[1])
    near_plane, far_plane = _clip_planes(projection, orthographic)
    nearest_vertex, farthest_vertex = proxies.depth_range
    clipped = (farthest_vertex < near_plane) | (nearest_vertex > far_plane) | proxies.gone
    hits = (columns[0] <= columns[1]) & (rows[0] <= rows[1])
    keep = ~clipped & (hits | undecided)
    near = window_depth(np.maximum(proxies.nearest, near_plane), projection, orthographic)
    # an undecided proxy's box means nothing: it covers the whole target
    for first, last, side in ((columns[0], columns[1], size[0]), (rows[0], rows[1], size[1])):
        first[undecided] = 0
        last[undecided] = side - 1
    return ScreenBoxes(keep, columns, rows, near)


def _centres(low_ndc, high_ndc, side):
    """First and last pixel centre (i + 0.5) inside [low, high] in NDC, clamped to the target."""
    low = (low_ndc + 1.0) * (0.5 * side) - PIXEL_MARGIN
    high = (high_ndc + 1.0) * (0.5 * side) + PIXEL_MARGIN
    first = np.ceil(np.clip(low - 0.5, -1.0, side)).astype(np.int32)
    last = np.floor(np.clip(high - 0.5, -1.0, side)).astype(np.int32)
    return np.maximum(first, 0), np.minimum(last, side - 1)


def _clip_planes(projection, orthographic):
    """Near and far plane distances of the projection (camera.py's perspective / orthographic)."""
    a, b = projection[2, 2], projection[2, 3]
    if orthographic:
        return (b + 1.0) / a, (b - 1.0) / a
    return b / (a - 1.0), b / (a + 1.0)


def window_depth(depth, projection, orthographic: bool) -> np.ndarray:
    """Window depth (0..1) of points at view distance `depth` (down -z)."""
    a, b = projection[2, 2], projection[2, 3]
    ndc = (-a * depth + b) if orthographic else (-a * depth + b) / np.maximum(depth, 1e-30)
    return (0.5 * ndc + 0.5).astype(np.float32)


def occluded(boxes: ScreenBoxes, pyramid: "DepthPyramid") -> np.ndarray:
    """(n,) bool: instances whose nearest point is behind every pixel of their box.

    `pyramid`: over the final window depth of the target, (H, W), row 0 at the bottom.
    The box's pixels are bounded by the max over the at most 2x2 texels of the
    coarsest max-depth level where the box spans at most two texels a side."""
    result = np.zeros(len(boxes.near), bool)
    (c0, c1), (r0, r1) = boxes.columns, boxes.rows
    span = np.maximum(np.maximum(c1 - c0, r1 - r0), 1)
    # a span of at most 2^L pixels crosses at most two texels of level L
    levels = np.ceil(np.log2(span.astype(np.float32))).astype(np.int32)
    for level in range(int(levels.max(initial=0)) + 1):
        index = np.flatnonzero(levels == level)
        if len(index):
            deepest = _max_corners(pyramid.level(level), c0[index] >> level, c1[index] >> level,
                                   r0[index] >> level, r1[index] >> level)
            result[index] = boxes.near[index] > deepest + DEPTH_MARGIN
    return result


def _max_corners(image, c0, c1, r0, r1):
    return np.maximum(np.maximum(image[r0, c0], image[r0, c1]), np.maximum(image[r1, c0], image[r1, c1]))


class DepthPyramid:
    """Max-depth levels of a depth image, made as far as asked: level L texel (i, j)
    bounds the pixels [i 2^L, (i + 1) 2^L) x [j 2^L, (j + 1) 2^L)."""

    def __init__(self, depth: np.ndarray):
        self.levels = [depth]

    def level(self, level: int) -> np.ndarray:
        while len(self.levels) <= level:
            self.levels.append(_max_level(self.levels[-1]))
        return self.levels[level]


def _max_level(image: np.ndarray) -> np.ndarray:
    """The next coarser level: max over 2x2 texels (an odd edge padded with far depth 1)."""
    h, w = image.shape
    if h % 2 or w % 2:
        padded = np.ones((h + h % 2, w + w % 2), np.float32)
        padded[:h, :w] = image
        image = padded
    return np.maximum(np.maximum(image[0::2, 0::2], image[0::2, 1::2]),
                      np.maximum(image[1::2, 0::2], image[1::2, 1::2]))


# -- GL: compacted instance buffers -------------------------------------------------------

class CulledGroup:
    """One scene group's kept instances: a buffer for the drawing passes and, with the
    pre-pass, a second for the shading pass (kept and not occluded)."""

    def __init__(self, ctx: moderngl.Context, drawables, index: int):
        from molstyle.render.impostors import DEPTH_LAYOUTS   # impostors imports nothing from here
        from molstyle.render.scene import CYLINDER_LAYOUT, SPHERE_LAYOUT
        group = drawables.groups[index]
        self.group = group
        self.data = group.data
        self.impostor = getattr(drawables, "geometry", "mesh") == "impostor"
        mesh = drawables.cylinder if group.connector else drawables.sphere
        layout = CYLINDER_LAYOUT if group.connector else SPHERE_LAYOUT
        self.buffer = ctx.buffer(reserve=4)
        self.shade_buffer = ctx.buffer(reserve=4)
        self.vao = _vertex_array(ctx, group.program, mesh, self.buffer, layout)
        self.depth_vao = self.shade_vao = self.kept_shade_vao = None
        # the uncut draws, for frames where culling does not pay: single, depth, shade
        self.full = {"single": group.vao}
        if self.impostor:
            passes = drawables.two_pass[index]
            self.full.update(depth=passes.depth_vao, shade=passes.shade_vao)
            self.depth_vao = _vertex_array(ctx, passes.depth_program, mesh, self.buffer,
                                           DEPTH_LAYOUTS[group.connector])
            self.shade_vao = _vertex_array(ctx, passes.shade_program, mesh, self.shade_buffer, layout)
            # without the occlusion test the shading pass draws what the pre-pass drew
            self.kept_shade_vao = _vertex_array(ctx, passes.shade_program, mesh, self.buffer, layout)
        self.count = self.shade_count = 0
        self.kept = np.zeros(0, np.int64)           # indices into data of the drawn instances
        self.boxes: Optional[ScreenBoxes] = None    # their screen boxes (for occlusion)

    def cull(self, view, projection, orthographic, size) -> None:
        shape = bond_proxies if self.group.connector else sphere_proxies
        boxes = pixel_ranges(shape(self.data, view, orthographic, self.impostor), projection,
                             orthographic, size)
        self.kept = np.flatnonzero(boxes.keep)
        self.boxes = boxes.subset(self.kept)
        self.count = self.shade_count = _fill(self.buffer, self.data, self.kept)

    def occlude(self, pyramid: DepthPyramid) -> None:
        shaded = self.kept[~occluded(self.boxes, pyramid)]
        self.shade_count = _fill(self.shade_buffer, self.data, shaded)

    def release(self) -> None:
        for obj in (self.vao, self.depth_vao, self.shade_vao, self.kept_shade_vao, self.buffer,
                    self.shade_buffer):
            if obj is not None:
                obj.release()


def _fill(buffer: moderngl.Buffer, data: np.ndarray, index: np.ndarray) -> int:
    """Orphan and write the rows `index` of data (in order); the count written."""
    rows = data if len(index) == len(data) else data[index]
    buffer.orphan(max(rows.nbytes, 4))
    if len(rows):
        buffer.write(np.ascontiguousarray(rows).tobytes())
    return len(rows)


def _vertex_array(ctx, program, mesh, instances, layout) -> moderngl.VertexArray:
    return ctx.vertex_array(program, [(mesh.vertices, "3f", "a_position"), (instances, *layout)],
                            index_buffer=mesh.indices, index_element_size=4)


# Measured (docs/benchmark.md, "Culling"): the per-instance test costs about as
# much as drawing a fifth of the instances it tests (1M atoms, llvmpipe). Where
# the one-pass scene would keep more than this fraction, it draws everything.
WORTH_KEEPING_AT_MOST = 0.6


class SceneCulling:
    """Culled draws of a drawables' groups, redone when the view, projection or size change.

    `single(i)`, `depth(i)`, `shade(i)`: (vertex array, instance count) for group i in
    the one-pass scene, the depth pre-pass and the shading pass after it. Culling is
    skipped (the full groups drawn: the same pixels) while it does not pay: once a
    test at a projection and size kept more than WORTH_KEEPING_AT_MOST, turning the
    view alone does not test again; zoom, pan or a new size test again. With
    `occlusion` on, every view is tested (the occlusion test needs the boxes)."""

    def __init__(self, ctx: moderngl.Context, drawables):
        self.groups: List[CulledGroup] = [CulledGroup(ctx, drawables, i)
                                          for i in range(len(drawables.groups))]
        self._key = self._culled_key = self._occlusion_key = None
        self._camera = None
        self._kept_share = {}            # (projection, size) -> share the last test kept
        self._skipped = False            # the last one-pass scene drew the full groups
        # the occlusion test after the pre-pass: exact, but on llvmpipe it costs what it
        # saves (docs/benchmark.md, "Culling"), so it is off unless asked for
        self.occlusion = False

    def update(self, camera, size) -> "SceneCulling":
        """The frame's camera and target size; the tests run when a pass asks for draws."""
        self._key = (camera.view.tobytes(), camera.projection.tobytes(), tuple(size))
        self._camera = camera
        return self

    def _cull(self) -> None:
        if self._culled_key == self._key:
            return
        camera, size = self._camera, self._key[2]
        view, projection = np.asarray(camera.view), np.asarray(camera.projection)
        for group in self.groups:
            group.cull(view, projection, camera.orthographic, size)
        self._culled_key, self._occlusion_key = self._key, None
        if len(self._kept_share) > 16:
            self._kept_share.clear()
        total = sum(len(g.data) for g in self.groups)
        self._kept_share[self._key[1:]] = sum(g.count for g in self.groups) / max(total, 1)

    def _pays(self) -> bool:
        """Cull this frame? Skipping draws the same pixels (see the class docstring)."""
        if self._culled_key == self._key or self.occlusion:
            return True
        share = self._kept_share.get(self._key[1:])
        return share is None or share <= WORTH_KEEPING_AT_MOST

    def occlude(self, depth_texture: moderngl.Texture) -> None:
        """After the pre-pass: the shading pass's instances, from the final depth (once a view)."""
        if self._skipped:
            return
        self._cull()
        if self._occlusion_key == self._key:
            return
        if self.occlusion:
            width, height = depth_texture.size
            pyramid = DepthPyramid(np.frombuffer(depth_texture.read(), np.float32).reshape(height, width))
            for group in self.groups:
                group.occlude(pyramid)
        self._occlusion_key = self._key

    def _draw(self, i: int, kind: str):
        group = self.groups[i]
        if kind != "shade":            # the shading pass follows the pre-pass's choice
            self._skipped = not self._pays()
        if self._skipped:
            return group.full[kind], len(group.data)
        self._cull()
        if kind == "shade":
            return (group.shade_vao, group.shade_count) if self.occlusion else (group.kept_shade_vao, group.count)
        return {"single": group.vao, "depth": group.depth_vao}[kind], group.count

    def single(self, i: int):
        return self._draw(i, "single")

    def depth(self, i: int):
        return self._draw(i, "depth")

    def shade(self, i: int):
        return self._draw(i, "shade")

    def drawn(self) -> Tuple[int, int, int]:
        """(all instances, drawn, shaded after occlusion) over the groups: for the benchmarks."""
        if self._skipped:
            total = sum(len(g.data) for g in self.groups)
            return total, total, total
        return (sum(len(g.data) for g in self.groups), sum(g.count for g in self.groups),
                sum(g.shade_count for g in self.groups))

    def release(self) -> None:
        for group in self.groups:
            group.release()
        self.groups.clear()
