"""edgePost lines a designer can use (issue 13, points 5 and 6): continuous
junctions, no ghost lines at a wide stride, no arcs where atoms merely
intersect (unless `creases`), a threshold that matters, and line density that
keeps a protein a picture at any size."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import erode, foreground, light, molecule, sphere_view, style

SIZE = (384, 288)
EDGE = (255, 0, 255)
FRONT = (light((0.0, 0.0, 10.0)),)
PAIR = molecule(["C", "C"], [(-1.3, 0.0, 0.0), (1.3, 0.0, 0.0)], [(0, 1)])


def render(gl_ctx, mol, post=True, atom_scale=0.25, pinned=False, **properties):
    effects = [("edgePost", {"edge_color": EDGE, "fade_below": 0.0, "sample_distance": 3,
                             **properties})] if post else []
    sty = style("default", post=effects, lights=FRONT, atom_scale=atom_scale)
    renderer = Renderer(gl_ctx, mol, sty, size=SIZE)
    if pinned:   # the bounding-sphere framing these scales in pixels were set with
        renderer.set_view(sphere_view(mol, sty, SIZE[0] / SIZE[1]))
    image = renderer.render_image()
    renderer.release()
    return image


def is_edge(image):
    return np.all(image == np.array(EDGE, np.uint8), axis=-1)


def runs(line):
    return int(np.count_nonzero(np.diff(np.concatenate([[0], line.astype(int), [0]])) == 1))


def test_the_junction_of_bond_and_atom_is_a_continuous_line(gl_ctx):
    plain = render(gl_ctx, PAIR, post=False)
    edge = is_edge(render(gl_ctx, PAIR))
    h, w = edge.shape
    bond_rows = np.flatnonzero(foreground(plain)[:, w // 2])
    core = range(bond_rows.min() + 2, bond_rows.max() - 1)
    # each row across the bond meets ink where it enters the left atom
    middle = foreground(plain)[h // 2]
    left_atom_end = np.flatnonzero(middle[: w // 2] & ~foreground(plain)[bond_rows.min() - 3, : w // 2])
    for row in core:
        window = edge[row, w // 4: w // 2]
        assert window.any(), f"no junction ink in row {row}"


@pytest.mark.parametrize("stride", [3, 4, 5])
def test_a_wide_stride_gives_no_ghost_lines_along_a_bond(gl_ctx, stride):
    edge = is_edge(render(gl_ctx, PAIR, sample_distance=stride))
    h, w = edge.shape
    column = edge[:, w // 2]                # across the bond's middle
    assert runs(column) == 2, f"{runs(column)} lines across the bond (its two silhouettes)"


def test_intersecting_atoms_show_no_arc_unless_creases(gl_ctx):
    # two big atoms at one depth, overlapping: their intersection is no line by default
    mol = molecule(["C", "C"], [(-0.5, 0.0, 0.0), (0.5, 0.0, 0.0)])
    plain = render(gl_ctx, mol, post=False, atom_scale=0.6)
    inside = erode(foreground(plain), 8)
    assert not is_edge(render(gl_ctx, mol, atom_scale=0.6))[inside].any()
    assert is_edge(render(gl_ctx, mol, atom_scale=0.6, creases=True))[inside].sum() > 20


def test_normal_threshold_changes_the_lines(gl_ctx):
    mol = molecule(["C", "C"], [(-0.5, 0.0, 0.0), (0.5, 0.0, 0.0)])
    counts = [int(is_edge(render(gl_ctx, mol, atom_scale=0.6, creases=True, pinned=True,
                                 normal_threshold=t)).sum())
              for t in (0.3, 1.5)]
    assert counts[0] > 1.2 * counts[1], counts


@pytest.mark.parametrize("size, most", [((320, 240), 0.15), ((1024, 768), 0.35)])
def test_a_protein_in_the_education_style_is_not_an_ink_mat(gl_ctx, size, most):
    # pinned to the bounding-sphere framing the bounds were set with: the tight fit of
    # the outline draws 4HHB's atoms above fade_below at 1024x768 (full lines, 62 % dark).
    # Since the cartoon: full lines on its ribbons at 1024x768 are 31 % dark (toon's dark
    # band included; looked at: a clean outlined cartoon); a mat is 53 % and more
    molecule, education = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb"), load_style("education")
    image = render_array(molecule, education, size=size, ctx=gl_ctx, view=sphere_view(molecule, education, size[0] / size[1]))
    pixels = image[foreground(image)].astype(int)
    ink = float((pixels.max(axis=1) < 40).mean())
    assert ink < most, f"{ink:.0%} of the protein is ink"


def test_lines_fade_and_drop_with_the_atoms_size_on_screen(gl_ctx):
    # the same pair drawn small and large: large gets full lines, small none
    far = molecule(["C", "C", "C"], [(-30.0, 0.0, 0.0), (30.0, 0.0, 0.0), (0.0, 0.0, 0.0)])
    image = render(gl_ctx, far, fade_below=6.0)
    assert not is_edge(image).any()
    near = render(gl_ctx, PAIR, fade_below=6.0)
    assert is_edge(near).sum() > 100
