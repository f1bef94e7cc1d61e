"""The cartoon's backbone path: trace atoms cut into unbroken segments, a Catmull-Rom
spline through them, and a frame (tangent, normal, binormal) at every sample.

All vectorised over every segment at once; Python loops only over segments.
"""
from dataclasses import dataclass
from typing import List

import numpy as np

from molstyle.molecule.residues import HELIX, MAX_STEP, STRAND, Residues


@dataclass(frozen=True)
class Trace:
    """Residues a cartoon draws, in order, cut into segments at gaps."""
    residue: np.ndarray    # (n,) residue index of each control point
    points: np.ndarray     # (n, 3) float64 control points (strands smoothed)
    normals: np.ndarray    # (n, 3) the ribbon's face normal at each point
    starts: np.ndarray     # (s,) first control point of each segment
    ends: np.ndarray       # (s,) one past the last


def segments(residues: Residues, positions: np.ndarray, drawn: np.ndarray):
    """(residue indices, segment starts, ends): unbroken runs of drawn polymer residues.

    A run breaks at a chain change, a change of polymer kind, an undrawn residue in
    between, and where the trace atoms are further apart than a bond allows (a gap:
    residues missing from the file), so a gap is never bridged.
    """
    index = np.flatnonzero((residues.trace >= 0) & drawn)
    if len(index) < 2:
        return index, np.zeros(0, int), np.zeros(0, int)
    p = positions[residues.trace[index]].astype(np.float64)
    step = np.linalg.norm(p[1:] - p[:-1], axis=1)
    kind = residues.kind[index]
    limit = np.where(kind[1:] == kind[:-1], np.vectorize(MAX_STEP.get)(kind[1:]), 0.0)
    joined = ((index[1:] == index[:-1] + 1) & (residues.chain[index[1:]] == residues.chain[index[:-1]])
              & (step <= limit))
    cuts = np.flatnonzero(~joined) + 1
    starts, ends = np.r_[0, cuts], np.r_[cuts, len(index)]
    keep = ends - starts >= 2      # a lone residue has no path
    return index, starts[keep], ends[keep]


def _neighbours(values, starts, ends):
    """Each point's previous and next point within its segment (ends repeat themselves)."""
    n = len(values)
    prev_i, next_i = np.arange(n) - 1, np.arange(n) + 1
    prev_i[starts] = starts
    next_i[ends - 1] = ends - 1
    return values[prev_i], values[next_i]


def build_trace(residues: Residues, positions: np.ndarray, drawn: np.ndarray) -> Trace:
    index, starts, ends = segments(residues, positions, drawn)
    if len(starts):
        keep = np.concatenate([np.arange(a, b) for a, b in zip(starts, ends)])
        lengths = ends - starts
        index = index[keep]
        ends = np.cumsum(lengths)
        starts = ends - lengths
    else:
        index = index[:0]
    points = positions[residues.trace[index]].astype(np.float64)
    ss = residues.secondary[index]
    normals = _face_normals(points, ss, starts, ends)
    points = _smooth_strands(points, ss, residues.element[index], starts, ends)
    return Trace(index, points, normals, starts, ends)


SHARP_TURN = -0.5   # cos 120 degrees


def _face_normals(points, ss, starts, ends):
    """2·P_i − P_{i−1} − P_{i+1}: outward from a helix's axis, across a strand's pleat.

    A strand's pleat alternates side every residue: flipped to agree with the previous
    point so the arrow lies flat; a helix's turns 100° a residue and is kept as it is."""
    prev, nxt = _neighbours(points, starts, ends)
    normals = 2.0 * points - prev - nxt
    # segment ends have no bend: take the neighbour's
    normals[starts] = normals[np.minimum(starts + 1, ends - 1)]
    normals[ends - 1] = normals[np.maximum(ends - 2, starts)]
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-6)
    agree = np.ones(len(points))
    turn = np.einsum("ij,ij->i", normals[1:], normals[:-1])
    agree[1:] = np.sign(turn) + (turn == 0)
    helix = ss == HELIX
    agree[1:][helix[1:] | helix[:-1]] = 1.0
    # a turn past 120 degrees (an ideal helix turns 100; a kink or a helix's end can turn
    # near 180) is taken the short way: the ribbon's section is symmetric, so -N draws
    # the same, and the spline's blend of two near-opposite normals would spin the
    # frame within one interval and pinch the ribbon to a twisted neck
    agree[1:][turn < SHARP_TURN] = -1.0
    agree[starts] = 1.0
    return normals * np.cumprod(agree)[:, None]


