"""dofPost: the far layer loses sharpness, the focus layer keeps it; soft edges."""
import numpy as np
import pytest

from molstyle.render.renderer import Renderer
from tests.scenes import dilate, erode, foreground, light, molecule, style

SIZE = (192, 144)
DARK = (20, 20, 30)
# a near oxygen over the centre carbon, a nitrogen and a sulfur well behind it
SCENE = molecule(["O", "C", "N", "S"], [[-1.6, -0.8, 4], [0, 0, 0], [1.7, 0.5, -4], [-1.5, 1.5, -4.5]])
LAYERS = [0.2, 0.3, 0.55, 0.65]  # oxygen near, carbon in focus, N and S far


def render(gl_ctx, post=()):
    sty = style(post=post, lights=[light((0, 0, 10))], bgcolor=DARK, atom_scale=0.8)
    renderer = Renderer(gl_ctx, SCENE, sty, size=SIZE)
    image = renderer.render_image()
    renderer.release()
    assert foreground(image, DARK).any(), "blank image"
    return image


# 5 pixels at this size: blur_size counts pixels of a 768-pixel-high image
BLUR = 5.0 * 768 / SIZE[1]


def dof(**properties):
    # layers over the molecule's own depth (autofocus off), as these tests place the atoms
    return [("dofPost", {"layers": LAYERS, "blur_size": BLUR, "autofocus": False, **properties})]


def laplacian_variance(image, mask):
    gray = image.astype(float).mean(axis=2)
    lap = (-4 * gray[1:-1, 1:-1] + gray[:-2, 1:-1] + gray[2:, 1:-1] + gray[1:-1, :-2] + gray[1:-1, 2:])
    return float(lap[mask[1:-1, 1:-1]].var())


def regions(image):
    """Masks of the far atoms (blue N, yellow S) and the focus carbon (grey)."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    far = ((b > r + 60) & (b > g + 30)) | ((r > b + 80) & (g > b + 80))
    grey = (abs(r - g) < 12) & (abs(g - b) < 12) & (r > 60)
    return far, grey


def test_far_layer_loses_sharpness_focus_layer_keeps_it(gl_ctx):
    sharp = render(gl_ctx)
    blurred = render(gl_ctx, dof())
    far, focus = regions(sharp)
    focus = erode(focus, 4)  # the carbon's inside, clear of the near oxygen's soft edge
    assert far.sum() > 200 and focus.sum() > 200, "scene regions not found"
    far_before, far_after = laplacian_variance(sharp, far), laplacian_variance(blurred, far)
    focus_before, focus_after = laplacian_variance(sharp, focus), laplacian_variance(blurred, focus)
    assert far_after < 0.5 * far_before, (far_before, far_after)
    assert focus_after > 0.8 * focus_before, (focus_before, focus_after)


def test_focus_everywhere_changes_nothing(gl_ctx):
    # [0, 0, 1, 1]: the focus layer spans the molecule's whole depth (the background,
    # beyond it, is far, but blurring it from far pixels only leaves it as it is)
    assert np.array_equal(render(gl_ctx), render(gl_ctx, dof(layers=[0, 0, 1, 1])))


def test_no_blur_changes_nothing(gl_ctx):
    assert np.array_equal(render(gl_ctx), render(gl_ctx, dof(blur_size=0.0)))


def test_soft_edges_remove_the_glow_of_focus_atoms(gl_ctx):
    # plain method: the focus carbon's light bleeds into the blurred background
    # beside it; soft edges keep the far layer free of focus colours
    sharp = render(gl_ctx)
    background = ~foreground(sharp, DARK)
    _, focus = regions(sharp)
    ring = dilate(focus, 3) & background & ~dilate(~background & ~focus, 6)
    assert ring.sum() > 20, "no background next to the focus atom"
    glow = {soft: np.abs(render(gl_ctx, dof(soft_edges=soft)).astype(int) - np.array(DARK))[ring].mean()
            for soft in (False, True)}
    assert glow[True] < 0.3 * glow[False], glow


def test_soft_edges_blur_the_near_atoms_outline(gl_ctx):
    # where the near oxygen overlaps the focus carbon the plain method keeps a hard
    # step (the carbon's pixels are in focus); soft edges spread the oxygen over it
    sharp = render(gl_ctx)
    red = (sharp[..., 0].astype(int) > sharp[..., 1].astype(int) + 100)
    _, grey = regions(sharp)
    edge = dilate(red, 1) & dilate(grey, 1)
    assert edge.sum() > 10, "the oxygen does not overlap the carbon"
    steps = {}
    for soft in (False, True):
        image = render(gl_ctx, dof(soft_edges=soft)).astype(float).mean(axis=2)
        gy, gx = np.gradient(image)
        steps[soft] = float(np.hypot(gx, gy)[edge].mean())
    assert steps[True] < 0.6 * steps[False], steps


def test_layers_out_of_order_are_reported_with_their_path(tmp_path):
    from molstyle.errors import MolstyleError
    from molstyle.style.loader import load_style
    path = tmp_path / "bad.json"
    path.write_text('{"shaders": [{"name": "o", "shader": "basic"}, {"name": "f", "shader": "dofPost",'
                    ' "properties": {"layers": [0.5, 0.2, 0.6, 0.7]}}],'
                    ' "mapping": {"atom": "o", "connector": "o", "post_effects": ["f"]}}')
    with pytest.raises(MolstyleError, match=r"shaders\[1\]\.properties\.layers: must be in ascending order"):
        load_style(str(path))
