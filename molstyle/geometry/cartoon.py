"""Cartoon meshes: a tube along the backbone, flat ribbons on helices, arrows on strands.

One indexed triangle mesh per molecule frame, built in numpy (trace.py gives the
spline and its frames). Every sample of the spline carries an elliptical ring of
`ring` vertices: half-width w along the binormal, half-thickness h along the
normal (the face normal of a ribbon: outward from a helix's axis, across a
sheet). Coil is a round tube (w = h = tube radius); w and h ease between the
residues' values, except at an arrow, which starts wide at once and narrows to the
tube at the strand's last (C-terminal) residue, so arrows point N to C.
Segment ends are capped so the surface is closed (the hull pass extrudes it).
"""
from dataclasses import dataclass, field

import numpy as np

from molstyle.geometry.trace import Path, build_trace, spline
from molstyle.molecule.residues import HELIX, STRAND, Residues

ARROW = 1.5        # an arrow's base is this much wider than its strand


@dataclass(frozen=True)
class CartoonShape:
    tube_radius: float = 0.35
    helix_width: float = 2.4
    helix_thickness: float = 0.5
    strand_width: float = 2.0
    strand_thickness: float = 0.5


def shape_of(rep) -> CartoonShape:
    """The cartoon's sizes from a style's representation (style.model.Representation)."""
    return CartoonShape(rep.tube_radius, rep.helix_width, rep.helix_thickness,
                        rep.strand_width, rep.strand_thickness)


def shape_reach(shape: CartoonShape) -> float:
    """How far the surface reaches from its trace atoms: an arrow's base is the widest."""
    return max(shape.tube_radius, shape.helix_width / 2, ARROW * shape.strand_width / 2,
               shape.helix_thickness / 2, shape.strand_thickness / 2)


def residue_reach(residues: Residues, shape: CartoonShape) -> np.ndarray:
    """(R,) how far the cartoon reaches from each residue's trace atom: the tube's
    radius, half a ribbon's width, or an arrow's half-base (the residue before a
    strand's last); for framing the cartoon as drawn, not its atoms."""
    ss, element = residues.secondary, residues.element
    reach = np.full(len(ss), shape.tube_radius)
    reach[ss == HELIX] = max(shape.helix_width, shape.helix_thickness) / 2
    reach[ss == STRAND] = max(shape.strand_width, shape.strand_thickness) / 2
    strand_end = (ss == STRAND) & (np.r_[element[1:], -1] != element)
    arrow_base = np.flatnonzero(strand_end[1:] & (element[:-1] == element[1:]))
    reach[arrow_base] = ARROW * shape.strand_width / 2
    # a ribbon eases to the tube over the interval beside it: half of that is the neighbour's
    wider = reach.copy()
    wider[1:] = np.maximum(wider[1:], reach[:-1])
    wider[:-1] = np.maximum(wider[:-1], reach[1:])
    return np.maximum(wider, shape.tube_radius)


@dataclass(frozen=True)
class CartoonMesh:
    positions: np.ndarray     # (V, 3) float32
    normals: np.ndarray       # (V, 3) float32 unit
    residue: np.ndarray       # (V,) int32 the residue each vertex belongs to
    triangles: np.ndarray     # (T, 3) int32, counter-clockwise seen from outside
    triangle_residue: np.ndarray   # (T,) int32
    helices: int = 0          # helix and strand elements drawn
    strands: int = 0
    segments: int = 0
    # the tube's layout: `ring` vertices per path sample (sample i's ring at i * ring),
    # segment j from sample starts[j] to ends[j] - 1; the caps' vertices follow
    ring: int = 0
    starts: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    ends: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))

    def interleaved(self, colors: np.ndarray) -> np.ndarray:
        """(V, 9) position, normal, colour rows; colors is (R, 3) per residue."""
        return np.column_stack([self.positions, self.normals, colors[self.residue]]).astype(np.float32)


def detail(n_residues: int):
    """(samples per residue, ring vertices): finer for small proteins; on a CPU
    rasteriser vertices cost, and a large protein's residues are small on screen."""
    if n_residues > 4000:
        return 4, 8
    if n_residues > 1500:
        return 5, 10
    if n_residues > 300:
        return 6, 12
    return 8, 16


def build_cartoon(residues: Residues, positions: np.ndarray, drawn: np.ndarray,
                  shape: CartoonShape = CartoonShape(), samples: int = None, ring: int = None) -> CartoonMesh:
    """The cartoon of the drawn polymer residues (drawn: (R,) bool)."""
    trace = build_trace(residues, positions, drawn)
    auto_samples, auto_ring = detail(len(trace.residue))
    path = spline(trace, samples or auto_samples)
    ring = ring or auto_ring
    res_of_point = trace.residue
    # each sample belongs to its nearer control point's residue
    nearer = np.where(path.t < 0.5, path.point, path.point + 1)
    sample_residue = res_of_point[nearer] if len(nearer) else np.zeros(0, int)
    w, h = _profile(residues, trace, path, shape)
    positions_out, normals_out, vertex_sample = _rings(path, w, h, ring)
    triangles = _sides(path, ring)
    cap_pos, cap_norm, cap_sample, cap_tris = _caps(path, w, h, ring, len(positions_out))
    vertex_residue = sample_residue[np.r_[vertex_sample, cap_sample]].astype(np.int32)
    triangles = np.vstack([triangles, cap_tris]).astype(np.int32)
    drawn_ss = residues.secondary[res_of_point], residues.element[res_of_point]
    return CartoonMesh(
        positions=np.vstack([positions_out, cap_pos]).astype(np.float32),
        normals=np.vstack([normals_out, cap_norm]).astype(np.float32),
        residue=vertex_residue, triangles=triangles,
        triangle_residue=vertex_residue[triangles[:, 0]] if len(triangles) else np.zeros(0, np.int32),
        helices=_elements(*drawn_ss, HELIX), strands=_elements(*drawn_ss, STRAND),
        segments=len(path.starts), ring=ring, starts=np.asarray(path.starts, np.int32),
        ends=np.asarray(path.ends, np.int32))


