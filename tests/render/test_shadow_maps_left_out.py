"""Scene programs leave out the code of shadow maps the style cannot cast
(SHADOW_MAPS, common/shadows.glsl): llvmpipe runs untaken branches, so unused
lookups cost as much as used ones. The pixels are those of the full programs."""
import numpy as np
import pytest

from bench.fixed_cost import all_shadow_maps
from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.render.shadows import shadow_map_count
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import light

SIZE = (160, 120)


def drawn_programs(renderer):
    return {draw.program: kind for group in renderer._drawables.groups for kind, draw in group.draws.items()}


@pytest.mark.parametrize("name", ["default", "education", "advertisement"])
@pytest.mark.parametrize("geometry", ["impostor", "mesh"])
def test_same_pixels_as_with_every_map(gl_ctx, name, geometry):
    molecule = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    style = load_style(name)
    images = []
    for full in (False, True):
        renderer = Renderer(gl_ctx, molecule, style, size=SIZE, geometry=geometry)
        try:
            if full:
                all_shadow_maps(renderer)
            images.append(renderer.render_image())
        finally:
            renderer.release()
    assert np.array_equal(images[0], images[1])


def test_the_count_is_the_lights_that_ask_for_a_shadow():
    assert shadow_map_count(load_style("default").lights) == 0
    assert shadow_map_count(load_style("education").lights) >= 1
    lights = [light((1, 0, 0), shadow="soft")] * 6 + [light((0, 1, 0))]
    assert shadow_map_count(lights) == 4


def test_programs_are_built_for_that_count(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "water.xyz")
    for name in ("default", "education"):
        style = load_style(name)
        renderer = Renderer(gl_ctx, molecule, style, size=SIZE)
        try:
            maps = shadow_map_count(style.lights)
            keys = [key for key, program in renderer.programs._programs.items()
                    if key[1] in ("scene.frag", "scene_impostor.frag") and program in drawn_programs(renderer)]
            assert keys and all(("SHADOW_MAPS", maps) in key[2] for key in keys)
        finally:
            renderer.release()
