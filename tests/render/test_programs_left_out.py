"""Scene programs compile in what the style fixes: the number of lights
(LIGHT_COUNT, common/lights.glsl: constant light loops), whether all are
directional (DIRECTIONAL_LIGHTS: no point-light code) and, where an object
shader's rim width is 0, no rim-light code (NO_RIM, common/rim.glsl). llvmpipe
runs a loop's uniform-indexed gathers and both sides of a branch, so this is
what it costs less. The pixels are those of the programs without either."""
import dataclasses

import numpy as np
import pytest

from bench.fixed_cost import LEFT_OUT, built_without
from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from molstyle.style.model import LightSettings, frozen_map
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import light

SIZE = (160, 120)
SCENE_FRAGMENTS = ("scene.frag", "scene_impostor.frag")


def point_light(position, **settings):
    return LightSettings(type="point", position=tuple(position), **settings)


def with_rim(style, width):
    """Every object-shader instance of `style` with rim_width `width`."""
    shaders = {}
    for name, instance in style.shaders.items():
        properties = dict(instance.properties)
        if "rim_width" in properties:
            properties["rim_width"] = width
        shaders[name] = dataclasses.replace(instance, properties=frozen_map(properties))
    return dataclasses.replace(style, shaders=frozen_map(shaders))


def image(ctx, molecule, style, geometry, left_out=()):
    with built_without(left_out):
        renderer = Renderer(ctx, molecule, style, size=SIZE, geometry=geometry)
    try:
        return renderer.render_image()
    finally:
        renderer.release()


def scene_keys(renderer):
    drawn = {draw.program for group in renderer._drawables.groups for draw in group.draws.values()}
    drawn |= {group.programs["scene"] for group in renderer._drawables.cartoon.groups}
    return [key for key, program in renderer.programs._programs.items()
            if key[1] in SCENE_FRAGMENTS and program in drawn]


@pytest.mark.parametrize("name", ["default", "education", "advertisement"])
@pytest.mark.parametrize("geometry, file", [("impostor", "caffeine.xyz"), ("mesh", "caffeine.xyz"),
                                            ("impostor", "1crn.pdb")])
def test_same_pixels_as_the_programs_without_them(gl_ctx, name, geometry, file):
    """1CRN: the cartoon's programs (which also leave out the shadow maps no light casts)."""
    molecule = read_molecule(BUNDLED_MOLECULES / file)
    style = load_style(name)
    three = dataclasses.replace(style, lights=(light((-6, 7, 10)), light((8, -2, 5), intensity=0.4),
                                               light((0, 0, 10), intensity=0.2)))
    point = dataclasses.replace(style, lights=(light((-6, 7, 10)), point_light((3, 4, 12))))
    for variant in (style, three, point, with_rim(style, 0.4)):
        ours = image(gl_ctx, molecule, variant, geometry)
        assert np.array_equal(ours, image(gl_ctx, molecule, variant, geometry, LEFT_OUT["before"]))


@pytest.mark.parametrize("file", ["water.xyz", "1crn.pdb"])
def test_programs_are_built_for_the_lights_and_the_rim(gl_ctx, file):
    """Spheres and bonds (water), the cartoon (1CRN's protein in `default`)."""
    molecule = read_molecule(BUNDLED_MOLECULES / file)
    style = load_style("default")
    three = dataclasses.replace(style, lights=(light((1, 0, 1)), light((0, 1, 1)), light((0, 0, 1))))
    point = dataclasses.replace(style, lights=(light((1, 0, 1)), point_light((0, 3, 9))))
    for variant, lights, rim in ((style, 2, False), (three, 3, False), (point, 2, False),
                                 (with_rim(style, 0.3), 2, True)):
        renderer = Renderer(gl_ctx, molecule, variant, size=SIZE)
        try:
            keys = scene_keys(renderer)
            assert any((key[0] == "geometry/mesh.vert") == (file == "1crn.pdb") for key in keys)
            assert keys and all(("LIGHT_COUNT", lights) in key[2] and ("SHADOW_MAPS", 0) in key[2] for key in keys)
            assert all((("NO_RIM", True) in key[2]) != rim for key in keys)
            directional = variant is not point
            assert all((("DIRECTIONAL_LIGHTS", True) in key[2]) == directional for key in keys)
        finally:
            renderer.release()


def test_a_rim_turned_on_by_a_property_is_drawn(gl_ctx):
    """The rim width moves between 0 and more by a property edit (the editor, a
    reloaded stylesheet): the programs are rebuilt with the rim's code."""
    molecule = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    plain, rimmed = load_style("default"), with_rim(load_style("default"), 0.5)
    renderer = Renderer(gl_ctx, molecule, plain, size=SIZE)
    try:
        before = renderer.render_image()
        renderer.set_style(rimmed)
        after = renderer.render_image()
        renderer.set_style(plain)
        back = renderer.render_image()
    finally:
        renderer.release()
    assert not np.array_equal(before, after)
    assert np.array_equal(after, image(gl_ctx, molecule, rimmed, "auto"))
    assert np.array_equal(before, back)
