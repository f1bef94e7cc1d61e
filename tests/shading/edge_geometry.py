"""The exact visible geometry of a rendered scene, for edgePost's line tests.

Every pixel centre's ray is cast against the renderer's spheres and bond
cylinders (numpy), so a test knows, without the G-buffer the pass reads, which
object each pixel shows, how far away, and so where lines belong: silhouettes
(the background's edge, one object in front of another) and atom-bond
junctions, but not where two atoms merely intersect at one depth.
"""
import numpy as np


def _rays(camera, size):
    w, h = size
    cols, rows = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    ndc = np.stack([cols / w * 2 - 1, 1 - rows / h * 2], axis=-1).reshape(-1, 2)
    inverse = np.linalg.inv(camera.projection)
    ends = []
    for z in (-1.0, 1.0):
        p = np.concatenate([ndc, np.full((len(ndc), 2), (z, 1.0))], axis=1) @ inverse.T
        ends.append(p[:, :3] / p[:, 3:])
    direction = ends[1] - ends[0]
    return ends[0], direction / np.linalg.norm(direction, axis=1, keepdims=True)


def _primitives(renderer, camera):
    spheres, cylinders = [], []
    to_view = lambda p: (camera.view @ np.append(p, 1.0))[:3]
    for group in renderer._drawables.groups:
        for row in np.asarray(group.data, np.float64):
            if group.connector:
                cylinders.append((to_view(row[0:3]), to_view(row[3:6]), row[6]))
            else:
                spheres.append((to_view(row[0:3]), row[3]))
    return spheres, cylinders


class Visible:
    """ids: per pixel (rows top first) the front-most sphere (0..atoms-1) or
    cylinder (atoms..), -1 for the background; depth: its view distance."""

    def __init__(self, renderer):
        camera = renderer.camera()
        size = renderer.gbuffer.size
        origin, direction = _rays(camera, size)
        spheres, cylinders = _primitives(renderer, camera)
        best, ids = np.full(len(origin), np.inf), np.full(len(origin), -1)
        for k, (centre, radius) in enumerate(spheres):
            oc = origin - centre
            b = np.sum(oc * direction, axis=1)
            disc = b * b - (np.sum(oc * oc, axis=1) - radius * radius)
            t = -b - np.sqrt(np.maximum(disc, 0.0))
            hit = (disc > 0) & (t > 0) & (t < best)
            best[hit], ids[hit] = t[hit], k
        for k, (start, end, radius) in enumerate(cylinders):
            axis = (end - start) / np.linalg.norm(end - start)
            across = direction - np.outer(direction @ axis, axis)
            offset = (origin - start) - np.outer((origin - start) @ axis, axis)
            a, b = np.sum(across * across, axis=1), np.sum(across * offset, axis=1)
            disc = b * b - a * (np.sum(offset * offset, axis=1) - radius * radius)
            t = (-b - np.sqrt(np.maximum(disc, 0.0))) / np.maximum(a, 1e-12)
            along = np.sum((origin + t[:, None] * direction - start) * axis, axis=1)
            hit = (disc > 0) & (t > 0) & (t < best) & (along >= 0) & (along <= np.linalg.norm(end - start))
            best[hit], ids[hit] = t[hit], len(spheres) + k
        self.atoms = len(spheres)
        self.ids = ids.reshape(size[1], size[0])
        # the view distance (-z in view space), as the pass's linear depth
        self.depth = -(origin[:, 2] + best * direction[:, 2]).reshape(size[1], size[0])

    def _pairs(self, where):
        """Both pixels of each 4-neighbour pair for which where(a, b, depth_a, depth_b) holds."""
        marked = np.zeros(self.ids.shape, bool)
        for first, second in (((slice(1, None), slice(None)), (slice(None, -1), slice(None))),
                              ((slice(None), slice(1, None)), (slice(None), slice(None, -1)))):
            edge = where(self.ids[first], self.ids[second], self.depth[first], self.depth[second])
            marked[first] |= edge
            marked[second] |= edge
        return marked

    def kind(self, ids):
        return np.where(ids < 0, 0, np.where(ids < self.atoms, 1, 2))   # background, atom, bond

    def lines(self, step=0.01):
        """Where lines belong: the background's edge, a junction, or a depth step over
        `step` of the nearer distance."""
        def where(a, b, da, db):
            with np.errstate(invalid="ignore"):
                rise = np.abs(da - db) / np.minimum(da, db)
            ka, kb = self.kind(a), self.kind(b)
            return (a != b) & ((ka == 0) | (kb == 0) | (ka != kb) | (rise > step))
        return self._pairs(where)

    def junctions(self):
        """Where an atom meets a bond on screen."""
        return self._pairs(lambda a, b, da, db: self.kind(a) * self.kind(b) == 2)

    def atom_interiors(self, margin):
        """Atom pixels farther than `margin` pixels (4-neighbour steps) from any line."""
        from tests.scenes import dilate
        return (self.kind(self.ids) == 1) & ~dilate(self.lines(), margin)

