"""The SSAO noise tile does not show on a real scene: 4HHB's cartoon in the
`advertisement` style, whose creases (the inner faces of the helices) are deeply
occluded. There the blur must cancel the 4x4 random-normal tile (8 pixels: it is
laid at half resolution), which a Gaussian of the default blur alone leaves at
about 30 % as a grid of blobs.

Measured apart from the geometry: the same frame rendered with two different
random-normal tiles differs only by what the tile leaves after the blur.
"""
import dataclasses
from types import MappingProxyType

import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.effects import ssao
from molstyle.render.renderer import Renderer
from molstyle.shading.properties import srgb_to_linear
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

SIZE = (1024, 768)
PERIOD = 2 * ssao.NOISE_SIZE   # full-resolution pixels
LINEAR = np.array([srgb_to_linear(v) for v in range(256)])


def render(ctx, style, seed=ssao.SEED):
    """Linear brightness per pixel, the random-normal tile drawn from `seed`."""
    original = ssao.random_normals
    ssao.random_normals = lambda: original(seed=seed)
    try:
        renderer = Renderer(ctx, read_molecule(BUNDLED_MOLECULES / "4hhb.pdb"), style, size=SIZE)
        image = renderer.render_image()
        renderer.release()
    finally:
        ssao.random_normals = original
    return LINEAR[image[..., :3].astype(int)].mean(axis=2)


def without_occlusion(style):
    shaders = {name: dataclasses.replace(shader, properties=MappingProxyType(
                   {**shader.properties, "ssao_factor": 0.0}))
               if shader.shader == "ssaoPost" else shader for name, shader in style.shaders.items()}
    return dataclasses.replace(style, shaders=MappingProxyType(shaders))


def test_the_noise_tile_is_blurred_away_in_the_creases(gl_ctx):
    style = load_style("advertisement")
    plain = render(gl_ctx, without_occlusion(style))
    a, b = render(gl_ctx, style), render(gl_ctx, style, seed=ssao.SEED + 17)
    lit = plain > 0.01
    darkening = 1.0 - (a + b) / 2 / np.where(lit, plain, 1.0)
    creases = lit & (darkening > 0.3)
    assert creases.sum() > 3000, creases.sum()
    difference = ((a - b) / np.where(lit, plain, 1.0))
    rows, columns = np.indices(creases.shape)
    phase = (rows % PERIOD) * PERIOD + columns % PERIOD
    means = np.array([difference[creases & (phase == k)].mean() for k in range(PERIOD * PERIOD)])
    grid = np.sqrt(np.mean((means - means.mean()) ** 2)) / darkening[creases].mean()
    total = np.sqrt(np.mean(difference[creases] ** 2)) / darkening[creases].mean()
    # before the fix 0.0092 with the Gaussian alone; ~0.005 (the sampling floor) once the tile cancels
    print(f"tile grid {grid:.4f}, all tile noise {total:.4f}")
    assert grid < 0.007, (grid, total)
