"""Culling: the scene pass draws only the instances that can change a pixel.

Exact by construction: an instance is dropped only where it provably writes no
fragment, so the image is the same with culling on or off
(tests/render/test_culling.py). The test is per instance, in numpy: from the
view, the projection and the target size, each instance's proxy (the impostor's
quad exactly as its vertex shader lays it out, or a ball around the mesh) gets a
screen box. GL rasterises a fragment only at a pixel centre inside a triangle,
so a box holding no pixel centre of the target (outside the frustum, or between
centres: a small or distant atom, many bonds at a reduced render scale)
draws nothing. (An occlusion test after the depth pre-pass was tried and
removed: on llvmpipe it cost what it saved; docs/benchmark.md, history.)

Kept instances stay in their original order (a masked copy), so ties in depth
resolve as without culling. Work is done when the view, the projection or the
target size changes (and not at all where it would not pay: SceneCulling); a
frame with none of those changed only draws. The shadow
and hull passes draw the full groups: the light sees other atoms than the
camera, and a hull can poke out from behind the atom in front.
"""
from dataclasses import dataclass
from typing import List, Tuple

import moderngl
import numpy as np

from molstyle.render.impostors import PointDraw, point_vertex_array
from molstyle.render.scene import vertex_array

PIXEL_MARGIN = 0.05        # pixels: float rounding and llvmpipe's 1/256 px vertex snapping
EYE_MARGIN = 1e-4          # fraction of the depth: a proxy this close to the eye is always kept


@dataclass
class Proxies:
    """Screen boxes of one group's proxies, from its view-space geometry."""
    box: Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]   # x0, x1, y0, y1 in NDC
    undecided: np.ndarray      # (n,) bool: reaches the eye plane, no box: always kept
    depth_range: Tuple[np.ndarray, np.ndarray]   # nearest and farthest proxy vertex (view distance)
    gone: np.ndarray           # (n,) bool: the shader puts it out of clip space itself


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
        return Proxies(box, nothing, span, nothing)
    if impostor:
        box, undecided, span = _quad_box(c, r, depth)
        return Proxies(box, undecided, span, nothing)
    box, undecided = _ball_box(c, r, depth)
    return Proxies(box, undecided, (depth - r, depth + r), nothing)


def bond_proxies(data: np.ndarray, view, orthographic: bool, impostor: bool) -> Proxies:
    """Bond rows (start, end, radius, ...). Impostor: the rectangle of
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
            return Proxies(box, nothing, (depth - reach, depth + reach), nothing)
        box, undecided = _ball_box(middle, reach, depth)
        return Proxies(box, undecided, (depth - reach, depth + reach), np.zeros(len(r), bool))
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
    # the shader moves a bond row with an end at or behind the eye out of clip space
    gone = np.zeros(len(r), bool) if orthographic else ~(near_end > r)
    return Proxies(box, np.zeros(len(r), bool), (nearest, mean), gone)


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

def drawn_at_all(proxies: Proxies, projection, orthographic: bool, size) -> np.ndarray:
    """(n,) bool: the instances that can draw a fragment in a target of `size`."""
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
    return ~clipped & (hits | undecided)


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


# -- GL: compacted instance buffers -------------------------------------------------------

class CulledGroup:
    """One scene group's kept instances: a buffer of them, and a vertex array over it
    for each of the group's draws (scene.Draw: the same program and layout)."""

    def __init__(self, ctx: moderngl.Context, drawables, index: int):
        group = drawables.groups[index]
        self.group = group
        self.data = group.data
        self.impostor = drawables.geometry == "impostor"
        mesh = drawables.cylinder if group.connector else drawables.sphere
        self.buffer = ctx.buffer(reserve=4)
        # point sprites (impostors.PointDraw) draw the same rows one vertex each
        self.vaos = {kind: point_vertex_array(ctx, draw.program, self.buffer, draw.colour)
                     if isinstance(draw, PointDraw)
                     else vertex_array(ctx, draw.program, mesh, self.buffer, group.connector, draw.colour)
                     for kind, draw in group.draws.items()}
        self.count = 0
        self.kept = np.zeros(0, np.int64)           # indices into data of the drawn instances

    def drop(self) -> None:
        """Give the kept rows' storage back while the full group is drawn: with
        llvmpipe a buffer is CPU memory, here a second copy of the instance rows."""
        if self.count:
            self.buffer.orphan(4)
            self.count = 0

    def cull(self, view, projection, orthographic, size) -> None:
        shape = bond_proxies if self.group.connector else sphere_proxies
        keep = drawn_at_all(shape(self.data, view, orthographic, self.impostor), projection,
                            orthographic, size)
        self.kept = np.flatnonzero(keep)
        self.count = _fill(self.buffer, self.data, self.kept)

    def release(self) -> None:
        for vao in self.vaos.values():
            vao.release()
        self.buffer.release()


