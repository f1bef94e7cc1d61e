"""The hull outline thins with depth (issue 13, point 8: torn fragments).

With one line width at every depth, the thick lines of a tilted crystal's front
and middle layers chop the atoms of its back layers into small pieces. With
`hull_depth_taper` the line narrows from the molecule's front to its back, as an
illustrator's (and Mol*'s) does. education-hull does not set it yet: any taper
above 0.2 opens more white threads between the back layers' lines on Mg than
tests/render/test_hull_crystal.py allows (the bridges are keyed on depth).
"""
import numpy as np

from molstyle.molecule.readers import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style_data
from tests.golden import check_golden
from tests.scenes import molecule

INK = (255, 0, 255)


def render(gl_ctx, mol, size, camera=None, **properties):
    style = {"extends": "education-hull", "shaders": [
        {"name": "school", "shader": "toon", "properties": {"outline_color": list(INK), **properties}}]}
    if camera:
        style["camera"] = camera
    renderer = Renderer(gl_ctx, mol, load_style_data(style), size=size)
    image = renderer.render_image()
    atoms = np.concatenate([g.data[:, :4] for g in renderer._drawables.groups if not g.connector])
    camera = renderer.camera()
    renderer.release()
    return image, atoms, camera


def back_atom_pixels(atoms, camera, size):
    """Pixels of the discs of the atoms in the back third of the depth range that no
    nearer atom's disc covers."""
    width, height = size
    xyz1 = np.c_[atoms[:, :3], np.ones(len(atoms))]
    view = xyz1 @ camera.view.T
    clip = view @ camera.projection.T
    px = (clip[:, 0] / clip[:, 3] + 1) * 0.5 * width
    py = (1 - clip[:, 1] / clip[:, 3]) * 0.5 * height
    pr = atoms[:, 3] * camera.projection[1, 1] / clip[:, 3] * 0.5 * height
    depth = -view[:, 2]
    t = (depth - depth.min()) / (depth.max() - depth.min())
    yy, xx = np.mgrid[:height, :width]
    back = np.zeros((height, width), bool)
    near = np.zeros((height, width), bool)
    for x, y, r, level in zip(px, py, pr, t):
        disc = (xx - x) ** 2 + (yy - y) ** 2 <= r * r
        if level >= 2 / 3:
            back |= disc
        else:
            near |= disc
    return back & ~near


def back_layer_share(image, mask):
    """(ink share, share of atom colour) of the back layers' own pixels."""
    ink = np.all(image == np.array(INK, np.uint8), axis=-1)
    background = np.all(image == 255, axis=-1)
    dark = image.max(axis=-1) < 40
    atom = ~ink & ~background & ~dark
    return float(ink[mask].mean()), float(atom[mask].mean())


def test_back_layers_of_a_tilted_crystal_keep_their_atoms(gl_ctx):
    mol = read_molecule(molecules_dir() / "nacl_rocksalt_3x3x3.cif")
    size = (1024, 768)
    flat, atoms, camera = render(gl_ctx, mol, size)                   # education-hull as it is
    tapered, _, _ = render(gl_ctx, mol, size, hull_depth_taper=0.6)
    mask = back_atom_pixels(atoms, camera, size)
    assert mask.sum() > 20000, "the back layers show"
    ink_flat, atom_flat = back_layer_share(flat, mask)
    ink_taper, atom_taper = back_layer_share(tapered, mask)
    print(f"back layers: ink {ink_flat:.3f} -> {ink_taper:.3f}, atom colour {atom_flat:.3f} -> {atom_taper:.3f}")
    assert np.all(tapered == np.array(INK, np.uint8), axis=-1).sum() > 50000, "the outline is drawn"
    assert atom_taper > atom_flat + 0.05, (atom_flat, atom_taper)
    assert ink_taper < ink_flat - 0.05, (ink_flat, ink_taper)


def test_back_layer_share_fails_a_black_image():
    image = np.zeros((4, 4, 3), np.uint8)
    assert back_layer_share(image, np.ones((4, 4), bool)) == (0.0, 0.0)


def line_widths(image):
    """Ink run at the left end and at the right end of the middle row."""
    row = np.all(image[image.shape[0] // 2] == np.array(INK, np.uint8), axis=-1)
    columns = np.flatnonzero(row)
    left = np.flatnonzero(~row[columns[0]:])[0]
    right = np.flatnonzero(~row[:columns[-1] + 1][::-1])[0]
    return int(left), int(right)


TWO_ATOMS = molecule(["C", "C"], [(-6.0, 0.0, 12.0), (6.0, 0.0, -12.0)])   # front left, back right
ORTHO = {"orthographic": True, "bgcolor": [255, 255, 255]}


def test_line_at_the_back_is_narrower_by_the_taper(gl_ctx):
    size = (1024, 768)
    flat, _, _ = render(gl_ctx, TWO_ATOMS, size, ORTHO, hull_depth_taper=0.0, hull_bridge=0)
    front, back = line_widths(flat)
    assert front > 4 and abs(front - back) <= 1, (front, back)   # orthographic: one width
    for taper in (0.5, 0.7):
        image, _, _ = render(gl_ctx, TWO_ATOMS, size, ORTHO, hull_depth_taper=taper, hull_bridge=0)
        near, far = line_widths(image)
        print(f"taper {taper}: front {front} -> {near}, back {back} -> {far}")
        assert abs(near - front) <= 1, (near, front)
        assert abs(far - (1 - taper) * front) <= 1, (far, front, taper)


def test_no_taper_draws_todays_pixels(gl_ctx):
    """hull_depth_taper 0 is the outline as it was: no pixel moves (the golden image
    was rendered by the code before the taper, commit 31fb33e)."""
    image, _, _ = render(gl_ctx, read_molecule(molecules_dir() / "nacl_rocksalt_3x3x3.cif"), (320, 240),
                         hull_depth_taper=0.0)
    check_golden(image, "nacl_education-hull-untapered", False)
