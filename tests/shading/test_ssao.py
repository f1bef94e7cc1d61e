"""ssaoPost: contact darkening, none on an isolated sphere or across depth gaps."""
import numpy as np

from molstyle.render.renderer import Renderer
from molstyle.render.effects.ssao import random_normals, sample_kernel
from molstyle.shading.ssao import MAX_SAMPLES
from tests.scenes import foreground, light, molecule, style

SIZE = (192, 144)
FRONT = [light((0, 0, 10))]


def render(gl_ctx, mol, post=(), **representation):
    sty = style(post=post, lights=FRONT, **representation)
    renderer = Renderer(gl_ctx, mol, sty, size=SIZE)
    image = renderer.render_image().astype(int)
    renderer.release()
    assert foreground(image.astype(np.uint8)).any(), "blank image"
    return image


def ssao(**properties):
    return [("ssaoPost", {"radius": 0.08, "ssao_factor": 2.0, **properties})]


def darkening(gl_ctx, mol, atom_scale, **properties):
    """Per pixel: how much darker the image is with SSAO than without."""
    plain = render(gl_ctx, mol, atom_scale=atom_scale)
    return (plain - render(gl_ctx, mol, ssao(**properties), atom_scale=atom_scale)).mean(axis=2)


def test_kernel_and_noise_are_seeded_and_bounded():
    assert np.array_equal(sample_kernel(8), sample_kernel(8))
    kernel = sample_kernel(8)
    lengths = np.linalg.norm(kernel, axis=1)
    assert kernel.shape == (MAX_SAMPLES, 3) and (lengths[:8] > 0).all() and (lengths[8:] == 0).all()
    assert lengths.max() <= 1.0
    assert np.allclose(np.linalg.norm(random_normals(), axis=2), 1.0)


def test_touching_spheres_darken_at_the_contact_not_at_the_centres(gl_ctx):
    # two carbons of radius 1 Å side by side, touching at the image centre
    mol = molecule(["C", "C"], [[-1, 0, 0], [1, 0, 0]])
    dark = darkening(gl_ctx, mol, 1 / 1.7)
    h, w = dark.shape
    cy, cx = h // 2, w // 2
    contact = dark[cy - 6:cy + 7, cx - 3:cx + 4].mean()
    # the sphere centres sit a quarter of the pair's width from the middle
    cols = np.nonzero(foreground(render(gl_ctx, mol, atom_scale=1 / 1.7).astype(np.uint8)).any(axis=0))[0]
    quarter = (cols.max() - cols.min()) // 4
    centres = (dark[cy - 2:cy + 3, cx - quarter - 2:cx - quarter + 3].mean()
               + dark[cy - 2:cy + 3, cx + quarter - 2:cx + quarter + 3].mean()) / 2
    assert contact > 8, f"contact darkened by only {contact:.1f}"
    assert centres < 1.5, f"sphere centres darkened by {centres:.1f}"


def test_isolated_sphere_centre_almost_unchanged(gl_ctx):
    dark = darkening(gl_ctx, molecule(["C"], [[0, 0, 0]]), 1 / 1.7)
    h, w = dark.shape
    assert abs(dark[h // 2 - 10:h // 2 + 11, w // 2 - 10:w // 2 + 11]).max() <= 2


def test_factor_zero_changes_nothing(gl_ctx):
    mol = molecule(["C", "C"], [[-1, 0, 0], [1, 0, 0]])
    assert np.array_equal(render(gl_ctx, mol, atom_scale=1 / 1.7),
                          render(gl_ctx, mol, ssao(ssao_factor=0.0), atom_scale=1 / 1.7))


def test_no_darkening_across_a_depth_gap(gl_ctx):
    # a small sphere far in front of a big one, overlapping it on screen: the big
    # sphere around the small one's silhouette is many radii behind it
    mol = molecule(["H", "C"], [[0, 0, 8], [0.5, 0, -4]])
    plain = render(gl_ctx, mol, atom_scale=1.0)
    dark = darkening(gl_ctx, mol, 1.0)
    background = ~foreground(plain.astype(np.uint8))
    assert abs(dark[background]).max() == 0, "background changed"
    assert dark.max() <= 1, f"darkened by {dark.max():.1f} across the depth gap"
