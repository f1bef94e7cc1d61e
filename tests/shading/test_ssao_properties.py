"""ssaoPost's properties, each measured on a rendered image (issue #16).

The scene: a small sphere resting on the front of a big one, seen from the front
in orthographic projection; the small sphere occludes a ring (the halo) on the
big sphere around its silhouette. With the blur off, no kernel offset is longer
than the reach `radius / (1 + depth)` of the screen height, so the halo ends
there; the same halo tells the offsets' length, their spread over the disk, the
aspect, the depth scaling, `intensity`, the exponent k and the per-pixel noise.
Every property value here is explicit and none is the default.
"""
import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.effects.ssao import NOISE_SIZE
from molstyle.render.renderer import Renderer
from molstyle.shading.properties import srgb_to_linear
from tests.scenes import foreground, light, molecule, style

BIG, SMALL = 3.0, 0.45          # radii in ångström
RADIUS = 0.12                   # the `radius` property used throughout
LINEAR = np.array([srgb_to_linear(v) for v in range(256)])


def pair(center=(0.0, 0.0, 0.0), small=SMALL):
    """Element symbols and positions of a small sphere touching a big one at its front."""
    x, y, z = center
    return ["C", "O"], [[x, y, z], [x, y, z + BIG + small]]


def ssao(**properties):
    return ("ssaoPost", {"radius": RADIUS, "ssao_factor": 3.0, "intensity": 6.0, "samples": 32,
                         "blur_size": 0, **properties})


def sphere_view(positions, radii, zoom=1.0, margin=1.1):
    """The view framing the spheres' bounding sphere (centre: their box's middle),
    pinned: the scale in ångström per pixel these measurements were sized for, and
    room around the halos that a tight fit of the outline would crop."""
    positions, radii = np.asarray(positions, float), np.asarray(radii, float)
    low, high = (positions - radii[:, None]).min(axis=0), (positions + radii[:, None]).max(axis=0)
    center = (low + high) / 2.0
    reach = float((np.linalg.norm(positions - center, axis=1) + radii).max())
    return View(zoom=zoom, center=tuple(center), extent=reach * margin)


class Scene:
    """One molecule rendered with and without SSAO, and where its spheres fall."""

    def __init__(self, ctx, symbols, positions, size=(192, 144), small=SMALL, zoom=1.0, pinned=False,
                 **properties):
        mol = molecule(symbols, positions)
        radii = [BIG if s == "C" else small for s in symbols]
        view = sphere_view(positions, radii, zoom) if pinned else View(zoom=zoom)
        self.small = small
        self.radius = properties.get("radius", RADIUS)
        representation = dict(element_radii={"C": BIG, "O": small}, atom_scale=1.0)
        images, self.renderer = [], None
        for post in ((), (ssao(**properties),)):
            renderer = Renderer(ctx, mol, style(post=post, lights=[light((0, 0, 10))], orthographic=True,
                                                **representation), size=size)
            renderer.set_view(view)
            images.append(renderer.render_image())
            if post:
                camera = renderer.camera()
                self.depth_range = renderer.depth_range(camera)
                self.view, self.projection = camera.view, camera.projection
            renderer.release()
        self.plain, self.shaded = (image.astype(int) for image in images)
        self.size = size
        self.positions = np.asarray(positions, float)
        assert foreground(images[0]).mean() > 0.02, "blank image"

    @property
    def darkening(self) -> np.ndarray:
        return (self.plain - self.shaded).mean(axis=2)

    def occlusion(self) -> np.ndarray:
        """1 - ao^k per pixel in linear light (NaN on the background)."""
        plain, shaded = LINEAR[self.plain].sum(axis=2), LINEAR[self.shaded].sum(axis=2)
        ratio = np.where(plain > 0.05, shaded / np.maximum(plain, 1e-9), np.nan)
        return np.where(foreground(self.plain.astype(np.uint8)), 1.0 - ratio, np.nan)

    def on_screen(self, point):
        """(column, row) of a point, row 0 at the top, and pixels per ångström."""
        clip = self.projection @ self.view @ np.append(point, 1.0)
        w, h = self.size
        per_angstrom = self.projection[1, 1] * h / 2.0
        return ((clip[0] + 1) * w / 2, (1 - clip[1]) * h / 2), per_angstrom

    def reach_px(self, big_center) -> float:
        """radius / (1 + t) of the screen height at the big sphere's front (t: normalised depth)."""
        front = np.asarray(big_center, float) + [0, 0, BIG]
        distance = -(self.view[2, :3] @ front + self.view[2, 3])
        t = (distance - self.depth_range[0]) / (self.depth_range[1] - self.depth_range[0])
        return self.radius / (1.0 + t) * self.size[1]

    def halo(self, small_center, threshold=1.5):
        """Per pixel: distance beyond the small sphere's silhouette, and darkened or not."""
        (cx, cy), per = self.on_screen(small_center)
        rows, cols = np.mgrid[0:self.size[1], 0:self.size[0]]
        beyond = np.hypot(cols + 0.5 - cx, rows + 0.5 - cy) - self.small * per
        return beyond, (self.darkening > threshold) & (beyond > 1.0), (cols + 0.5 - cx, rows + 0.5 - cy)


