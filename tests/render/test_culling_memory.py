"""Where culling stops paying (it would keep most instances), the compacted copies
of the instance rows are given back: with llvmpipe every buffer is CPU memory, and
at 1M atoms that copy is about 100 bytes an atom (bench/memory.py)."""
import numpy as np

from molstyle.bench.sampler import framed
from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES


def test_the_copies_go_when_culling_stops_paying(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")   # all in view: culling keeps all
    renderer = Renderer(gl_ctx, molecule, load_style("default"), size=(160, 120), geometry="impostor")
    try:
        images = []
        for degrees in (0, 3, 6):
            # one framing, as the window keeps it: the projection stays, the view turns
            renderer.set_view(framed(renderer, View(rotation=rotation_matrix(0, degrees, 0))))
            images.append(renderer.render_image())
        culling = renderer._culling
        assert culling.drawn()[0] == culling.drawn()[1], "the full groups are drawn"
        assert all(group.buffer.size <= 4 for group in culling.groups)
        renderer.culling = False
        assert np.array_equal(images[-1], renderer.render_image()), "the same pixels as no culling"
    finally:
        renderer.release()
