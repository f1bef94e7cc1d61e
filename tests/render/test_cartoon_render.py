"""The cartoon drawn: sizes measured on the image follow their properties, gaps stay
open, and the hull, shadow and post passes see the cartoon as they see atoms."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.molecule.residues import HELIX
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.cartoon_scenes import alpha_helix, chain, straight
from tests.conftest import BUNDLED_MOLECULES
from molstyle.style.model import Rule
from tests.scenes import foreground, light, style

SIZE = (320, 240)


def render(ctx, molecule, the_style, size=SIZE):
    renderer = Renderer(ctx, molecule, the_style, size=size)
    try:
        image = renderer.render_image()
        px_per_angstrom = renderer.camera().projection[1, 1] * size[1] / 2
        return image, px_per_angstrom
    finally:
        renderer.release()


def cartoon_style(**representation):
    return style("default", orthographic=True, mode="cartoon", **representation)


@pytest.mark.parametrize("radius", [0.4, 0.9])
def test_tube_radius_is_the_tubes_half_thickness_on_screen(gl_ctx, radius):
    coil = chain(straight(9)[0])           # along x, in the image plane
    image, scale = render(gl_ctx, coil, cartoon_style(tube_radius=radius))
    column = foreground(image)[:, SIZE[0] // 2]
    assert column.sum() == pytest.approx(2 * radius * scale, abs=1.5)


def test_helix_ribbon_width_follows_helix_width(gl_ctx):
    helix = alpha_helix(15)[:, [2, 0, 1]]  # the axis along x, in the image plane
    molecule = chain(helix, secondary=[HELIX] * 15)
    extents = {}
    for width in (1.5, 3.5):
        image, scale = render(gl_ctx, molecule, cartoon_style(helix_width=width))
        columns = np.flatnonzero(foreground(image).any(axis=0))
        extents[width] = (columns[-1] - columns[0] + 1) / scale
    # the ribbon's width lies along the helix axis, tilted 23 degrees (rise 1.5 per
    # 3.5 Å of turn): the helix grows along its axis by that much of the extra width
    grown = extents[3.5] - extents[1.5]
    assert grown == pytest.approx(2.0 * np.cos(np.radians(23)), rel=0.2)


def test_a_gap_is_open_on_screen(gl_ctx):
    ca, numbers = straight(12, skip=(6, 7, 8))
    molecule = chain(ca - ca.mean(axis=0), numbers)
    image, scale = render(gl_ctx, molecule, cartoon_style())
    mask = foreground(image)
    columns = np.flatnonzero(mask.any(axis=0))
    middle = (columns[0] + columns[-1]) // 2 + int(round(0.5 * 3.8 * scale))  # in the gap
    assert not mask[:, middle - 3: middle + 4].any()
    joined = chain(straight(15)[0] - straight(15)[0].mean(axis=0))   # the same without the gap
    assert foreground(render(gl_ctx, joined, cartoon_style())[0])[:, SIZE[0] // 2].any()


def test_the_hull_pass_outlines_the_cartoon(gl_ctx):
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    hull = load_style("education-hull")
    ink = lambda image: (image.sum(axis=2) < 60).sum()
    with_hull, _ = render(gl_ctx, crambin, hull)
    without, _ = render(gl_ctx, crambin, dataclasses.replace(hull, shaders={
        **hull.shaders, "school": dataclasses.replace(hull.shaders["school"], properties={
            **hull.shaders["school"].properties, "hull_size": 0.0})}))
    assert ink(with_hull) > ink(without) + 300


def test_edges_and_occlusion_see_the_cartoon(gl_ctx):
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    red = style("default", post=[("edgePost", {"edge_color": (255, 0, 0)})], mode="cartoon")
    image, _ = render(gl_ctx, crambin, red)
    ink = image.astype(int)
    red = ink[..., 0] - np.maximum(ink[..., 1], ink[..., 2]) > 80   # the cartoon itself is blue
    assert red.sum() > 100
    plain, _ = render(gl_ctx, crambin, style("default", mode="cartoon"))
    occluded, _ = render(gl_ctx, crambin, style("default", post=[("ssaoPost", {"ssao_factor": 2.0})],
                                                 mode="cartoon"))
    darker = plain.astype(int).sum(axis=2) - occluded.astype(int).sum(axis=2) > 30
    assert darker.sum() > 100


def test_the_cartoon_casts_shadows(gl_ctx):
    """A tube in front of a big ion, lit from above and in front: with shadows on, the
    ion darkens where the tube's shadow falls; a hidden tube casts none."""
    ca = straight(7)[0]
    scene = chain(ca - ca.mean(axis=0) + [0.0, 0.0, 3.0], ions=[("Ca", (0.0, -1.5, -2.0))])

    def shot(shadow, tube="cartoon"):
        sun = light((0.0, 10.0, 6.0), shadow="hard" if shadow else "none", strength=0.9)
        the_style = style("default", orthographic=True, lights=(sun,), mode=tube,
                          tube_radius=0.8, atom_scale=2.0)
        the_style = dataclasses.replace(the_style, rules=(
            Rule(select={"hetero": True}, representation="ball-and-stick"),))
        return render(gl_ctx, scene, the_style)[0].astype(int).sum(axis=2)

    shaded = (shot(False) - shot(True)) > 40
    assert shaded.sum() > 100
    assert ((shot(False, "hidden") - shot(True, "hidden")) > 40).sum() < shaded.sum() / 10


def test_a_rules_shader_draws_its_residues_cartoon(gl_ctx):
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    base = style("default", mode="cartoon")
    from molstyle.style.model import ShaderInstance
    ruled = dataclasses.replace(base, shaders={**base.shaders, "ink": ShaderInstance("ink", "toon", {})},
                                rules=(Rule(select={"residue_number": [[1, 20]]}, atom="ink"),))
    renderer = Renderer(gl_ctx, crambin, ruled, size=(64, 48))
    try:
        groups = {g.shader.instance: g for g in renderer._drawables.cartoon.groups}
        assert set(groups) == {"obj", "ink"} and groups["ink"].shader.shader.name == "toon"
    finally:
        renderer.release()


@pytest.mark.parametrize("geometry", ["mesh", "impostor"])
def test_the_cartoon_is_the_same_with_either_atom_back_end(gl_ctx, geometry):
    """The cartoon draws before the atoms in both back-ends; hemes in front of it show."""
    hemoglobin = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb")
    the_style = load_style("default")
    only_cartoon = dataclasses.replace(the_style, rules=the_style.rules + (
        Rule(select={"ligand": True}, representation="hidden"),))
    images = []
    for chosen in (only_cartoon, the_style):
        renderer = Renderer(gl_ctx, hemoglobin, chosen, size=(160, 120), geometry=geometry)
        try:
            images.append(renderer.render_image())
        finally:
            renderer.release()
    reference = render(gl_ctx, hemoglobin, only_cartoon, size=(160, 120))[0]
    assert np.array_equal(images[0], reference)
    hemes = np.any(images[1] != images[0], axis=2)
    assert 20 < hemes.sum() < 0.2 * foreground(images[0]).sum()
