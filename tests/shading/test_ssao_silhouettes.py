"""`advertisement`'s SSAO leaves no rim along a silhouette, no halo on the background
and no blotches (issue 13, point 4). Regression guards: main (d43145f) passes them
too; they keep the half-resolution surface, blur and upsample of
render/effects/ssao.py honest. A lone sphere has nothing to occlude it, so its
occlusion must be zero everywhere, its silhouette band included; a touching pair's
contact shading must vary smoothly (no per-pixel noise left by the kernel's
4x4 random rotations)."""
import dataclasses

import numpy as np
import pytest
from scipy import ndimage

from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.scenes import dilate, erode, molecule

LONE = molecule(["C"], [[0.0, 0.0, 0.0]])
PAIR = molecule(["C", "C"], [[-1.2, 0.0, 0.0], [1.2, 0.0, 0.0]])


def advertisement(post, **representation):
    style = load_style("advertisement")
    style = dataclasses.replace(style, mapping=dataclasses.replace(style.mapping, post_effects=tuple(post)))
    return dataclasses.replace(style, representation=dataclasses.replace(style.representation, **representation))


def darkening(gl_ctx, mol, size, **representation):
    """(darkening by SSAO per pixel, foreground mask), the style's own view."""
    images = []
    for post in ((), ("occlusion",)):
        renderer = Renderer(gl_ctx, mol, advertisement(post, **representation), size=size)
        images.append(renderer.render_image().astype(float))
        renderer.release()
    background = np.array(load_style("advertisement").camera.bgcolor)
    return (images[0] - images[1]).mean(axis=2), np.any(images[0] != background, axis=2)


@pytest.mark.parametrize("size", [(400, 300), (1024, 768)])
def test_a_lone_sphere_has_no_rim_no_halo_and_no_blotch(gl_ctx, size):
    dark, sphere = darkening(gl_ctx, LONE, size)
    band = sphere & ~erode(sphere, 4)          # the 4 pixels just inside the silhouette
    centre = erode(sphere, 12)
    halo = dilate(sphere, 6) & ~sphere
    assert sphere.sum() > 1000 and band.any() and centre.any()
    assert dark[band].mean() - dark[centre].mean() <= 1.0 and dark[band].max() <= 3.0, (
        f"a rim: band {dark[band].mean():.2f} (max {dark[band].max():.1f}) vs centre {dark[centre].mean():.2f}")
    assert np.abs(dark[halo]).max() == 0, "a halo on the background"
    assert dark[erode(sphere, 2)].std() <= 0.5, f"blotches: std {dark[erode(sphere, 2)].std():.2f}"


def test_the_contact_shading_is_smooth(gl_ctx):
    dark, pair = darkening(gl_ctx, PAIR, (1024, 768), atom_scale=0.7)
    inside = erode(pair, 3)
    weight = ndimage.uniform_filter(inside.astype(float), 9)
    local_mean = ndimage.uniform_filter(dark * inside, 9) / np.maximum(weight, 1e-6)
    residual = (dark - local_mean)[erode(pair, 8)]
    assert dark[pair].max() > 8, "no contact shading to judge"
    # main: 0.36 (std), 0.86 (99th percentile); 4x4 rotation noise left unblurred gives several
    assert residual.std() <= 0.8 and np.percentile(np.abs(residual), 99) <= 2.0, (
        residual.std(), np.percentile(np.abs(residual), 99))
