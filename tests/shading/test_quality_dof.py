"""Depth of field keeps the subject sharp (issue 13, points 1 and 10): the focus
follows the atoms at the image centre, a flat molecule is sharp all over, the
blur looks the same at any image size, and ligand-spotlight's subject is sharp.

Sharpness is the variance of the Laplacian of the grey image over a mask,
against the same render without the dofPost effect."""
import dataclasses

import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import erode, foreground


def without_dof(style):
    kept = tuple(name for name in style.mapping.post_effects if style.shaders[name].shader != "dofPost")
    return dataclasses.replace(style, mapping=dataclasses.replace(style.mapping, post_effects=kept))


def with_dof(style, **properties):
    shaders = dict(style.shaders)
    for name, instance in shaders.items():
        if instance.shader == "dofPost":
            shaders[name] = dataclasses.replace(instance, properties={**instance.properties, **properties})
    return dataclasses.replace(style, shaders=shaders)


def laplacian_variance(image, mask):
    grey = image.astype(float).mean(axis=2)
    lap = (-4 * grey[1:-1, 1:-1] + grey[:-2, 1:-1] + grey[2:, 1:-1] + grey[1:-1, :-2] + grey[1:-1, 2:])
    return float(lap[mask[1:-1, 1:-1]].var())


def render_with_depth(gl_ctx, molecule, style, size, angles=(0, 0, 0)):
    """The image and each pixel's view distance (inf on the background)."""
    renderer = Renderer(gl_ctx, molecule, style, size=size)
    try:
        renderer.set_view(View(rotation=rotation_matrix(*angles)))
        image = renderer.render_image()
        camera = renderer.camera()
        d = np.frombuffer(renderer.gbuffer.depth.read(), np.float32).reshape(size[1], size[0])[::-1]
    finally:
        renderer.release()
    n, f = camera.near, camera.far
    z = 2.0 * d - 1.0
    distance = (z * (f - n) + f + n) / 2.0 if camera.orthographic else 2 * n * f / (f + n - z * (f - n))
    return image, np.where(d >= 1.0, np.inf, distance)


def central(mask, fraction):
    h, w = mask.shape
    y, x = np.mgrid[:h, :w]
    return mask & (np.hypot(y - h / 2, x - w / 2) < fraction * h)


def sharpness_ratio(gl_ctx, name, style, angles, size=(640, 480), fraction=0.2, depth=2.5):
    """Sharpness kept by the DoF over the subject: the pixels within `fraction` of
    the image height from its centre that lie within `depth` ångström behind the
    nearest surface there (None, None: the whole molecule)."""
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    blurred = render_array(molecule, style, size=size, angles=angles, ctx=gl_ctx)
    sharp, distance = render_with_depth(gl_ctx, molecule, without_dof(style), size, angles)
    mask = erode(foreground(sharp, style.camera.bgcolor), 2)
    if fraction is not None:
        mask = central(mask, fraction)
        mask &= distance <= distance[mask].min() + depth
    assert mask.sum() > 500, "too few subject pixels to measure"
    return laplacian_variance(blurred, mask) / laplacian_variance(sharp, mask)


@pytest.mark.parametrize("name, angles", [("c60.xyz", (0, 0, 0)), ("c60.xyz", (20, 30, 0)),
                                          ("caffeine.xyz", (0, 0, 0)),
                                          ("nacl_rocksalt_3x3x3.cif", (35, 45, 0))])
def test_advertisement_keeps_the_subject_at_the_centre_sharp(gl_ctx, name, angles):
    ratio = sharpness_ratio(gl_ctx, name, load_style("advertisement"), angles)
    assert ratio >= 0.8, f"the subject keeps {ratio:.0%} of its sharpness"


@pytest.mark.parametrize("angles", [(0, 0, 0), (25, 0, 0)])
def test_a_flat_molecule_is_sharp_all_over(gl_ctx, angles):
    ratio = sharpness_ratio(gl_ctx, "caffeine.xyz", load_style("advertisement"), angles, fraction=None,
                            depth=None)
    assert ratio >= 0.8, f"caffeine keeps {ratio:.0%} of its sharpness"


def test_the_back_of_a_ball_is_still_blurred(gl_ctx):
    # the effect must still do something: C60's far side, seen through its front
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    style = load_style("advertisement")
    blurred = render_array(molecule, style, size=(640, 480), ctx=gl_ctx)
    sharp, distance = render_with_depth(gl_ctx, molecule, without_dof(style), (640, 480))
    mask = erode(foreground(sharp, style.camera.bgcolor), 1)
    mask &= distance > distance[mask].min() + 5.0    # C60 is 7 Å across: its far side
    assert laplacian_variance(blurred, mask) < 0.6 * laplacian_variance(sharp, mask)


def test_autofocus_off_keeps_the_molecules_own_depth(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    style = load_style("advertisement")
    on = render_array(molecule, style, size=(320, 240), ctx=gl_ctx)
    off = render_array(molecule, with_dof(style, autofocus=False), size=(320, 240), ctx=gl_ctx)
    assert (np.abs(on.astype(int) - off.astype(int)).max(axis=2) > 8).sum() > 200


def test_blur_is_the_same_at_any_image_size(gl_ctx):
    # a 2048-wide still averaged down to 1024 looks like the 1024 one
    # (a blur in pixels halves at twice the size: |large - small| was 0.54 of the blur)
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    style = with_dof(load_style("advertisement"), autofocus=False, layers=[0.0, 0.0, 0.05, 0.1])

    def averaged(n, s):
        image = render_array(molecule, s, size=(512 * n, 384 * n), ctx=gl_ctx)
        return image.reshape(384, n, 512, n, 3).astype(float).mean(axis=(1, 3))

    small, large, sharp = averaged(1, style), averaged(2, style), averaged(1, without_dof(style))
    blur = np.abs(small - sharp).mean()
    assert blur > 1.0, "nothing blurred"
    assert np.abs(large - small).mean() < 0.4 * blur


def test_ligand_spotlight_keeps_its_subject_sharp(gl_ctx):
    # the hemes the default view shows must be sharp (point 10)
    molecule = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb")
    style = load_style("ligand-spotlight")
    size = (640, 480)
    blurred = render_array(molecule, style, size=size, ctx=gl_ctx)
    sharp = render_array(molecule, without_dof(style), size=size, ctx=gl_ctx)
    # the heme pixels: glossy element colours, not the pale protein
    plain = render_array(molecule, without_dof(style), size=size, ctx=gl_ctx)
    protein = next(rule.color for rule in style.rules if rule.color is not None and dict(rule.select) == {"protein": True})
    grey_protein = np.abs(plain.astype(int) - np.array(protein)).max(axis=2) < 60
    mask = erode(foreground(sharp, style.camera.bgcolor) & ~grey_protein, 1)
    assert mask.sum() > 300, "no heme in view"
    ratio = laplacian_variance(blurred, mask) / laplacian_variance(sharp, mask)
    assert ratio >= 0.7, f"the hemes keep {ratio:.0%} of their sharpness"
