"""One impostor quad per bond (instances.BondInstances): a bond whose halves one shader
instance draws is one row, and its fragments take the colour and the object ID of
the atom at their half; a bond between two instances stays two halves. Every pass
that draws bonds draws the rows: scene, shadow map, hull, culling."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from molstyle.style.model import Rule
from molstyle.style.rules import freeze
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground, light, molecule, style

SIZE = (256, 192)
DARK = (30, 30, 30)
# a long bond along x, two atoms of one radius: the bond's midpoint is the origin
LINE = molecule(["C", "C"], [[-3, 0, 0], [3, 0, 0]], bonds=[(0, 1)])
RED_RIGHT = (Rule(select=freeze({"index": [1]}), color=(255, 0, 0)),)
FRONT = View(center=(0.0, 0.0, 0.0))


def renderer_for(gl_ctx, mol, sty, size=SIZE, **options):
    renderer = Renderer(gl_ctx, mol, sty, size=size, **options)
    renderer.set_view(FRONT)
    return renderer


def quads(renderer):
    """Instances the scene draws: atoms and bond rows (impostors: one quad each)."""
    return sum(group.count for group in renderer._drawables.groups)


def bond_rows(renderer):
    return [group for group in renderer._drawables.groups if group.connector]


def image_column(renderer, point):
    """The pixel column of a world point at the current view."""
    camera = renderer.camera()
    clip = np.asarray(camera.projection) @ np.asarray(camera.view) @ np.r_[point, 1.0]
    return (clip[0] / clip[3] + 1.0) * 0.5 * renderer.gbuffer.size[0] - 0.5


def read_ids(renderer):
    width, height = renderer.gbuffer.size
    return np.frombuffer(renderer.gbuffer.id.read(), np.uint8).reshape(height, width, 4)[::-1].astype(int)


def line_style(**options):
    return dataclasses.replace(style(lights=[light((0, 0, 10))], atom_scale=0.15, bgcolor=DARK, **options),
                               rules=RED_RIGHT)


# -- counts -------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["caffeine.xyz", "c60.xyz"])
def test_a_one_instance_molecule_draws_a_quad_per_atom_and_per_bond(gl_ctx, name):
    mol = read_molecule(BUNDLED_MOLECULES / name)
    renderer = renderer_for(gl_ctx, mol, dataclasses.replace(load_style("default"), rules=()), geometry="impostor")
    try:
        assert mol.n_bonds > 0
        assert quads(renderer) == mol.n_atoms + mol.n_bonds      # was n_atoms + 2 * n_bonds
        assert [g.count for g in bond_rows(renderer)] == [mol.n_bonds]
        # every row a whole bond, atom to atom
        rows = bond_rows(renderer)[0].data
        assert np.allclose(rows[:, 7], 0.5)
        assert np.allclose(np.linalg.norm(rows[:, 3:6] - rows[:, 0:3], axis=1),
                           np.linalg.norm(mol.positions(0)[mol.bonds[:, 1]] - mol.positions(0)[mol.bonds[:, 0]],
                                          axis=1), atol=1e-5)
    finally:
        renderer.release()


def test_the_mesh_still_draws_two_half_cylinders_a_bond(gl_ctx):
    mol = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    renderer = renderer_for(gl_ctx, mol, dataclasses.replace(load_style("default"), rules=()), geometry="mesh")
    try:
        rows = bond_rows(renderer)[0].data
        assert len(rows) == 2 * mol.n_bonds and np.allclose(rows[:, 7], 1.0)   # halves, one colour each
        assert np.allclose(np.linalg.norm(rows[:, 3:6] - rows[:, 0:3], axis=1) * 2,
                           np.tile(np.linalg.norm(mol.positions(0)[mol.bonds[:, 1]]
                                                  - mol.positions(0)[mol.bonds[:, 0]], axis=1), 2), atol=1e-5)
    finally:
        renderer.release()


# -- colours and object IDs on both sides of the midpoint ---------------------------------

@pytest.mark.parametrize("prepass", [False, True])   # one pass; depth pre-pass, then depth-tested shading
def test_each_half_of_one_quad_takes_its_atoms_colour_up_to_the_midpoint(gl_ctx, prepass):
    renderer = renderer_for(gl_ctx, LINE, line_style(), geometry="impostor")
    renderer._drawables.use_prepass = prepass
    try:
        assert quads(renderer) == 3, "two atoms and one bond quad"
        image = renderer.render_image().astype(int)
        middle = image_column(renderer, (0.0, 0.0, 0.0))
        row = image[SIZE[1] // 2]
        cols = np.nonzero(foreground(image.astype(np.uint8), DARK)[SIZE[1] // 2])[0]
        assert cols.max() - cols.min() > SIZE[0] // 2, "the bond spans the image"
        red = (row[:, 0] > row[:, 1] + 60)
        grey = (np.ptp(row, axis=1) < 12) & (row[:, 0] > 60)
        left, right = int(np.floor(middle)), int(np.ceil(middle))
        # grey from the left atom up to the midpoint, red from it to the right atom
        assert grey[cols.min() + 12:left - 1].all() and not red[cols.min() + 12:left - 1].any()
        assert red[right + 2:cols.max() - 12].all()
        assert red[right + 1] and grey[left - 1], f"the colours change at the midpoint ({middle:.1f})"
    finally:
        renderer.release()


@pytest.mark.parametrize("prepass", [False, True])
def test_each_half_of_one_quad_carries_its_atoms_object_id(gl_ctx, prepass):
    lined = line_style(post=(("outlinePost", {"width": 1.0}),))
    renderer = renderer_for(gl_ctx, LINE, lined, geometry="impostor")
    renderer._drawables.use_prepass = prepass
    try:
        assert quads(renderer) == 3
        renderer.render_image()
        ids = read_ids(renderer)[SIZE[1] // 2]
        left_atom = int(round(image_column(renderer, (-3.0, 0.0, 0.0))))
        right_atom = int(round(image_column(renderer, (3.0, 0.0, 0.0))))
        middle = image_column(renderer, (0.0, 0.0, 0.0))
        left_bond, right_bond = ids[int(np.floor(middle)) - 2], ids[int(np.ceil(middle)) + 2]
        assert ids[left_atom, 3] != 0 and ids[right_atom, 3] != 0
        assert (left_bond == ids[left_atom]).all(), "the left half is the left atom's object"
        assert (right_bond == ids[right_atom]).all(), "the right half is the right atom's object"
        assert (ids[left_atom, :3] != ids[right_atom, :3]).any()
        # the ID changes once along the bond, at the midpoint
        span = ids[left_atom:right_atom + 1, :3]
        changes = np.flatnonzero((span[1:] != span[:-1]).any(axis=1)) + left_atom + 0.5
        assert len(changes) == 1 and abs(changes[0] - middle) <= 1.0, (changes, middle)
    finally:
        renderer.release()


# -- a bond between two shader instances --------------------------------------------------

def test_a_bond_between_two_instances_keeps_its_halves_and_one_within_is_one_row(gl_ctx):
    # C0 - O1 - O2 on a line; the oxygens are instance "b": C0-O1 two halves, O1-O2 one row
    mol = molecule(["C", "O", "O"], [[-4, 0, 0], [0, 0, 0], [4, 0, 0]], bonds=[(0, 1), (1, 2)])
    sty = style(lights=[light((0, 0, 10))], atom_scale=0.15, bgcolor=DARK,
                post=(("outlinePost", {"width": 1.0}),))
    rules = (Rule(select=freeze({"element": ["O"]}), atom="b", connector="b", color=(255, 0, 0)),
             Rule(select=freeze({"index": [2]}), color=(0, 0, 255)))
    sty = dataclasses.replace(sty, shaders={**sty.shaders, "b": dataclasses.replace(sty.shaders["obj"], name="b")},
                              rules=rules)
    renderer = renderer_for(gl_ctx, mol, sty, geometry="impostor")
    try:
        groups = {g.shader.instance: g for g in bond_rows(renderer)}
        assert {name: g.count for name, g in groups.items()} == {"obj": 1, "b": 2}
        assert np.allclose(groups["obj"].data[:, 7], 1.0)                 # C's half alone
        assert sorted(groups["b"].data[:, 7]) == [0.5, 1.0]               # O1-O2 whole, O1's half
        image = renderer.render_image().astype(int)
        ids = read_ids(renderer)[SIZE[1] // 2]
        row = image[SIZE[1] // 2]
        column = {x: image_column(renderer, (x, 0.0, 0.0)) for x in (-4, -2, 0, 2, 4)}
        grey, red, blue = (np.ptp(row, axis=1) < 12) & (row[:, 0] > 60), row[:, 0] > row[:, 1] + 60, \
            row[:, 2] > row[:, 0] + 60
        for a, b, colour in ((-4, -2, grey), (-2, 0, red), (0, 2, red), (2, 4, blue)):
            inner = slice(int(np.ceil(column[a])) + 8 if a == -4 else int(np.ceil(column[a])) + 2,
                          int(np.floor(column[b])) - (8 if b == 0 else 2))
            assert colour[inner].all(), (a, b)
        atoms = {x: ids[int(round(column[x]))] for x in (-4, 0, 4)}
        for x, atom in ((-3, -4), (-1, 0), (1, 0), (3, 4)):
            assert (ids[int(round(image_column(renderer, (x, 0.0, 0.0))))] == atoms[atom]).all(), x
        assert atoms[0][3] != atoms[-4][3], "two instances, two ID groups"
    finally:
        renderer.release()


# -- culling, shadows and the hull draw the rows --------------------------------------------

def test_culling_keeps_a_bond_whose_atoms_are_off_screen(gl_ctx):
    sty = line_style()
    pair = [renderer_for(gl_ctx, LINE, sty, geometry="impostor", culling=on) for on in (True, False)]
    try:
        images = []
        for renderer in pair:
            renderer.set_view(View(center=(0.0, 0.0, 0.0), zoom=6.0))   # the middle of the bond only
            images.append(renderer.render_image())
        assert foreground(images[1], DARK).mean() > 0.05
        assert np.array_equal(images[0], images[1])
        assert pair[0]._culling.drawn() == (3, 1), "both atoms culled, the one bond quad kept"
    finally:
        for renderer in pair:
            renderer.release()


def test_a_bond_casts_its_whole_shadow_from_one_row(gl_ctx):
    # a bond in front of a big atom, lit from above and in front: its shadow crosses
    # the atom below it as one unbroken band, the same on both sides of the midpoint
    mol = molecule(["C", "C", "Xe"], [[-2.5, 0, 1.5], [2.5, 0, 1.5], [0, 0, -2.0]], bonds=[(0, 1)])
    rules = (Rule(select=freeze({"index": [2]}), radius_scale=5.0),)

    def lit(shadow):
        sty = style(lights=[light((0, 3, 10), shadow=shadow, strength=1.0)], atom_scale=0.25, bond_radius=0.25)
        return renderer_for(gl_ctx, mol, dataclasses.replace(sty, rules=rules), geometry="impostor")

    renderer, unlit = lit("hard"), lit("none")
    try:
        assert [g.count for g in bond_rows(renderer)] == [1]
        shadowed, plain = renderer.render_image().astype(int), unlit.render_image().astype(int)
        darker = (plain - shadowed).sum(axis=2) > 60
        columns = range(int(image_column(renderer, (-1.5, 0, 0))), int(image_column(renderer, (1.5, 0, 0))) + 1)
        heights = [int(darker[SIZE[1] // 2:, column].sum()) for column in columns]
        assert min(heights) >= 4, f"the band is broken: {heights}"
        # smooth over the sphere, and the same on both sides of the midpoint
        assert np.abs(np.diff(heights)).max() <= 1, heights
        assert np.abs(np.array(heights) - heights[::-1]).max() <= 1, heights
        assert not darker[:SIZE[1] // 2 - 8].any(), "nothing above the bond is shadowed"
    finally:
        renderer.release()
        unlit.release()


def test_the_hull_outlines_the_scenes_own_bond_rows(gl_ctx):
    mol = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    renderer = renderer_for(gl_ctx, mol, load_style("education-hull"), geometry="impostor")
    try:
        renderer.render_image()
        bonds = [g for g in renderer.hull.groups if g.source.connector]
        assert [g.count for g in bonds] == [mol.n_bonds]
        assert bonds[0].buffer is None, "no second copy of the bond rows"
    finally:
        renderer.release()