def extent(beyond, dark, mask=True):
    return float(beyond[dark & mask].max())


def test_occlusion_reaches_the_radius_and_no_farther(gl_ctx):
    """Kernel offsets lie in a disk of `radius / (1 + depth)` of the screen height and
    fill it: the halo ends at that reach (offsets doubled or quartered fail)."""
    symbols, positions = pair()
    scene = Scene(gl_ctx, symbols, positions)
    beyond, dark, _ = scene.halo(positions[1])
    reach = scene.reach_px(positions[0])
    assert 0.7 * reach - 2 <= extent(beyond, dark) <= 1.15 * reach + 3, (extent(beyond, dark), reach)


def test_offsets_spread_over_the_disk_not_its_rim(gl_ctx):
    """Next to a small occluder the occlusion is strongest: some offsets are short. With
    every offset on the rim, pixels nearer than the reach would see past it."""
    symbols, positions = pair()
    scene = Scene(gl_ctx, symbols, positions)
    beyond, _, _ = scene.halo(positions[1])
    reach = scene.reach_px(positions[0])
    near = scene.darkening[(beyond > 1.5) & (beyond < 3.5)].mean()
    middle = scene.darkening[(beyond > 0.55 * reach) & (beyond < 0.7 * reach)].mean()
    # spread (sqrt-stratified radii): 3.5; every offset on the rim: 1.65
    assert near > 8 and near > 2.2 * middle, (near, middle)


def test_the_halo_is_round_on_a_wide_image(gl_ctx):
    """Offsets are corrected for the aspect: as far left and right as up and down."""
    symbols, positions = pair()
    scene = Scene(gl_ctx, symbols, positions, size=(288, 96), radius=0.2)
    beyond, dark, (dx, dy) = scene.halo(positions[1])
    across = extent(beyond, dark, np.abs(dy) < 0.3 * np.abs(dx))
    down = extent(beyond, dark, np.abs(dx) < 0.3 * np.abs(dy))
    assert 0.8 < across / down < 1.25, (across, down)


def test_the_reach_shrinks_with_depth_as_one_over_one_plus_depth(gl_ctx):
    """Two equal halos, one at the molecule's front and one at its back: each ends at
    radius / (1 + t) of the screen height (t: depth normalised over the molecule)."""
    front_symbols, front = pair((-3.6, 0.0, 8.0), small=0.6)
    back_symbols, back = pair((3.6, 0.0, -8.0), small=0.6)
    scene = Scene(gl_ctx, front_symbols + back_symbols, front + back, size=(288, 144), small=0.6,
                  radius=0.08, zoom=2.5, pinned=True)
    assert scene.reach_px(front[0]) > 1.4 * scene.reach_px(back[0])
    left = np.arange(288)[None, :] < 144
    for positions, side in ((front, left), (back, ~left)):
        reach = scene.reach_px(positions[0])
        found = extent(*scene.halo(positions[1])[:2], side)
        assert 0.8 * reach - 1 <= found <= 1.15 * reach + 2, (found, reach)


def halo_pairs(ctx, name, values, **properties):
    """Occlusion (1 - ao^k) of the same halo pixels at two values of one property."""
    symbols, positions = pair()
    scenes = [Scene(ctx, symbols, positions, **{**properties, name: v}) for v in values]
    beyond, _, _ = scenes[0].halo(positions[1])
    ring = (beyond > 1.5) & (beyond < 0.8 * scenes[0].reach_px(positions[0]))
    low, high = (scene.occlusion()[ring] for scene in scenes)
    keep = np.isfinite(low) & np.isfinite(high) & (low > 0.05) & (low < 0.4)
    assert keep.sum() > 50, "too few occluded halo pixels to measure"
    return low[keep], high[keep]


def test_intensity_scales_the_occlusion(gl_ctx):
    """Occlusion 1 - ao is proportional to `intensity` (below the clamp)."""
    low, high = halo_pairs(gl_ctx, "intensity", (1.5, 3.0), ssao_factor=1.0)
    ratio = np.median(high / low)
    assert 1.7 < ratio < 2.3, ratio