def _fill(buffer: moderngl.Buffer, data: np.ndarray, index: np.ndarray) -> int:
    """Orphan and write the rows `index` of data (in order); the count written."""
    rows = data if len(index) == len(data) else data[index]
    buffer.orphan(max(rows.nbytes, 4))
    if len(rows):
        buffer.write(np.ascontiguousarray(rows).tobytes())
    return len(rows)


# Measured (docs/benchmark.md, "Culling"): the per-instance test costs about as
# much as drawing a fifth of the instances it tests (1M atoms, llvmpipe). Where
# the one-pass scene would keep more than this fraction, it draws everything.
WORTH_KEEPING_AT_MOST = 0.6


class SceneCulling:
    """Culled draws of a drawables' groups, redone when the view, projection or size change.

    `draw(i, kind)`: (vertex array, instance count) for group i's draw `kind`
    ("single", or the pre-pass's "depth" and "shade"). Culling is skipped (the full
    groups drawn: the same pixels) while it does not pay: once a test at a
    projection and size kept more than WORTH_KEEPING_AT_MOST, turning the view
    alone does not test again; zoom, pan or a new size test again."""

    def __init__(self, ctx: moderngl.Context, drawables):
        self.groups: List[CulledGroup] = [CulledGroup(ctx, drawables, i)
                                          for i in range(len(drawables.groups))]
        self._key = self._culled_key = None
        self._camera = None
        self._kept_share = {}            # (projection, size) -> share the last test kept
        self._skipped = False            # the last scene drew the full groups

    def update(self, camera, size) -> "SceneCulling":
        """The frame's camera and target size; the test runs when a pass asks for draws."""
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
        self._culled_key = self._key
        if len(self._kept_share) > 16:
            self._kept_share.clear()
        total = sum(len(g.data) for g in self.groups)
        self._kept_share[self._key[1:]] = sum(g.count for g in self.groups) / max(total, 1)

    def _pays(self) -> bool:
        """Cull this frame? Skipping draws the same pixels (see the class docstring)."""
        if self._culled_key == self._key:
            return True
        share = self._kept_share.get(self._key[1:])
        return share is None or share <= WORTH_KEEPING_AT_MOST

    def draw(self, i: int, kind: str):
        group = self.groups[i]
        if not kind.endswith("shade"):   # the shading pass follows the pre-pass's choice
            self._skipped = not self._pays()
            if self._skipped and self._culled_key is not None:
                # culling stopped paying: the compacted copies (1M atoms: about 100
                # bytes an atom) go until a test runs again
                for culled in self.groups:
                    culled.drop()
                self._culled_key = None
        if self._skipped:
            return group.group.draws[kind].vao, len(group.data)
        self._cull()
        return group.vaos[kind], group.count

    def drawn(self) -> Tuple[int, int]:
        """(all instances, drawn) over the groups: for the benchmarks and tests."""
        total = sum(len(g.data) for g in self.groups)
        return total, total if self._skipped else sum(g.count for g in self.groups)

    def release(self) -> None:
        for group in self.groups:
            group.release()
        self.groups.clear()
