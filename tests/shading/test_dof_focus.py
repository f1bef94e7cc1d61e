"""dofPost `focus`: the focus layer follows a selection; the rest blurs around it."""
import numpy as np
import pytest

import molstyle.render.frame as frame_module
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.renderer import Renderer
from molstyle.render.effects.dof import focus_depth_range
from tests.scenes import dilate, erode, foreground, light, style
import molstyle.render.effects.autofocus as autofocus_module
from tests.shading.test_dof import BLUR, DARK, LAYERS, SCENE, SIZE, laplacian_variance

SULFUR = {"element": ["S"]}            # far behind the carbon in the initial view


def render(gl_ctx, focus=None, angles=(0, 0, 0)):
    properties = {"layers": LAYERS, "blur_size": BLUR, "autofocus": False}
    post = [("dofPost", properties if focus is None else {**properties, "focus": focus})] if focus != "off" else []
    sty = style(post=post, lights=[light((0, 0, 10))], bgcolor=DARK, atom_scale=0.8)
    renderer = Renderer(gl_ctx, SCENE, sty, size=SIZE)
    renderer.set_view(View(rotation=rotation_matrix(*angles)))
    image = renderer.render_image()
    renderer.release()
    assert foreground(image, DARK).any(), "blank image"
    return image


def outlines(image):
    """Where the yellow sulfur, the grey carbon and the red oxygen meet the background:
    blur shows at a silhouette, not inside a smooth sphere."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    atoms = {"S": (r > b + 80) & (g > b + 80),
             "C": (abs(r - g) < 12) & (abs(g - b) < 12) & (r > 60),
             "O": (r > g + 100) & (r > b + 100)}
    covered = foreground(image, DARK)
    rings = {}
    for name, mask in atoms.items():
        others = dilate(covered & ~dilate(mask, 1), 2)
        rings[name] = dilate(mask, 2) & ~erode(mask, 2) & ~others
    return rings


def sharpness(image, mask):
    return laplacian_variance(image, mask)


# -- the depth range (no GL) ----------------------------------------------------------------

def test_the_selection_lands_in_the_middle_of_the_focus_layer():
    front, back = focus_depth_range((10.0, 30.0), (24.0, 26.0), LAYERS)
    assert back - front == pytest.approx(20.0)       # the molecule's depth stays the unit
    middle = (25.0 - front) / (back - front)
    assert middle == pytest.approx((LAYERS[1] + LAYERS[2]) / 2)


def test_a_deep_selection_stretches_the_range_to_stay_in_focus():
    front, back = focus_depth_range((10.0, 30.0), (10.0, 30.0), LAYERS)
    t = [(d - front) / (back - front) for d in (10.0, 30.0)]
    assert t[0] == pytest.approx(LAYERS[1]) and t[1] == pytest.approx(LAYERS[2])


# -- pixels ---------------------------------------------------------------------------------

def test_focus_keeps_the_selected_atoms_sharp_and_blurs_the_rest(gl_ctx):
    sharp = render(gl_ctx, focus="off")
    rings = outlines(sharp)
    assert rings["S"].sum() > 20 and rings["C"].sum() > 20, "scene regions not found"
    plain = render(gl_ctx)                       # no focus: the sulfur is in the far layer
    focused = render(gl_ctx, focus=SULFUR)
    before = {name: sharpness(sharp, ring) for name, ring in rings.items()}
    assert sharpness(plain, rings["S"]) < 0.5 * before["S"], "the sulfur was not blurred without focus"
    assert sharpness(plain, rings["C"]) > 0.8 * before["C"], "the carbon was blurred without focus"
    assert sharpness(focused, rings["S"]) > 0.8 * before["S"]
    assert sharpness(focused, rings["C"]) < 0.5 * before["C"]


def test_focus_follows_the_selection_as_the_molecule_turns(gl_ctx):
    # turned half round, the sulfur is in front and the oxygen at the back
    angles = (0, 180, 0)
    sharp = render(gl_ctx, focus="off", angles=angles)
    rings = outlines(sharp)
    assert rings["S"].sum() > 20 and rings["O"].sum() > 20, "scene regions not found"
    focused = render(gl_ctx, focus=SULFUR, angles=angles)
    assert sharpness(focused, rings["S"]) > 0.8 * sharpness(sharp, rings["S"])
    assert sharpness(focused, rings["O"]) < 0.5 * sharpness(sharp, rings["O"])


def test_a_focus_that_selects_nothing_changes_nothing(gl_ctx):
    assert np.array_equal(render(gl_ctx, focus={"element": ["Xe"]}), render(gl_ctx))


def test_the_mask_is_made_once_and_the_range_once_per_view(gl_ctx, monkeypatch):
    selects, ranges = [], []
    real_select = frame_module.select
    monkeypatch.setattr(frame_module, "select", lambda *a: selects.append(1) or real_select(*a))
    real_seen = autofocus_module.seen
    # the focus's part in view (render/effects/autofocus.py), once per view
    monkeypatch.setattr(autofocus_module, "seen", lambda *a: ranges.append(1) or real_seen(*a))
    props = {"layers": LAYERS, "focus": SULFUR}
    renderer = Renderer(gl_ctx, SCENE, style(post=[("dofPost", props)], lights=[light((0, 0, 10))]), size=(64, 48))
    for _ in range(3):
        renderer.render_frame()
    renderer.set_view(View(rotation=rotation_matrix(0, 30, 0)))
    for _ in range(2):
        renderer.render_frame()
    renderer.release()
    assert (len(selects), len(ranges)) == (1, 2)
