"""`edgePost`: Sobel lines on silhouettes and creases, none inside smooth surfaces."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from molstyle.render.effects.edge import stride_pixels
from tests.scenes import foreground, light, molecule, style

SIZE = (256, 192)
EDGE = (255, 0, 255)
FRONT = (light((0.0, 0.0, 10.0)),)
# two atoms side by side, bonded: silhouettes against the background and creases
# where the bond enters each atom
PAIR = molecule(["C", "C"], [(-1.3, 0.0, 0.0), (1.3, 0.0, 0.0)], [(0, 1)])


@pytest.fixture
def render(gl_ctx):
    def draw(mol, sample_distance=1, pixel_ratio=1.0, post=True):
        # sample_distance in pixels of this image: the property counts pixels of a
        # 768-pixel-high one; no fading with the atoms' size (tested apart)
        scale = int(round(768 / SIZE[1]))
        effects = [("edgePost", {"sample_distance": sample_distance * scale, "edge_color": EDGE,
                                 "fade_below": 0.0})] if post else []
        size = (int(SIZE[0] * pixel_ratio), int(SIZE[1] * pixel_ratio))
        renderer = Renderer(gl_ctx, mol, style("default", post=effects, lights=FRONT),
                            size=size, pixel_ratio=pixel_ratio)
        image = renderer.render_image()
        renderer.release()
        assert foreground(image).any(), "nothing drawn"
        return image
    return draw


def is_edge(pixels):
    return np.all(pixels == np.array(EDGE, np.uint8), axis=-1)


def atom_discs(plain):
    """Columns where the atoms' rows start and end along the middle row, from a plain render."""
    row = foreground(plain[plain.shape[0] // 2][None])[0]
    return np.flatnonzero(row)


def test_edges_on_silhouette_and_at_creases_none_inside(render):
    plain = render(PAIR, post=False)
    image = render(PAIR)
    edge = is_edge(image)
    h, w = edge.shape
    covered = foreground(plain)
    # silhouette against the background: every outermost pixel of the molecule
    ys, xs = np.nonzero(covered)
    left, right, top = xs.min(), xs.max(), ys.min()
    assert edge[h // 2, left] and edge[h // 2, right] and edge[top, xs[ys == top][0]]
    # interior of each sphere (upper half, away from the bond): no edges
    middle = h // 2
    columns = np.flatnonzero(covered[middle])
    # the atoms' centres sit a quarter of the molecule's span in from each end
    span = columns.max() - columns.min()
    for centre in (columns.min() + span // 6, columns.max() - span // 6):
        patch = edge[middle - 12: middle - 4, centre - 4: centre + 4]
        assert covered[middle - 12: middle - 4, centre - 4: centre + 4].all()
        assert not patch.any(), "edge pixels inside a sphere"
    # creases: where the bond leaves an atom, the bond's upper border shows edge
    # pixels between the atoms' silhouettes, at the atom end of the bond
    bond_rows = np.flatnonzero(covered[:, w // 2])
    assert len(bond_rows) > 4, "the bond should cross the middle"
    bond_core = slice(bond_rows.min() + 3, bond_rows.max() - 2)
    crease_columns = np.flatnonzero(edge[bond_core, :].any(axis=0) &
                                    (np.abs(np.arange(w) - w // 2) < span // 3))
    assert len(crease_columns) >= 2, "no crease where the bond enters the atoms"
    # ... but not along the middle of the bond
    assert not edge[bond_core, w // 2 - 3: w // 2 + 3].any()


def test_silhouette_against_an_atom_behind(render):
    # an atom in front of another, overlapping it on screen: the front atom's
    # silhouette runs across the one behind, not only around the pair
    mol = molecule(["C", "C"], [(-0.3, 0.0, 0.0), (0.3, 0.0, 1.5)])
    plain = render(mol, post=False)
    image = render(mol)
    h, w = image.shape[:2]
    row = is_edge(image[h // 2])
    runs = np.count_nonzero(np.diff(np.concatenate([[0], row.astype(int), [0]])) == 1)
    assert runs == 3, f"edge runs along the middle row: {np.flatnonzero(row)}"
    # the middle run lies on the molecule, between the outer silhouettes
    columns = np.flatnonzero(foreground(plain[h // 2][None])[0])
    middle_run = np.flatnonzero(row[columns.min() + 4: columns.max() - 4])
    assert len(middle_run) > 0


def test_wider_sample_distance_gives_more_edge_pixels(render):
    counts = [int(is_edge(render(PAIR, d)).sum()) for d in (1, 3, 5)]
    assert 0 < counts[0] < counts[1] < counts[2]


def test_sample_distance_scales_with_the_image(render):
    # in pixels of a 768-pixel-high image: twice the height, twice the stride
    assert stride_pixels(3, 1536) == 6 and stride_pixels(1, 384) == 1
    small, large = is_edge(render(PAIR, 1)), is_edge(render(PAIR, 1, pixel_ratio=3.0))
    assert 6.0 <= large.sum() / small.sum() <= 12.0, (large.sum(), small.sum())


def test_small_atoms_keep_their_colour_inside(render):
    # atoms a few pixels wide: their normals turn fast, but steadily; only the
    # silhouette is an edge, the centre keeps the atom's colour
    mol = molecule(["C", "C"], [(-7.0, 0.0, 0.0), (7.0, 0.0, 0.0)])
    plain = render(mol, post=False)
    image = render(mol)
    h, w = image.shape[:2]
    columns = np.flatnonzero(foreground(plain[h // 2][None])[0])
    runs = np.split(columns, np.flatnonzero(np.diff(columns) > 1) + 1)
    assert len(runs) == 2 and all(6 <= len(run) <= 14 for run in runs), [len(r) for r in runs]
    for run in runs:
        centre = run[len(run) // 2]
        assert not is_edge(image[h // 2, centre])
        assert is_edge(image[h // 2, run[0]]) and is_edge(image[h // 2, run[-1]])


def test_a_protein_seen_whole_stays_a_picture_not_a_sheet_of_ink(gl_ctx):
    """4HHB at thumbnail size: atoms 1-2 px in radius. Their creases and inner rims
    would be all ink; they keep their colour and the ink stays between them."""
    from molstyle.molecule import read_molecule
    from molstyle.render.headless import render_array
    from molstyle.style.loader import load_style
    from tests.conftest import BUNDLED_MOLECULES
    import dataclasses
    molecule, education = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb"), load_style("education")

    def ink(style):
        image = render_array(molecule, style, size=(320, 240), ctx=gl_ctx)
        pixels = image[foreground(image)].astype(int)
        return (pixels.max(axis=1) < 40).mean()
    # 68 % when this bound was set; plain Sobel: 100 %; fade_below (issue #13) now
    # drops the lines of atoms this small, so the picture keeps its colours
    assert ink(education) < 0.72, f"{ink(education):.0%} of the protein is ink"
    # the Sobel still finds lines at this size: with the fade off they are drawn
    edge = education.shaders["edge"]
    unfaded = dataclasses.replace(education, shaders={**education.shaders, "edge": dataclasses.replace(
        edge, properties={**edge.properties, "fade_below": 0.0})})
    assert ink(unfaded) > 0.4, f"{ink(unfaded):.0%} of the protein is ink with full lines"
