"""edgePost at a wide stride (issue 13, point 5): one line per silhouette, no
hooks or hatching inside atoms, unbroken junctions; measured against the exact
projected geometry (tests/shading/edge_geometry.py), not against the G-buffer
the pass reads.

Strides of 3 to 5 pixels on a 512x384 image (sample_distance 6 to 10: the
property counts pixels of a 768-pixel-high image), as 3 to 5 at 1024x768.
Before the seed-and-spread passes (molstyle/render/effects/edge.py) a Sobel
window sampled a stride apart read the steps it did not straddle: a bond about
two strides wide got two or three lines on each side, or a line lifted off it
with background between.
"""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import light, molecule, style
from tests.shading.edge_geometry import Visible

SIZE = (512, 384)
EDGE = (255, 0, 255)
FRONT = (light((0.0, 0.0, 10.0)),)


def drawn(gl_ctx, mol, stride, angles=(0, 0, 0), post=None, **representation):
    """(ink mask, exact geometry) of `mol` with edgePost at `stride` pixels (and `post`'s
    other properties)."""
    post = [("edgePost", {"edge_color": EDGE, "fade_below": 0.0, "sample_distance": 2 * stride,
                          **(post or {})})]
    renderer = Renderer(gl_ctx, mol, style("default", post=post, lights=FRONT, **representation), size=SIZE)
    renderer.set_view(View(rotation=rotation_matrix(*angles)))
    image = renderer.render_image()
    visible = Visible(renderer)
    renderer.release()
    return np.all(image == np.array(EDGE, np.uint8), axis=-1), visible


def runs(line):
    """(first, last) index of each run of True."""
    steps = np.diff(np.concatenate([[0], line.astype(int), [0]]))
    return list(zip(np.flatnonzero(steps == 1), np.flatnonzero(steps == -1) - 1))


# half the bond's length in ångström: the fitted view draws the bond 12, 10 and 6
# pixels wide; before, two or three lines each side at strides (5, 4 and 5, 3)
@pytest.mark.parametrize("half", [5.0, 6.0, 10.0])
@pytest.mark.parametrize("stride", [3, 4, 5])
def test_one_line_on_each_side_of_a_bond_touching_it(gl_ctx, stride, half):
    ink, visible = drawn(gl_ctx, molecule(["C", "C"], [(-half, 0, 0), (half, 0, 0)], [(0, 1)]), stride)
    bond = visible.ids == visible.atoms      # the one cylinder
    columns = np.flatnonzero(bond.any(axis=0))
    wrong = []
    for column in columns[len(columns) // 4: 3 * len(columns) // 4]:   # away from the atoms
        rows = np.flatnonzero(bond[:, column])
        top, bottom = rows.min(), rows.max()
        window = slice(top - 6 * stride, bottom + 6 * stride + 1)
        found = [(a + window.start, b + window.start) for a, b in runs(ink[window, column])]
        # exactly one run per silhouette crossing, each on the pixel beside the bond
        if not (len(found) == 2 and found[0][0] <= top - 1 <= found[0][1]
                and found[1][0] <= bottom + 1 <= found[1][1]):
            wrong.append((int(column), found))
    assert not wrong, f"{len(wrong)} columns across the bond ({bottom - top + 1} px) wrong, e.g. {wrong[0]}"


def hydrogen_on_carbon(tilt, toward):
    """A methyl-like C-H, the hydrogen turned `tilt` degrees out of the screen plane
    toward the viewer (toward=1) or away, and a second carbon on the other side."""
    t = np.radians(tilt)
    return molecule(["C", "H", "C"], [(0, 0, 0), (1.09 * np.cos(t), 0.3, toward * 1.09 * np.sin(t)),
                                      (-1.5, 0, 0)], [(0, 1), (0, 2)])


def ink_inside_atoms(ink, visible, stride):
    # lines reach 2 strides beyond where they belong (a silhouette's far side)
    inside = visible.atom_interiors(2 * stride + 2)
    assert inside.sum() > 1000
    return int((ink & inside).sum())


# space-filling: the Sobel window inked 12 to 163 pixels inside these atoms at stride 3,
# 88 to 409 at 4, 208 to 880 at 5 (hooks where the hydrogen's outline meets its
# carbon's, arcs and hatching along their intersection)
@pytest.mark.parametrize("tilt, toward", [(20, 1), (70, 1), (20, -1), (70, -1)])
@pytest.mark.parametrize("stride", [3, 4, 5])
def test_no_ink_inside_atoms_where_a_hydrogen_meets_its_carbon(gl_ctx, stride, tilt, toward):
    ink, visible = drawn(gl_ctx, hydrogen_on_carbon(tilt, toward), stride, mode="spacefill")
    assert ink_inside_atoms(ink, visible, stride) == 0


# caffeine space-filling, turned 60 degrees: 525, 1026 and 1706 pixels inside atoms at
# strides 3, 4 and 5 before
@pytest.mark.parametrize("stride", [3, 4, 5])
def test_no_ink_inside_caffeines_atoms(gl_ctx, stride):
    caffeine = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    ink, visible = drawn(gl_ctx, caffeine, stride, (60, 0, 0), mode="spacefill")
    assert ink_inside_atoms(ink, visible, stride) == 0


# the Sobel window left junction pixels bare: anthracene turned 60 degrees 0.5 % at
# stride 4 and 1.1 % at 5, caffeine turned 70 degrees about y 0.3 % at 5
@pytest.mark.parametrize("name, angles", [("anthracene.xyz", (60, 0, 0)), ("caffeine.xyz", (0, 70, 0))])
@pytest.mark.parametrize("stride", [3, 4, 5])
def test_every_junction_of_atom_and_bond_is_inked(gl_ctx, stride, name, angles):
    ink, visible = drawn(gl_ctx, read_molecule(BUNDLED_MOLECULES / name), stride, angles)
    junctions = visible.junctions()
    missed = int((junctions & ~ink).sum())
    assert junctions.sum() > 100 and missed == 0, f"{missed} of {int(junctions.sum())} junction pixels not inked"


@pytest.mark.parametrize("stride", [3, 4, 5])
def test_an_atom_just_in_front_of_another_is_outlined_over_it(gl_ctx, stride):
    """Nearer by less than depth_threshold, but with the normal jumping: one object
    over another, so a silhouette, one line on the pixel beside it. (Kept from the
    Sobel pass, which drew it too: this guards the rule, tests/mutants.py.)"""
    pair = molecule(["C", "C"], [(-0.6, 0.0, 0.0), (0.6, 0.0, 3.5)])   # apart: no intersection
    _, visible = drawn(gl_ctx, pair, stride, mode="spacefill")
    row = visible.ids.shape[0] // 2
    ids, depth = visible.ids[row], visible.depth[row]
    crossing = int(np.flatnonzero((ids[:-1] == 0) & (ids[1:] == 1))[0])   # back atom | front atom
    rise = (depth[crossing] - depth[crossing + 1]) / depth[crossing + 1]
    # twice the step: only the normal jump over a quarter of the threshold's step makes it a line
    post = {"depth_threshold": float(2 * rise)}
    ink, _ = drawn(gl_ctx, pair, stride, post=post, mode="spacefill")
    window = ink[row, crossing - 4 * stride: crossing + 4 * stride]
    found = runs(window)
    assert len(found) == 1 and found[0][0] <= 4 * stride <= found[0][1] + 1, found