def _smooth_strands(points, ss, element, starts, ends, passes: int = 2):
    """Straighten strands (their Cα zigzag) by averaging inner points with neighbours."""
    inner = np.zeros(len(points), bool)
    inner[1:-1] = (ss[1:-1] == STRAND) & (element[:-2] == element[1:-1]) & (element[2:] == element[1:-1])
    inner[starts] = inner[ends - 1] = False
    for _ in range(passes):
        prev, nxt = _neighbours(points, starts, ends)
        points = np.where(inner[:, None], (prev + 2.0 * points + nxt) / 4.0, points)
    return points


@dataclass(frozen=True)
class Path:
    """The spline: M samples, each with a frame, the control interval it lies in and where."""
    position: np.ndarray   # (M, 3)
    tangent: np.ndarray    # (M, 3) unit
    normal: np.ndarray     # (M, 3) unit, perpendicular to the tangent
    binormal: np.ndarray   # (M, 3) unit: tangent x normal
    point: np.ndarray      # (M,) control point at the interval's start
    t: np.ndarray          # (M,) 0..1 along the interval
    starts: np.ndarray     # (s,) first sample of each segment
    ends: np.ndarray       # (s,) one past the last


# Catmull-Rom (uniform) as a matrix on [P_{i-1}, P_i, P_{i+1}, P_{i+2}]
_CR = 0.5 * np.array([[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]], float)


def spline(trace: Trace, samples: int) -> Path:
    """`samples` points per control interval, plus each segment's last point."""
    intervals: List[np.ndarray] = []
    last: List[int] = []
    for a, b in zip(trace.starts, trace.ends):
        intervals.append(np.arange(a, b - 1))
        last.append(b - 1)
    if not intervals:
        empty = np.zeros((0, 3))
        return Path(empty, empty, empty, empty, np.zeros(0, int), np.zeros(0), np.zeros(0, int), np.zeros(0, int))
    starts_of = np.concatenate([np.full(b - a - 1, a) for a, b in zip(trace.starts, trace.ends)])
    ends_of = np.concatenate([np.full(b - a - 1, b) for a, b in zip(trace.starts, trace.ends)])
    i = np.concatenate(intervals)
    counts = (trace.ends - trace.starts - 1) * samples + 1
    # per sample: interval start i and t; each segment's last sample is t = 1 of its last interval
    t = np.tile(np.arange(samples) / samples, len(i))
    point = np.repeat(i, samples)
    seg_start, seg_end = np.repeat(starts_of, samples), np.repeat(ends_of, samples)
    positions = np.cumsum(np.r_[0, counts])
    insert_at = positions[1:] - 1 - np.arange(len(counts))   # where each segment's last sample goes
    point = np.insert(point, insert_at, np.array(last) - 1)
    t = np.insert(t, insert_at, 1.0)
    seg_start = np.insert(seg_start, insert_at, trace.starts)
    seg_end = np.insert(seg_end, insert_at, trace.ends)
    P = trace.points
    controls = np.stack([P[np.maximum(point - 1, seg_start)], P[point], P[point + 1],
                         P[np.minimum(point + 2, seg_end - 1)]], axis=1)
    # a segment's end point repeats: extrapolate it instead, so the ends are not kinked
    first, final = point == seg_start, point + 2 >= seg_end
    controls[first, 0] = 2 * controls[first, 1] - controls[first, 2]
    controls[final, 3] = 2 * controls[final, 2] - controls[final, 1]
    powers = np.stack([np.ones_like(t), t, t * t, t * t * t], axis=1)
    slopes = np.stack([np.zeros_like(t), np.ones_like(t), 2 * t, 3 * t * t], axis=1)
    position = np.einsum("mk,kj,mjd->md", powers, _CR, controls)
    tangent = np.einsum("mk,kj,mjd->md", slopes, _CR, controls)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-9)
    N = trace.normals
    normal = (1 - t)[:, None] * N[point] + t[:, None] * N[point + 1]
    normal = _perpendicular(normal, tangent)
    binormal = np.cross(tangent, normal)
    sample_ends = np.cumsum(counts)
    return Path(position, tangent, normal, binormal, point, t, sample_ends - counts, sample_ends)


def _perpendicular(vectors, tangent):
    """vectors made unit and perpendicular to tangent; any perpendicular where degenerate."""
    v = vectors - np.einsum("ij,ij->i", vectors, tangent)[:, None] * tangent
    length = np.linalg.norm(v, axis=1)
    bad = length < 1e-6
    if bad.any():
        axis = np.where(np.abs(tangent[bad, 0:1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
        v[bad] = np.cross(tangent[bad], axis)
        length[bad] = np.linalg.norm(v[bad], axis=1)
    return v / length[:, None]
