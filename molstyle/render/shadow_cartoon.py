"""The cartoon as the shadow pass draws it (render/shadows.py): its tube through
fewer sample rings, over the scene's own vertex buffer (no copy)."""
import moderngl
import numpy as np

from molstyle.render.cartoon import MESH_SHADOW_PROGRAM
from molstyle.render.programs import ProgramCache

# The cartoon is drawn into the maps with every CARTOON_SAMPLE_STEP-th ring of its
# tube (and each segment's last): 4HHB's 82k triangles cost 12 ms of vertex work in
# a map of any size on llvmpipe. The chords cut a helix's curve by about 0.1 A
# (6 samples a residue become 3; 0.15 A at a ribbon's outer edge): the width of a
# soft shadow's penumbra (shadows.SOFT_ANGSTROM).
CARTOON_SAMPLE_STEP = 2
# While the view moves (shadows.ShadowPass: interacting), every fourth ring: a
# quarter of the triangles, chords up to about 0.5 A off a helix ribbon's edge
INTERACTING_SAMPLE_STEP = 4


def coarse_tube(mesh, step: int = CARTOON_SAMPLE_STEP) -> np.ndarray:
    """(T, 3) triangles over the cartoon mesh's own vertices (geometry/cartoon.py):
    its tube through every `step`-th sample ring of each segment and the segment's
    last, full rings, same winding; then its caps as they are."""
    ring = int(mesh.ring)
    sides = []
    for start, end in zip(mesh.starts, mesh.ends):
        kept = np.unique(np.r_[np.arange(start, end, step), end - 1])
        if len(kept) < 2:
            continue
        i, j = kept[:-1], kept[1:]
        k = np.arange(ring)
        k1 = (k + 1) % ring
        a = (i[:, None] * ring + k).reshape(-1)
        b = (j[:, None] * ring + k).reshape(-1)
        c = (i[:, None] * ring + k1).reshape(-1)
        d = (j[:, None] * ring + k1).reshape(-1)
        sides += [np.stack([a, b, c], 1), np.stack([c, b, d], 1)]
    caps = mesh.triangles[mesh.triangles.min(axis=1) >= int(mesh.ends[-1]) * ring] if len(mesh.ends) else None
    parts = sides + ([caps] if caps is not None else [])
    return np.vstack(parts).astype(np.int32) if parts else np.zeros((0, 3), np.int32)


class CartoonShadow:
    """The cartoon's depth-only draws for the maps: coarse tubes over its vertex buffer,
    one for still frames and one, made when first asked for, for a moving view."""

    def __init__(self, ctx, programs: ProgramCache, cartoon):
        self.ctx, self.mesh, self.vertices = ctx, cartoon.mesh, cartoon.vertices
        self.program = programs.get(*MESH_SHADOW_PROGRAM)
        self._draws = {}   # moving (bool) -> (vertex array, index buffer, triangles)
        self.triangles = self._draw(False)[2]

    def _draw(self, moving: bool):
        if moving not in self._draws:
            step = INTERACTING_SAMPLE_STEP if moving else CARTOON_SAMPLE_STEP
            triangles = coarse_tube(self.mesh, step) if self.mesh.ring else self.mesh.triangles
            indices = self.ctx.buffer(triangles.astype("i4").tobytes())
            vao = self.ctx.vertex_array(self.program, [(self.vertices, "3f 24x", "a_position")],
                                        index_buffer=indices, index_element_size=4)
            self._draws[moving] = (vao, indices, len(triangles))
        return self._draws[moving]

    def draw(self, view: bytes, projection: bytes, moving: bool = False) -> None:
        self.program["u_view"].write(view)
        self.program["u_projection"].write(projection)
        self._draw(moving)[0].render(moderngl.TRIANGLES)

    def release(self) -> None:
        for vao, indices, _ in self._draws.values():
            vao.release()
            indices.release()
        self._draws.clear()
