"""Where the hull outline covers what lies behind (issue 13, point 8): a line of
the full width wherever an atom passes in front of another that is measurably
behind it, whatever their colours; none where two intersect at the same depth.

The hull stands on the plane `hull_gap` radii behind its atom's centre
(render/hull.py). Its back faces' own depth ran from the centre at the line's
outer edge to most of a radius behind it at the inner edge, so an atom a little
behind showed through the inner part: a thin line with a sliver of the atom
behind between it and the silhouette, the two same-coloured atoms read as one.
"""
import numpy as np
import pytest

from molstyle.render.hull import hull_uniforms
from molstyle.render.instances import atom_radii
from molstyle.render.renderer import Renderer
from tests.scenes import light, molecule, style

OUTLINE = (255, 0, 255)
SIZE = (320, 240)
HULL_SIZE = 0.2          # a line about a quarter of the atom's radius wide


def hull_style(**extra):
    return style("toon", {"hull_size": HULL_SIZE, "outline_color": OUTLINE, "outline_bias": -1.0,
                          "steps": 1, "ambient": 1.0, **extra},
                 lights=[light((0.0, 0.0, 10.0))], orthographic=True)


RADIUS = float(atom_radii(molecule(["C"], [(0.0, 0.0, 0.0)]), hull_style().representation)[0])


def two_carbons(gl_ctx, lateral, behind, geometry, **extra):
    """Carbon A at the origin, carbon B `lateral` radii to its right and `behind`
    radii farther from the viewer; the image and, from the camera, A's and B's
    centres in pixels, the radius and the line's width in pixels (orthographic:
    the silhouettes are exact circles)."""
    sty = hull_style(**extra)
    b = (lateral * RADIUS, 0.0, -behind * RADIUS)
    renderer = Renderer(gl_ctx, molecule(["C", "C"], [(0.0, 0.0, 0.0), b]), sty, size=SIZE,
                        geometry=geometry)
    image = renderer.render_image()
    camera = renderer.camera()
    renderer.release()

    def pixel(p):
        clip = camera.projection @ camera.view @ np.array([*p, 1.0])
        ndc = clip[:3] / clip[3]
        return np.array([(ndc[0] * 0.5 + 0.5) * SIZE[0], (0.5 - ndc[1] * 0.5) * SIZE[1]])

    a_px, b_px = pixel((0.0, 0.0, 0.0)), pixel(b)
    radius_px = float(np.linalg.norm(pixel((RADIUS, 0.0, 0.0)) - a_px))
    push = hull_uniforms(camera, HULL_SIZE, RADIUS)
    line_px = min(HULL_SIZE, push["u_hull_limit"]) * SIZE[1] / 2   # orthographic: w = 1
    return image, a_px, b_px, radius_px, line_px


def band_over_b(a_px, b_px, radius_px, line_px):
    """The pixels of A's line (1.5 px in from both of its edges) that lie over B's disc."""
    ys, xs = np.mgrid[0:SIZE[1], 0:SIZE[0]] + 0.5
    from_a = np.hypot(xs - a_px[0], ys - a_px[1])
    from_b = np.hypot(xs - b_px[0], ys - b_px[1])
    return (from_a > radius_px + 1.5) & (from_a < radius_px + line_px - 1.5) & (from_b < radius_px - 3)


def ink(image):
    return np.all(image == np.array(OUTLINE, np.uint8), axis=-1)


@pytest.mark.parametrize("geometry", ["impostor", "mesh"])
def test_line_whole_over_an_atom_behind_and_absent_where_atoms_meet_level(gl_ctx, geometry):
    # B 1.45 radii behind A: its surface under A's line lies about half a radius
    # behind A's centre. Old hull: the line's inner 60 % lay deeper than that.
    image, a_px, b_px, radius_px, line_px = two_carbons(gl_ctx, 1.4, 1.45, geometry)
    assert line_px > 10, line_px
    band = band_over_b(a_px, b_px, radius_px, line_px)
    assert band.sum() > 150, band.sum()
    # the atoms are drawn in their colour, not in ink (a black or ink-only image fails)
    ax, ay = a_px.astype(int)
    assert not ink(image[ay - 5: ay + 5, ax - 5: ax + 5]).any()
    far_side = (int(b_px[1]), int(b_px[0] + 0.6 * radius_px))
    assert not ink(image[far_side][None, None]).any() and image[far_side].max() > 40
    covered = ink(image)[band].mean()
    print(f"{geometry}: ink over B along A's silhouette {covered:.3f} of {band.sum()} px")
    assert covered >= 0.95, covered

    # the same two atoms side by side at one depth: they intersect, and no line
    # runs between them over B
    image, a_px, b_px, radius_px, line_px = two_carbons(gl_ctx, 1.5, 0.0, geometry)
    band = band_over_b(a_px, b_px, radius_px, line_px)
    assert band.sum() > 100
    assert ink(image)[band].mean() <= 0.02
    assert ink(image).sum() > 2000        # the outer outline is there


@pytest.mark.parametrize("geometry", ["impostor", "mesh"])
def test_hull_gap_sets_how_far_behind_an_atom_must_lie(gl_ctx, geometry):
    # under A's line, B's surface lies from about half a radius to 1.45 radii behind
    # A's centre: with hull_gap g the line covers exactly the pixels where it lies
    # more than g radii behind (B's exact surface, from the projected geometry)
    drawn = []
    for gap in (0.25, 0.6, 1.0):
        image, a_px, b_px, radius_px, line_px = two_carbons(gl_ctx, 1.4, 1.45, geometry, hull_gap=gap)
        band = band_over_b(a_px, b_px, radius_px, line_px)
        ys, xs = np.nonzero(band)
        across = np.hypot(xs + 0.5 - b_px[0], ys + 0.5 - b_px[1]) / radius_px   # from B's axis, radii
        behind = 1.45 - np.sqrt(np.clip(1.0 - across ** 2, 0.0, None))           # B's surface, radii
        expected = behind > gap
        agree = (ink(image)[band] == expected).mean()
        print(f"{geometry}: hull_gap {gap}: {expected.mean():.2f} of the band expected in ink, "
              f"{ink(image)[band].mean():.2f} drawn, agreement {agree:.3f}")
        assert agree >= 0.95, (gap, agree)
        drawn.append(ink(image)[band].mean())
    assert drawn[0] > 0.95 and drawn[0] > drawn[1] + 0.2 > drawn[2] + 0.4, drawn