def test_the_exponent_k_darkens_as_a_power(gl_ctx):
    """c = c_s * ao^k: ln(c / c_s) is k times ln(ao)."""
    low, high = halo_pairs(gl_ctx, "ssao_factor", (1.0, 3.0), intensity=2.0)
    ratio = np.median(np.log(1 - high) / np.log(1 - low))
    assert 2.5 < ratio < 3.5, ratio


def shift_difference(values, mask, shift):
    """Mean |v(x) - v(x + shift)| over pixel pairs both in mask, along x and y."""
    total, count = 0.0, 0
    for axis in (0, 1):
        a = np.take(values, range(0, values.shape[axis] - shift), axis=axis)
        b = np.take(values, range(shift, values.shape[axis]), axis=axis)
        both = np.take(mask, range(0, mask.shape[axis] - shift), axis=axis) & \
            np.take(mask, range(shift, mask.shape[axis]), axis=axis)
        total += np.abs(a - b)[both].sum()
        count += both.sum()
    return total / max(count, 1)


def tangential_difference(scene, positions, mask, shift):
    """shift_difference along the halo: horizontal shifts above and below the small
    sphere, vertical ones beside it (the radial fall-off aside)."""
    _, _, (dx, dy) = scene.halo(positions[1])
    total = 0.0
    for axis, side in ((1, np.abs(dy) > 2 * np.abs(dx)), (0, np.abs(dx) > 2 * np.abs(dy))):
        values, both = scene.darkening, mask & side
        a = np.take(values, range(0, values.shape[axis] - shift), axis=axis)
        b = np.take(values, range(shift, values.shape[axis]), axis=axis)
        keep = np.take(both, range(0, both.shape[axis] - shift), axis=axis) & \
            np.take(both, range(shift, both.shape[axis]), axis=axis)
        total += np.abs(a - b)[keep].mean()
    return total / 2


def halo_mask(scene, positions):
    beyond, _, _ = scene.halo(positions[1])
    return (beyond > 2) & (beyond < 0.6 * scene.reach_px(positions[0]))


def test_the_kernel_turns_per_pixel_with_the_noise_tile(gl_ctx):
    """The kernel is reflected about a tiled random normal (NOISE_SIZE texels at half
    resolution): unblurred occlusion repeats with that period and differs within it,
    where one fixed kernel for every pixel would draw smooth bands."""
    symbols, positions = pair()
    scene = Scene(gl_ctx, symbols, positions, samples=6, intensity=3.0, ssao_factor=1.5)
    mask = halo_mask(scene, positions)
    period = 2 * NOISE_SIZE
    within = tangential_difference(scene, positions, mask, period // 2)
    across = tangential_difference(scene, positions, mask, period)
    assert within > 1.3 * across, (within, across)


def test_the_blur_smooths_the_noise(gl_ctx):
    symbols, positions = pair()
    sharp = Scene(gl_ctx, symbols, positions, samples=6, blur_size=0)
    blurred = Scene(gl_ctx, symbols, positions, samples=6, blur_size=6)
    mask = halo_mask(sharp, positions)
    assert shift_difference(blurred.darkening, mask, 2) < 0.5 * shift_difference(sharp.darkening, mask, 2)


def test_the_blur_does_not_cross_the_depth_step(gl_ctx):
    """Bilateral: the dark halo on the big sphere does not bleed onto the small sphere
    in front of it, across the depth step of its silhouette."""
    symbols, positions = pair(small=1.2)
    sharp = Scene(gl_ctx, symbols, positions, small=1.2, pinned=True, blur_size=0)
    blurred = Scene(gl_ctx, symbols, positions, small=1.2, pinned=True, blur_size=8)
    beyond, _, _ = sharp.halo(positions[1])
    small = beyond < -2.5                     # the small sphere, its rim pixels aside
    halo = (beyond > 1.5) & (beyond < 4)
    assert blurred.darkening[halo].mean() > 8, "no halo to bleed"
    assert blurred.darkening[small].mean() < sharp.darkening[small].mean() + 2, (
        blurred.darkening[small].mean(), sharp.darkening[small].mean())


@pytest.mark.parametrize("samples", [4, 32])
def test_background_is_never_touched(gl_ctx, samples):
    scene = Scene(gl_ctx, *pair(), samples=samples)
    background = ~foreground(scene.plain.astype(np.uint8))
    assert np.array_equal(scene.plain[background], scene.shaded[background])
