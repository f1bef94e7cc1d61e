"""FXAA leaves flat pixels to the copy of its input: they discard instead of
writing the centre (llvmpipe then skips the edge search of a block with no edge),
so only pixels on an edge are written, and the image is the one the shader gave
when it wrote every pixel."""
import shutil

import moderngl
import numpy as np

from bench.frame_floor import TreeCache
from molstyle.molecule import read_molecule
from molstyle.render.antialias import FXAA, FXAA_FRAGMENT
from molstyle.render.postchain import FULLSCREEN
from molstyle.render.programs import ProgramCache
from molstyle.render.renderer import Renderer
from molstyle.resources import shaders_dir
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

SIZE = (64, 32)
MAGENTA = (255, 0, 255, 255)


def test_flat_pixels_are_not_written(gl_ctx):
    """One vertical edge (black | white) run through the program onto a target
    filled with magenta: only the columns beside the edge change."""
    image = np.zeros((SIZE[1], SIZE[0], 4), np.uint8)
    image[:, SIZE[0] // 2:] = 255
    image[..., 3] = 255
    source = gl_ctx.texture(SIZE, 4, image.tobytes())
    target_texture = gl_ctx.texture(SIZE, 4)
    target = gl_ctx.framebuffer(color_attachments=[target_texture])
    cache = ProgramCache(gl_ctx)
    try:
        program = cache.get(FULLSCREEN, FXAA_FRAGMENT)
        target.clear(*(c / 255.0 for c in MAGENTA))
        target.use()
        source.use(location=0)
        program["t_color"] = 0
        program["u_texel"] = (1.0 / SIZE[0], 1.0 / SIZE[1])
        gl_ctx.vertex_array(program, []).render(moderngl.TRIANGLES, vertices=3)
        out = np.frombuffer(target_texture.read(), np.uint8).reshape(SIZE[1], SIZE[0], 4)
    finally:
        cache.release()
        for obj in (target, target_texture, source):
            obj.release()
    written = ~np.all(out == MAGENTA, axis=2)
    edge = SIZE[0] // 2
    assert written[:, edge - 1:edge + 1].all(), "the pixels on the edge are anti-aliased"
    assert not written[:, :edge - 2].any() and not written[:, edge + 2:].any(), "flat pixels discard"


def test_the_image_is_that_of_writing_every_pixel(gl_ctx, tmp_path):
    root = tmp_path / "shaders"
    shutil.copytree(shaders_dir(), root)
    fxaa = root / FXAA_FRAGMENT
    fxaa.write_text(fxaa.read_text().replace("        discard;\n", "        o_color = center;\n        return;\n"))
    molecule = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    images = []
    for old in (False, True):
        renderer = Renderer(gl_ctx, molecule, load_style("education"), size=(320, 240), antialias=True)
        try:
            if old:
                renderer._fxaa = FXAA(gl_ctx, TreeCache(gl_ctx, root))
            images.append(renderer.render_image())
        finally:
            renderer.release()
    assert np.array_equal(images[0], images[1])