def _elements(ss, element, code) -> int:
    return int(len(np.unique(element[(ss == code) & (element > 0)])))


def _profile(residues, trace, path, shape: CartoonShape):
    """Half-width and half-thickness at every sample."""
    ss = residues.secondary[trace.residue]
    element = residues.element[trace.residue]
    r = shape.tube_radius
    width = np.full(len(ss), r)
    thick = np.full(len(ss), r)
    width[ss == HELIX], thick[ss == HELIX] = shape.helix_width / 2, shape.helix_thickness / 2
    width[ss == STRAND], thick[ss == STRAND] = shape.strand_width / 2, shape.strand_thickness / 2
    # a strand's last residue (next point another element or none): the arrow's tip
    n = len(ss)
    next_el = np.r_[element[1:], -1]
    last_in_seg = np.zeros(n, bool)
    last_in_seg[trace.ends - 1] = True
    tip = (ss == STRAND) & ((next_el != element) | last_in_seg)
    width[tip] = r
    a, b = path.point, path.point + 1
    t = path.t
    ease = t * t * (3 - 2 * t)
    w = width[a] + (width[b] - width[a]) * ease
    h = thick[a] + (thick[b] - thick[a]) * ease
    # the arrow: from ARROW x the strand's width straight down to the tube at the tip
    arrow = tip[b] & (ss[a] == STRAND) & (element[a] == element[b])
    w[arrow] = ARROW * shape.strand_width / 2 * (1 - t[arrow]) + r * t[arrow]
    h[arrow] = thick[a][arrow]
    return w, h


def _rings(path: Path, w, h, ring: int):
    angle = 2 * np.pi * np.arange(ring) / ring
    cos, sin = np.cos(angle)[None, :, None], np.sin(angle)[None, :, None]
    B, N = path.binormal[:, None, :], path.normal[:, None, :]
    offsets = w[:, None, None] * cos * B + h[:, None, None] * sin * N
    # the ellipse's normal: gradient of (x/w)^2 + (y/h)^2
    normals = (cos / w[:, None, None]) * B + (sin / h[:, None, None]) * N
    normals /= np.linalg.norm(normals, axis=2, keepdims=True)
    positions = path.position[:, None, :] + offsets
    sample = np.repeat(np.arange(len(w)), ring)
    return positions.reshape(-1, 3), normals.reshape(-1, 3), sample


def _sides(path: Path, ring: int) -> np.ndarray:
    """Two triangles per ring edge between consecutive samples of a segment."""
    m = len(path.position)
    if m == 0:
        return np.zeros((0, 3), np.int32)
    join = np.ones(m - 1, bool) if m > 1 else np.zeros(0, bool)
    join[path.ends[:-1] - 1] = False    # no strip from a segment's end to the next's start
    i = np.flatnonzero(join)
    k = np.arange(ring)
    k1 = (k + 1) % ring
    a = (i[:, None] * ring + k[None, :]).reshape(-1)
    b = ((i[:, None] + 1) * ring + k[None, :]).reshape(-1)
    c = (i[:, None] * ring + k1[None, :]).reshape(-1)
    d = ((i[:, None] + 1) * ring + k1[None, :]).reshape(-1)
    return np.vstack([np.stack([a, b, c], 1), np.stack([c, b, d], 1)]).astype(np.int32)


def _caps(path: Path, w, h, ring: int, base: int):
    """A flat fan closing each segment's two ends (their own vertices: flat normals)."""
    ends = np.r_[path.starts, path.ends - 1]
    facing = np.r_[-np.ones(len(path.starts)), np.ones(len(path.starts))]
    angle = 2 * np.pi * np.arange(ring) / ring
    cos, sin = np.cos(angle)[None, :, None], np.sin(angle)[None, :, None]
    B, N = path.binormal[ends][:, None], path.normal[ends][:, None]
    rim = path.position[ends][:, None] + w[ends][:, None, None] * cos * B + h[ends][:, None, None] * sin * N
    centre = path.position[ends][:, None]
    verts = np.concatenate([centre, rim], axis=1)                 # (e, ring + 1, 3)
    normal = np.repeat((path.tangent[ends] * facing[:, None])[:, None], ring + 1, axis=1)
    e = len(ends)
    first = base + np.arange(e) * (ring + 1)
    k = np.arange(ring)
    c = np.repeat(first, ring)
    v0 = (first[:, None] + 1 + k[None, :]).reshape(-1)
    v1 = (first[:, None] + 1 + (k[None, :] + 1) % ring).reshape(-1)
    start = np.repeat(facing < 0, ring)
    tris = np.where(start[:, None], np.stack([c, v0, v1], 1), np.stack([c, v1, v0], 1))
    sample = np.repeat(ends, ring + 1)
    return verts.reshape(-1, 3), normal.reshape(-1, 3), sample, tris.reshape(-1, 3)
