"""Frame.interacting: the view is moving, effects may draw cheaper variants of
themselves, and the picture keeps its look (issue 15). dofPost's moving variant
takes the median atom radius instead of measuring it (the split pass's main cost):
the far layer is still blurred, the focus layer still sharp, and the moving
frame is close to the still one."""
import numpy as np

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from tests.scenes import foreground, light, molecule, style

SIZE = (240, 120)
DARK = (20, 20, 30)
# front, middle, back, atoms of different radii (O, C, S): the still frame measures them
SCENE = molecule(["O", "C", "S"], [[-8.0, 0.0, 5.0], [0.0, 0.0, 0.0], [8.0, 0.0, -5.0]])
FOCUS_MIDDLE = [0.02, 0.05, 0.6, 0.75]      # front and middle in focus, the back far
ALL_SHARP = [0.0, 0.0, 1.0, 1.0]


class OwnPrograms(Renderer):
    share_programs = False     # the programs compiled are this renderer's own


def render(ctx, layers, interacting):
    post = [("dofPost", {"layers": layers, "blur_size": 7.0, "autofocus": False})]
    renderer = OwnPrograms(ctx, SCENE, style(post=post, lights=[light((0, 0, 10))], bgcolor=DARK,
                                          atom_scale=0.8), size=SIZE)
    try:
        renderer.set_view(View(center=(0.0, 0.0, 0.0)))
        renderer.set_interacting(interacting)
        image = renderer.render_image().astype(float)
        frame = renderer.last_frame
        defines = [dict(key[2]) for key in renderer.programs._programs if key[1] == "post/dof_split.frag"]
        return image, frame, defines
    finally:
        renderer.release()


def columns_of(mask, which):
    """The third of the image (0 left, 1 middle, 2 right) an atom lies in."""
    out = np.zeros_like(mask)
    third = SIZE[0] // 3
    out[:, which * third:(which + 1) * third] = mask[:, which * third:(which + 1) * third]
    return out


def test_the_frame_says_whether_the_view_moves(gl_ctx):
    for moving in (False, True):
        _, frame, _ = render(gl_ctx, ALL_SHARP, moving)
        assert frame.interacting is moving


def test_dof_while_moving_keeps_its_look_at_a_cheaper_split(gl_ctx):
    sharp, _, _ = render(gl_ctx, ALL_SHARP, False)
    still, _, still_defines = render(gl_ctx, FOCUS_MIDDLE, False)
    moving, _, moving_defines = render(gl_ctx, FOCUS_MIDDLE, True)
    # the cheaper variant: the radius not measured while moving; measured when still
    assert any(d.get("DOF_ONE_RADIUS") for d in moving_defines)
    assert not any(d.get("DOF_ONE_RADIUS") for d in still_defines)
    atoms = foreground(sharp.astype(np.uint8), DARK)
    change = {name: [float(np.abs(image - sharp).mean(axis=2)[columns_of(atoms, k)].mean()) for k in range(3)]
              for name, image in (("still", still), ("moving", moving))}
    for name, (front, middle, back) in change.items():
        assert back > 6.0, (name, change)                     # the far atom blurred
        assert middle < 0.25 * back, (name, change)           # the focus atom sharp
    assert abs(change["moving"][2] - change["still"][2]) < 0.25 * change["still"][2], change
    assert np.abs(moving - still).mean() <= 0.2 * np.abs(still - sharp).mean()
