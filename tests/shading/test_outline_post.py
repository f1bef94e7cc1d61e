"""`outlinePost`: lines where the object ID changes; the ID target only when needed."""
import numpy as np

from molstyle.render.renderer import Renderer
from tests.scenes import foreground, molecule, style
from tests.shading.probe import FRONT_LIGHT, SPACEFILL, luminance, render, stylesheet

# two overlapping atoms, the right one nearer; and a third apart from them
PAIR = molecule(["C", "C", "C"], [(-1.0, 0.0, 0.0), (1.0, 0.0, 0.5), (0.0, 3.5, 0.0)])
FLAT_WHITE = {"ambient": 1.0, "specular": 0.0}
# the rules' selection: the third atom is drawn by another instance
SPLIT = [{"select": {"index": [2]}, "atom": "other"}]
OTHER = [{"name": "other", "shader": "default", "properties": FLAT_WHITE}]


def outlined(gl_ctx, rules=None, **properties):
    doc = stylesheet("default", FLAT_WHITE, post=[("outlinePost", properties)], lights=FRONT_LIGHT,
                     representation={**SPACEFILL, "element_colors": {"C": [255, 255, 255]}},
                     rules=rules)
    return render(gl_ctx, PAIR, doc, extra_shaders=OTHER if rules else ())


def ink(image, threshold=128):
    return luminance(image) < threshold


def seam(image):
    """Where the two touching atoms meet (the pair lies in the lower half)."""
    return image[80:110, 50:68]


def test_lines_between_atoms_and_around_the_molecule(gl_ctx):
    image = outlined(gl_ctx)
    assert ink(seam(image)).any()                       # between the two atoms
    assert ink(image).sum() > 200                       # and around them


def test_line_lies_on_the_farther_atom(gl_ctx):
    image = outlined(gl_ctx, width=3.0)
    columns = np.nonzero(ink(image[95]))[0]
    seam_columns = columns[(columns > 40) & (columns < 90)]
    assert len(seam_columns)
    # the right atom is nearer: the seam's ink is left of where the IDs change
    ids_change = int(np.median(seam_columns))
    assert image[95, ids_change + 3].min() > 200        # the nearer atom keeps its white


def test_line_color(gl_ctx):
    red = outlined(gl_ctx, line_color=[255, 0, 0])
    drawn = ~foreground(red) == False  # noqa: E712  (everything not white)
    pixels = red[drawn & (red[..., 1] < 100)].astype(int)
    assert len(pixels) > 100 and (pixels[:, 0] > 200).all()


def test_width(gl_ctx):
    assert ink(outlined(gl_ctx, width=4.0)).sum() > 2 * ink(outlined(gl_ctx, width=1.0)).sum()


def test_level_selection_outlines_only_between_selections(gl_ctx):
    by_atom = outlined(gl_ctx, rules=SPLIT, level="atom")
    by_selection = outlined(gl_ctx, rules=SPLIT, level="selection")
    assert ink(seam(by_atom)).any()
    assert not ink(seam(by_selection)).any()            # same instance: no seam
    assert ink(by_selection).sum() > 100                # silhouettes stay


def test_background_false_drops_the_silhouettes(gl_ctx):
    with_silhouettes = outlined(gl_ctx, background=True)
    without = outlined(gl_ctx, background=False)
    assert ink(without).sum() < 0.5 * ink(with_silhouettes).sum()
    assert ink(seam(without)).any()


def test_id_target_only_when_an_effect_needs_it(gl_ctx):
    plain = Renderer(gl_ctx, PAIR, style("default"), size=(64, 64))
    plain.render_image()
    assert plain.gbuffer.id is None
    lined = Renderer(gl_ctx, PAIR, style("default", post=[("outlinePost", {})]), size=(64, 64))
    lined.render_image()
    assert lined.gbuffer.id is not None
    lined.set_style(style("default"))                   # the effect goes: so does the target
    lined.render_image()
    assert lined.gbuffer.id is None
    plain.release()
    lined.release()


def test_half_bond_shares_its_atoms_id(gl_ctx):
    # ball-and-stick: no line where a bond enters its atom, one at the bond's middle
    mol = molecule(["C", "C"], [(-1.2, 0.0, 0.0), (1.2, 0.0, 0.0)], [(0, 1)])
    doc = stylesheet("default", FLAT_WHITE, post=[("outlinePost", {"background": False})],
                     lights=FRONT_LIGHT,
                     representation={"atom_radius": "covalent", "atom_scale": 1.0, "bond_radius": 0.3,
                                     "element_colors": {"C": [255, 255, 255]}})
    image = render(gl_ctx, mol, doc)
    row = ink(image[64])
    assert row[60:68].any()                             # the middle of the bond
    assert not row[:56].any() and not row[72:].any()    # atoms and their half-bonds: one object each


def test_mesh_geometry_writes_the_same_ids(gl_ctx):
    # both geometry back-ends carry the atom's key to the ID target
    images = []
    for geometry in ("impostor", "mesh"):
        doc = stylesheet("default", FLAT_WHITE, post=[("outlinePost", {})], lights=FRONT_LIGHT,
                         representation={**SPACEFILL, "geometry": geometry,
                                         "element_colors": {"C": [255, 255, 255]}})
        images.append(render(gl_ctx, PAIR, doc))
    impostor, mesh = images
    assert ink(seam(mesh)).any()
    assert (ink(impostor) != ink(mesh)).mean() < 0.02   # the mesh's silhouette is faceted, a little
