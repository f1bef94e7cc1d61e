"""The hull outline pass: a ring of `outline_color` around each silhouette."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SIZE = (200, 160)
OUTLINE = (0, 0, 255)
FRONT = (light((0.0, 0.0, 10.0)),)
SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
BOND = molecule(["C", "C"], [(-1.5, 0.0, 0.0), (1.5, 0.0, 0.0)], [(0, 1)])


@pytest.fixture
def render(gl_ctx):
    def draw(mol, hull_size, orthographic=False):
        properties = {"hull_size": hull_size, "outline_color": OUTLINE, "outline_bias": -1.0}
        renderer = Renderer(gl_ctx, mol, style("toon", properties, lights=FRONT,
                                               orthographic=orthographic), size=SIZE)
        image = renderer.render_image()
        renderer.release()
        assert foreground(image).any(), "nothing drawn"
        return image
    return draw


def is_outline(pixels):
    return np.all(pixels == np.array(OUTLINE, np.uint8), axis=-1)


def ring_widths(image):
    """Outline pixels on the left, right, top and bottom through the image centre."""
    h, w, _ = image.shape
    row, column = is_outline(image[h // 2]), is_outline(image[:, w // 2])
    return (int(row[: w // 2].sum()), int(row[w // 2:].sum()),
            int(column[: h // 2].sum()), int(column[h // 2:].sum()))


def test_no_hull_without_hull_size(render):
    assert not is_outline(render(SPHERE, 0.0)).any()


@pytest.mark.parametrize("orthographic", [False, True])
def test_hull_is_a_ring_around_the_sphere(render, orthographic):
    image = render(SPHERE, 0.05, orthographic)
    h, w, _ = image.shape
    ring = is_outline(image)
    # a ring: outline all round, none in the middle, the sphere's own colour inside
    assert not ring[h // 2 - 10: h // 2 + 10, w // 2 - 10: w // 2 + 10].any()
    widths = ring_widths(image)
    # hull_size is in clip units: 0.05 of half the image height, the same in x and y
    expected = 0.05 * h / 2
    assert all(abs(width - expected) <= 1.5 for width in widths), widths
    # the ring is outside the sphere drawn without a hull
    plain = foreground(render(SPHERE, 0.0, orthographic))
    assert not (ring & plain).any()
    assert (foreground(image) & ~plain).sum() == ring.sum()


def test_ring_grows_with_hull_size(render):
    widths = [sum(ring_widths(render(SPHERE, size))) for size in (0.02, 0.05, 0.1)]
    assert widths[0] > 0
    assert widths[0] < widths[1] < widths[2]


def test_no_outline_across_the_middle_of_a_bond(render):
    image = render(BOND, 0.04)
    h, w, _ = image.shape
    column = image[:, w // 2]          # through the bond's midpoint
    inside = np.flatnonzero(foreground(column[:, None])[:, 0])
    assert len(inside) > 0, "the bond should cross the middle column"
    outline = is_outline(column)
    top, bottom = inside.min(), inside.max()
    # the hull runs along both sides of the bond ...
    assert outline[top] and outline[bottom]
    # ... and nothing of it lies across the bond's middle
    core = slice(top + 4, bottom - 3)
    assert not outline[core].any()
    # the whole bond between the atoms: outline only along its two sides
    middle = is_outline(image[top + 4: bottom - 3, w // 2 - 8: w // 2 + 8])
    assert not middle.any()


def test_line_stays_thinner_than_small_atoms(render):
    # atoms a few pixels wide (far apart, so the framing shrinks them): the hull
    # may not push out by more than its cap (0.3 of the atom's radius at
    # hull_size 0.02, growing as the square root of hull_size), or ink buries them
    from molstyle.render.hull import limit_fraction
    mol = molecule(["C", "C"], [(-8.0, 0.0, 0.0), (8.0, 0.0, 0.0)])
    image = render(mol, 0.1)
    plain = render(mol, 0.0)
    h, w, _ = image.shape
    row_plain = np.flatnonzero(foreground(plain[h // 2][None])[0])
    left = row_plain[row_plain < w // 2]
    radius_px = (left.max() - left.min() + 1) / 2
    ring = int(is_outline(image[h // 2, : w // 2]).sum()) / 2      # one side of the left atom
    assert radius_px > 3
    assert 0 < ring <= limit_fraction(0.1) * radius_px + 1
    assert ring < 0.1 * h / 2          # thinner than hull_size alone would make it


def test_enlarged_atoms_get_a_wider_hull(gl_ctx):
    """The width cap follows each group's own atoms: a rule's radius_scale 2 gives its
    atoms twice the line, so the ring's area grows about 4x (2x perimeter, 2x width)."""
    import dataclasses
    from molstyle.style.model import Rule, ShaderInstance
    from molstyle.style.rules import freeze
    from tests.scenes import molecule, style
    hull = {"hull_size": 0.2, "outline_color": (255, 0, 255), "ambient": 1.0}
    base = style("toon", hull, lights=[])
    shaders = dict(base.shaders, big=ShaderInstance("big", "toon", dict(hull)))
    two = dataclasses.replace(base, shaders=shaders, rules=(
        Rule(select=freeze({"index": [0]}), atom="big", radius_scale=2.0),))
    from tests.scenes import sphere_view
    mol = molecule(["C", "C"], [[-4, 0, 0], [4, 0, 0]])
    renderer = Renderer(gl_ctx, mol, two, size=(240, 120))
    # pinned to the bounding-sphere framing: atoms small enough on screen that both lines
    # reach their caps (a tight fit draws them so large that hull_size's own push, the
    # same for both, stays under the big atom's cap)
    renderer.set_view(sphere_view(mol, two, 2.0))
    image = renderer.render_image().astype(int)
    renderer.release()
    ring = (image[:, :, 0] > 200) & (image[:, :, 1] < 60) & (image[:, :, 2] > 200)
    left, right = ring[:, :120].sum(), ring[:, 120:].sum()
    assert right > 20, "the plain atom has its ring"
    assert left > 3 * right, (left, right)
