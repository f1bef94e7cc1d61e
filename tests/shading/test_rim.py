"""The rim light every object shader has (shading/rim.py, shaders/common/rim.glsl)."""
import numpy as np
import pytest

from molstyle.shading.registry import OBJECT, registry
from molstyle.shading.rim import RimLight
from tests.scenes import erode, foreground, molecule
from tests.shading.probe import BACK_LIGHT, SPACEFILL, SPHERE, render, stylesheet

OBJECT_SHADERS = sorted(name for name, cls in registry().items() if cls.kind == OBJECT)
BOND = molecule(["C", "C"], [(-1.5, 0.0, 0.0), (1.5, 0.0, 0.0)], [(0, 1)])


def draw(gl_ctx, shader, mol=SPHERE, representation=SPACEFILL, **properties):
    # lit from behind: the front is dark in every shader (hatch: dark paper), so an added rim shows
    if shader == "hatch":
        properties = {"paper": [40, 40, 40], **properties}
    doc = stylesheet(shader, properties, lights=BACK_LIGHT, bgcolor=(0, 0, 0),
                     representation=representation)
    return render(gl_ctx, mol, doc)


def ring(image, width):
    """A sphere's outermost `width` pixels, and its inner half (by radius)."""
    mask = foreground(image, (0, 0, 0))
    ys, xs = np.nonzero(mask)
    radius = (xs.max() - xs.min() + 1) / 2.0
    yy, xx = np.mgrid[:mask.shape[0], :mask.shape[1]]
    distance = np.hypot(yy - ys.mean(), xx - xs.mean())
    return mask & ~erode(mask, width), mask & (distance < 0.5 * radius)


def test_every_object_shader_has_the_rim_light():
    for name in OBJECT_SHADERS:
        assert issubclass(registry()[name], RimLight), name


@pytest.mark.parametrize("shader", OBJECT_SHADERS)
def test_rim_width_lights_the_silhouette(gl_ctx, shader):
    plain = draw(gl_ctx, shader, rim_color=[255, 0, 0], rim_width=0.0)
    rim = draw(gl_ctx, shader, rim_color=[255, 0, 0], rim_width=0.3)
    edge, centre = ring(plain, 3)
    red = rim[..., 0].astype(int) - plain[..., 0].astype(int)
    assert red[edge].mean() > 60           # the edge gains red
    assert np.abs(red[centre]).max() <= 1  # the centre (beyond the width) does not


@pytest.mark.parametrize("shader", OBJECT_SHADERS)
def test_rim_width_sets_how_far_in_it_reaches(gl_ctx, shader):
    def lit(width):
        image = draw(gl_ctx, shader, rim_color=[255, 0, 0], rim_width=width)
        base = draw(gl_ctx, shader, rim_width=0.0)
        return int((image[..., 0].astype(int) - base[..., 0] > 20).sum())
    assert lit(0.6) > 1.5 * lit(0.15) > 0


@pytest.mark.parametrize("shader", OBJECT_SHADERS)
def test_rim_color_is_the_light_added(gl_ctx, shader):
    base = draw(gl_ctx, shader, rim_width=0.0).astype(int)
    blue = draw(gl_ctx, shader, rim_color=[0, 0, 255], rim_width=0.4).astype(int) - base
    green = draw(gl_ctx, shader, rim_color=[0, 255, 0], rim_width=0.4).astype(int) - base
    edge, _ = ring(base.astype(np.uint8), 3)
    assert blue[edge][:, 2].mean() > 60 and abs(blue[edge][:, 1].mean()) < 5
    assert green[edge][:, 1].mean() > 60 and abs(green[edge][:, 2].mean()) < 5


def test_a_bond_gets_its_rim_along_its_sides(gl_ctx):
    # a bond seen from the side: the rim lies along its two silhouette lines; its
    # middle line (n.v = 1) keeps the shader's colour
    sticks = {"atom_radius": "covalent", "atom_scale": 0.1, "bond_radius": 0.5}
    plain = draw(gl_ctx, "default", BOND, sticks, rim_width=0.0).astype(int)
    rim = draw(gl_ctx, "default", BOND, sticks, rim_color=[255, 0, 0], rim_width=0.3).astype(int)
    mask = foreground(plain.astype(np.uint8), (0, 0, 0))
    rows = np.nonzero(mask[:, 64])[0]
    middle, side = (rows.min() + rows.max()) // 2, rows.min() + 1
    gain = rim[..., 0] - plain[..., 0]
    assert np.abs(gain[middle, 40:88]).max() <= 1
    assert gain[side, 40:88].min() > 60
