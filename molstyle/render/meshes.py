"""Unit meshes instanced per atom and per half-bond, with levels of detail."""
from functools import lru_cache

import numpy as np

# Icosphere subdivision levels 1-4 (sphere_level): 20 * 4**level triangles (80 to 5120);
# the cylinder's segments per level.
CYLINDER_SEGMENTS = {1: 8, 2: 12, 3: 20, 4: 32}


@lru_cache(maxsize=None)
def icosphere(level: int):
    """Unit sphere: (vertices (V,3) float32, triangle indices (T,3) int32), outward CCW."""
    t = (1.0 + 5 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    vertices = [np.array(v, float) / np.linalg.norm(v) for v in verts]
    for _ in range(level):
        midpoint = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                m = vertices[a] + vertices[b]
                vertices.append(m / np.linalg.norm(m))
                midpoint[key] = len(vertices) - 1
            return midpoint[key]

        split = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            split += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = split
    return np.array(vertices, np.float32), np.array(faces, np.int32)


@lru_cache(maxsize=None)
def cylinder(segments: int):
    """Open unit cylinder along +z from z=0 to z=1, radius 1: (vertices (V,3), indices (T,3)).

    The vertex position doubles as the normal (x, y, 0). No caps: the atom
    spheres cover the ends, and capless sides are what the hull outline extrudes.
    """
    angles = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    bottom = np.column_stack([ring, np.zeros(segments)])
    top = np.column_stack([ring, np.ones(segments)])
    vertices = np.vstack([bottom, top]).astype(np.float32)
    i = np.arange(segments)
    j = (i + 1) % segments
    tris = np.concatenate([np.stack([i, j, j + segments], 1), np.stack([i, j + segments, i + segments], 1)])
    return vertices, tris.astype(np.int32)


def sphere_level(n_atoms: int, radius_px: float) -> int:
    """Finer spheres when atoms are large on screen, coarser when there are many."""
    if radius_px < 4 or n_atoms > 50_000:
        level = 1
    elif radius_px < 12 or n_atoms > 8_000:
        level = 2
    elif radius_px < 40 or n_atoms > 1_000:
        level = 3
    else:
        level = 4
    return level
