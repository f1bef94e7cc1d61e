"""`xtoon`: X-Toon's 2D ramp (Barla et al. 2006), one test per property."""
import numpy as np
import pytest

from tests.scenes import foreground, molecule
from tests.shading.probe import FRONT_LIGHT, SPACEFILL, SPHERE, render, stylesheet

# a near atom on the left, a far one on the right (perspective, looking down -z)
DEPTH_PAIR = molecule(["C", "C"], [(-2.2, 0.0, 3.0), (2.2, 0.0, -3.0)])
FLAT = {"fade": 0.0}


def xtoon(gl_ctx, mol=SPHERE, lights=FRONT_LIGHT, orthographic=True, **properties):
    doc = stylesheet("xtoon", properties, lights=lights, orthographic=orthographic,
                     representation=SPACEFILL)
    return render(gl_ctx, mol, doc)


def profile(image):
    """Centre to edge along +x of a sphere drawn at the centre of the image."""
    h, w, _ = image.shape
    row = image[h // 2, w // 2:]
    inside = foreground(row[None])[0]
    return row[:int(np.argmin(inside))]


def distinct(pixels) -> int:
    return len({tuple(p) for p in pixels})


def far_atom_contrast(image):
    """How far the far atom's pixels are from the white background, on average."""
    right = image[:, image.shape[1] // 2:]
    mask = foreground(right)
    assert mask.any(), "the far atom is not drawn"
    return float((255.0 - right[mask].astype(float)).mean())


def test_ramp_stops_are_the_bands(gl_ctx):
    ramp = [[80, 80, 80], [160, 160, 160], [255, 255, 255]]
    assert distinct(profile(xtoon(gl_ctx, ramp=ramp, **FLAT))) == 3
    assert distinct(profile(xtoon(gl_ctx, ramp=ramp[:2], **FLAT))) == 2


def test_ramp_colours_multiply_the_atom_colour(gl_ctx):
    green = xtoon(gl_ctx, ramp=[[0, 255, 0]], **FLAT)
    centre = green[64, 64]
    assert centre[0] == 0 and centre[2] == 0 and centre[1] > 100   # carbon grey, green channel only


def test_depth_detail_fades_far_atoms_toward_the_background(gl_ctx):
    image = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, near=0.0, far=1.0, fade=1.0)
    near_atom = image[:, :64][foreground(image[:, :64])].astype(float)
    assert far_atom_contrast(image) < 0.5 * (255.0 - near_atom).mean()


def test_detail_orientation_fades_toward_the_silhouette(gl_ctx):
    by_depth = profile(xtoon(gl_ctx, detail="depth", fade=1.0, near=1.0, far=2.0))
    by_orientation = profile(xtoon(gl_ctx, detail="orientation", fade=1.0))
    outer = slice(-4, None)   # the outermost pixels of the radius
    assert by_orientation[outer].astype(float).mean() > by_depth[outer].astype(float).mean() + 60


def test_near_moves_where_fading_starts(gl_ctx):
    early = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, near=0.0, far=1.0)
    late = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, near=0.8, far=1.0)
    assert far_atom_contrast(late) > far_atom_contrast(early) + 10


def test_far_moves_where_fading_ends(gl_ctx):
    short = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, near=0.0, far=1.0)
    long = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, near=0.0, far=2.0)
    assert far_atom_contrast(long) > far_atom_contrast(short) + 10


def test_fade_sets_how_far_the_lowest_detail_goes(gl_ctx):
    none = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, fade=0.0)
    full = xtoon(gl_ctx, DEPTH_PAIR, orthographic=False, fade=1.0)
    assert far_atom_contrast(full) < far_atom_contrast(none) - 20


def test_silhouette_exponent_fades_more_of_each_atom(gl_ctx):
    def contrast(r):
        image = xtoon(gl_ctx, detail="orientation", fade=1.0, silhouette=r)
        return float((255.0 - image[foreground(image)].astype(float)).mean())
    assert contrast(0.5) > contrast(8.0) + 20


@pytest.mark.parametrize("stops", [3])
def test_softness_blends_the_band_borders(gl_ctx, stops):
    ramp = [[80, 80, 80], [160, 160, 160], [255, 255, 255]][:stops]
    hard = profile(xtoon(gl_ctx, ramp=ramp, softness=0.0, **FLAT))
    soft = profile(xtoon(gl_ctx, ramp=ramp, softness=1.0, **FLAT))
    assert distinct(soft) > distinct(hard) + 5


def test_background_colour_is_what_far_atoms_fade_to(gl_ctx):
    doc = stylesheet("xtoon", {"fade": 1.0, "near": 0.0, "far": 1.0}, lights=FRONT_LIGHT,
                     orthographic=False, bgcolor=(0, 0, 255), representation=SPACEFILL)
    image = render(gl_ctx, DEPTH_PAIR, doc)
    right = image[:, 64:]
    far = right[foreground(right, (0, 0, 255))].astype(float)
    assert far[:, 2].mean() > far[:, 0].mean() + 40     # toward blue, not white
