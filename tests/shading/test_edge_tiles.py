"""edgePost at a stride of one pixel draws its seed only on the 8x8 tiles where a
line can start (issue 15: the education style's edge pass cost 12.4 ms on C60 and
15.2 ms on water, three atoms, because every pixel of its region read five normal
texels, five depth texels and the colour). The pictures stay those of the seed run
on every pixel.

Counted with a GL occlusion query (samples passed: every fragment the pass's draws
wrote), measured against the G-buffer the pass reads.
"""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.effects import edge
from molstyle.render.region import grown
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import style

SIZE = (320, 240)
TILE = 8


def drawn_frame(ctx, name, sty, view=View(), size=SIZE):
    renderer = Renderer(ctx, read_molecule(BUNDLED_MOLECULES / name), sty, size=size)
    renderer.set_view(view)
    return renderer


def edge_samples(ctx, renderer):
    """(fragments the edge effect's draws wrote in one frame, its region, the
    G-buffer's coverage (rows bottom first) as the pass read it)."""
    chain = renderer._chain
    index = [r.shader.name for r in chain.resolved].index("edgePost")
    effect = chain.effects[index]
    query, seen = ctx.query(samples=True), {}
    run = type(effect).run

    def counted(self, post, properties):
        with query:
            run(self, post, properties)
        seen["region"] = post.region
    effect.run = counted.__get__(effect)
    renderer.render_frame()
    ctx.finish()
    width, height = renderer.gbuffer.size
    normal = np.frombuffer(renderer.gbuffer.normal.read(), np.uint8).reshape(height, width, 4)
    return query.samples, seen["region"], normal[..., 3] > 0


def live_tile_pixels(covered, region):
    """Pixels of the region in 8x8 tiles whose pixels or ring hold a covered pixel."""
    ring = np.pad(covered, 1)
    near = np.zeros_like(covered)
    for dy in range(3):
        for dx in range(3):
            near |= ring[dy:dy + covered.shape[0], dx:dx + covered.shape[1]]
    h, w = covered.shape
    tiles = near.reshape(h // TILE, TILE, w // TILE, TILE).any(axis=(1, 3))
    live = np.repeat(np.repeat(tiles, TILE, axis=0), TILE, axis=1)
    x, y, rw, rh = region or (0, 0, w, h)
    return int(live[y:y + rh, x:x + rw].sum()), int(near[y:y + rh, x:x + rw].sum())


@pytest.mark.parametrize("name", ["water.xyz", "c60.xyz", "caffeine.xyz"])
def test_the_seed_shades_only_the_tiles_where_a_line_can_start(gl_ctx, name):
    renderer = drawn_frame(gl_ctx, name, load_style("education"))
    samples, region, covered = edge_samples(gl_ctx, renderer)
    renderer.release()
    live, needed = live_tile_pixels(covered, region)
    x, y, w, h = region or (0, 0, *SIZE)
    tiles = (-(-w // TILE) + 1) * (-(-h // TILE) + 1)   # the tile pass's texels, at most
    # b4869e6: the seed shaded every pixel of the region (water: 76800, 4.0x the tiles')
    assert samples <= live + tiles, (samples, live, w * h)
    assert samples >= needed, "every pixel that can start a line is shaded"
    assert samples < 0.75 * w * h


def rendered(ctx, name, sty, view, monkeypatch=None):
    """The image, with the seed on the tiles as the pass finds them, or (given
    monkeypatch) on every pixel of the region, as where points are smaller than a tile."""
    renderer = drawn_frame(ctx, name, sty, view, size=(203, 151))   # tiles past the far edges
    if monkeypatch is not None:
        monkeypatch.setattr(edge, "tiles_fit", lambda ctx: False)
    # stale pixels in the ping-pong target must not show where the pass draws nothing
    renderer.gbuffer.spare_fbo.clear(1.0, 0.0, 1.0, 1.0)
    image = renderer.render_image()
    renderer.release()
    if monkeypatch is not None:
        monkeypatch.undo()
    return image


VIGNETTE = style("default", post=[("vignettePost", {"strength": 0.8, "radius": 0.2}),
                                  ("edgePost", {"edge_color": (200, 30, 90)})])


@pytest.mark.parametrize("name,sty", [("c60.xyz", "education"), ("water.xyz", "education"),
                                      ("caffeine.xyz", "illustrative"), ("c60.xyz", VIGNETTE)])
def test_same_pixels_as_the_seed_on_every_pixel(gl_ctx, monkeypatch, name, sty):
    sty = load_style(sty) if isinstance(sty, str) else sty
    for view in (View(), View(rotation=rotation_matrix(30, 60, 0), zoom=0.6, pan=(0.5, -0.3))):
        tiled = rendered(gl_ctx, name, sty, view)
        seeded = rendered(gl_ctx, name, sty, view, monkeypatch)
        assert np.any(tiled != tiled[0, 0]), "something drawn"
        np.testing.assert_array_equal(tiled, seeded)


def test_a_background_an_effect_before_changed_is_copied(gl_ctx):
    """Where no line starts but the input is not the background (a vignette before
    the edges), the tiles are copied (edge_keep.frag), not left as the output's fill."""
    renderer = drawn_frame(gl_ctx, "water.xyz", VIGNETTE)
    renderer.render_frame()
    width, height = SIZE
    tiles = renderer._chain.scratch.get("edge-tiles", (width // TILE, height // TILE), components=1)[0]
    kinds = np.frombuffer(tiles.read(), np.uint8)
    renderer.release()
    copied = (kinds > 0) & (kinds < 255)
    assert copied.sum() > 0.5 * kinds.size, "the vignette's background tiles are copied"
    assert (kinds == 255).sum() > 0, "the molecule's get the seed"


def test_the_tile_size_is_one_constant():
    from molstyle.resources import shaders_dir
    assert edge.TILE == TILE
    for name, text in (("edge_tiles.frag", f"const int TILE = {TILE};"),
                       ("edge_tiles.vert", f"const float TILE = {TILE:.1f};")):
        assert text in (shaders_dir() / "post" / name).read_text(), name
