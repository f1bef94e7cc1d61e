"""Ray-cast impostors: the same picture as meshes, exact depth, every pass on them."""
import dataclasses

import numpy as np
import pytest

from molstyle.providers.camera import View, rotation_matrix
from molstyle.render.impostors import AUTO_IMPOSTOR_ATOMS, ImpostorDrawables, choose_geometry, quad
from molstyle.render.renderer import Renderer
from molstyle.render.scene import SceneDrawables
from tests.render.test_hull import OUTLINE, is_outline, ring_widths
from tests.scenes import foreground, light, molecule, style

SIZE = (192, 144)
FRONT = (light((0.0, 0.0, 10.0)),)
SPHERE = molecule(["C"], [(0.0, 0.0, 0.0)])
# a bent chain: bonds at several angles to the view, atoms in front of bonds
CHAIN = molecule(["C", "O", "N", "C"], [(-2.0, -0.5, 0.0), (-0.6, 0.4, 0.5), (0.7, -0.3, -0.6),
                                        (2.0, 0.5, 0.3)], [(0, 1), (1, 2), (2, 3)])


def draw(gl_ctx, mol, geometry, sty=None, view=None, renderer_out=None, **kwargs):
    renderer = Renderer(gl_ctx, mol, sty or style(lights=FRONT, **kwargs), size=SIZE, geometry=geometry)
    if view is not None:
        renderer.set_view(view)
    image = renderer.render_image()
    if renderer_out is not None:
        renderer_out.append(renderer)
    else:
        renderer.release()
    assert foreground(image).any(), "nothing drawn"
    return image


def differ(a, b, threshold=40):
    """Fraction of pixels whose colour differs by more than threshold (0-255) in a channel."""
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) > threshold).mean())


# -- the same picture as meshes -------------------------------------------------------

@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("shader", ["default", "basic", "toon"])
def test_impostor_sphere_looks_like_the_mesh_sphere(gl_ctx, shader, orthographic):
    mesh = draw(gl_ctx, SPHERE, "mesh", style(shader, lights=FRONT, orthographic=orthographic))
    impostor = draw(gl_ctx, SPHERE, "impostor", style(shader, lights=FRONT, orthographic=orthographic))
    silhouette_mesh, silhouette_impostor = foreground(mesh), foreground(impostor)
    # the silhouettes agree but for the mesh's facets along the rim
    xor = (silhouette_mesh ^ silhouette_impostor).sum()
    assert xor <= 0.02 * silhouette_mesh.sum(), xor
    both = silhouette_mesh & silhouette_impostor
    mean = np.abs(mesh[both].astype(int) - impostor[both].astype(int)).mean()
    assert mean < 2.0, f"shading differs by {mean:.2f} on average"


@pytest.mark.parametrize("angles", [(25, 40, 10), (0, 80, 0), (10, -88, 0)])
@pytest.mark.parametrize("orthographic", [False, True])
@pytest.mark.parametrize("atom_scale", [0.25, 0.05])
def test_impostor_bonds_look_like_mesh_bonds(gl_ctx, orthographic, angles, atom_scale):
    # (0, 80, 0) and (10, -88, 0) turn the chain's bonds nearly toward the viewer;
    # tiny atoms leave the bonds' ends in view
    view = View(rotation=rotation_matrix(*angles))
    images = [draw(gl_ctx, CHAIN, g, view=view, orthographic=orthographic, atom_scale=atom_scale)
              for g in ("mesh", "impostor")]
    # a share of the chain's own pixels: the framing fills the picture with it (about 7 % at most
    # differ, along the open bond ends the tiny atoms leave in view)
    covered = (foreground(images[0]) | foreground(images[1])).mean()
    assert differ(*images) < 0.1 * covered


def test_toon_rims_on_impostor_bonds(gl_ctx):
    # toon's bond outline takes screen derivatives of the normal: it must still be a rim
    sty = style("toon", {"outline_bias": 0.3, "outline_color": OUTLINE}, lights=FRONT,
                atom_scale=0.1)
    images = [draw(gl_ctx, CHAIN, g, sty, view=View(rotation=rotation_matrix(0, 30, 0)))
              for g in ("mesh", "impostor")]
    rims = [is_outline(image).sum() for image in images]
    assert rims[1] > 0 and abs(rims[0] - rims[1]) <= 0.15 * rims[0], rims
    assert differ(*images) < 0.02


# -- exact depth ----------------------------------------------------------------------

def analytic_depth(renderer, centres, radius):
    """Per pixel the nearest hit's view distance (inf: none), cast in numpy."""
    camera = renderer.camera()
    w, h = renderer.size
    inverse = np.linalg.inv(camera.projection)
    x, y = np.meshgrid((np.arange(w) + 0.5) / w * 2 - 1, (np.arange(h) + 0.5) / h * 2 - 1)
    def unproject(z):
        p = np.stack([x, y, np.full_like(x, z), np.ones_like(x)], -1) @ inverse.T
        return p[..., :3] / p[..., 3:]
    origin, far = unproject(-1.0), unproject(1.0)
    direction = far - origin
    direction /= np.linalg.norm(direction, axis=-1, keepdims=True)
    best = np.full((h, w), np.inf)
    for c in centres:
        c_view = (camera.view @ np.append(c, 1.0))[:3]
        oc = origin - c_view
        b = (oc * direction).sum(-1)
        disc = b * b - ((oc * oc).sum(-1) - radius ** 2)
        t = -b - np.sqrt(np.maximum(disc, 0.0))
        hit = origin + t[..., None] * direction
        best = np.where((disc >= 0) & (-hit[..., 2] < best), -hit[..., 2], best)
    return best[::-1]   # top row first, as the images


def linear_depth(renderer):
    camera = renderer.camera()
    w, h = renderer.size
    d = np.frombuffer(renderer.gbuffer.depth.read(), np.float32).reshape(h, w)[::-1].astype(float)
    z = d * 2 - 1
    n, f = camera.near, camera.far
    if camera.orthographic:
        return np.where(d < 1, 0.5 * (z * (f - n) + f + n), np.inf)
    return np.where(d < 1, 2 * n * f / (f + n - z * (f - n)), np.inf)


@pytest.mark.parametrize("orthographic", [False, True])
def test_intersecting_spheres_cut_along_the_true_circle(gl_ctx, orthographic):
    # two equal spheres overlapping by half a radius, one behind the other: where
    # the front one is nearer its colour shows, the seam is where the depths cross
    centres = np.array([(-0.5, 0.0, 0.4), (0.5, 0.2, -0.4)])
    mol = molecule(["O", "N"], centres)
    kept = []
    image = draw(gl_ctx, mol, "impostor", renderer_out=kept, element_radii={"O": 1.0, "N": 1.0},
                 atom_scale=1.0, orthographic=orthographic)
    renderer = kept[0]
    try:
        radius = float(renderer._max_radius)
        expected = analytic_depth(renderer, centres, radius)
        measured = linear_depth(renderer)
        inside = np.isfinite(expected) & np.isfinite(measured)
        assert inside.sum() > 1000
        # coverage agrees but for pixels on the rim, depth to a hundredth of an ångström
        assert (np.isfinite(expected) ^ np.isfinite(measured)).sum() <= 0.01 * inside.sum()
        assert np.abs(expected[inside] - measured[inside]).max() < 0.01
        # which sphere owns each pixel: red (O) where the first is nearer
        each = [analytic_depth(renderer, [c], radius) for c in centres]
        red_nearer = inside & (each[0] < each[1] - 0.02)
        blue_nearer = inside & (each[1] < each[0] - 0.02)
        red = image[..., 0].astype(int) > image[..., 2].astype(int)
        assert red[red_nearer].mean() > 0.99 and (~red[blue_nearer]).mean() > 0.99
    finally:
        renderer.release()


# -- post effects, hull and shadows on impostors --------------------------------------

def test_ssao_darkens_the_contact_of_impostors(gl_ctx):
    mol = molecule(["C", "C"], [[-1, 0, 0], [1, 0, 0]])
    ssao = [("ssaoPost", {"radius": 0.08, "ssao_factor": 2.0})]
    plain = draw(gl_ctx, mol, "impostor", atom_scale=1 / 1.7).astype(int)
    dark = (plain - draw(gl_ctx, mol, "impostor", style(post=ssao, lights=FRONT, atom_scale=1 / 1.7))
            ).mean(axis=2)
    h, w = dark.shape
    assert dark[h // 2 - 6:h // 2 + 7, w // 2 - 3:w // 2 + 4].mean() > 8
    mesh = draw(gl_ctx, mol, "mesh", style(post=ssao, lights=FRONT, atom_scale=1 / 1.7))
    impostor = draw(gl_ctx, mol, "impostor", style(post=ssao, lights=FRONT, atom_scale=1 / 1.7))
    assert differ(mesh, impostor, 24) < 0.02


def test_edges_on_impostors_match_the_mesh(gl_ctx):
    edge = (255, 0, 255)
    # one-pixel lines at this size (sample_distance counts pixels of a 768-high image)
    sty = style(post=[("edgePost", {"edge_color": edge, "sample_distance": -(-768 // SIZE[1]),
                                    "fade_below": 0.0})], lights=FRONT)
    images = [draw(gl_ctx, CHAIN, g, sty) for g in ("mesh", "impostor")]
    counts = [np.all(image == np.array(edge, np.uint8), axis=-1).sum() for image in images]
    assert counts[1] > 50 and abs(counts[0] - counts[1]) <= 0.1 * counts[0], counts


@pytest.mark.parametrize("orthographic", [False, True])
def test_hull_around_an_impostor_is_the_same_ring(gl_ctx, orthographic):
    properties = {"hull_size": 0.05, "outline_color": OUTLINE, "outline_bias": -1.0}
    sty = style("toon", properties, lights=FRONT, orthographic=orthographic)
    mesh, impostor = (draw(gl_ctx, SPHERE, g, sty) for g in ("mesh", "impostor"))
    assert is_outline(impostor).sum() > 100
    assert all(abs(a - b) <= 1 for a, b in zip(ring_widths(mesh), ring_widths(impostor)))
    bonds = [draw(gl_ctx, CHAIN, g, sty) for g in ("mesh", "impostor")]
    assert differ(*bonds) < 0.02


def test_impostors_cast_the_same_shadows(gl_ctx):
    # a small atom in front of a big one, lit from the upper left: its shadow on the big one
    mol = molecule(["H", "C"], [(-0.6, 0.6, 2.0), (0.0, 0.0, 0.0)])
    sty = style(lights=(light((-6.0, 6.0, 10.0), shadow="hard", strength=0.8),), atom_scale=0.8)
    images = [draw(gl_ctx, mol, g, sty) for g in ("mesh", "impostor")]
    unshadowed = draw(gl_ctx, mol, "impostor", dataclasses.replace(
        sty, lights=(light((-6.0, 6.0, 10.0), shadow="none"),)))
    assert differ(images[1], unshadowed) > 0.01, "no shadow"
    assert differ(*images) < 0.01


# -- choosing the geometry ------------------------------------------------------------

def test_auto_picks_impostors_at_every_size():
    """Impostors win at every size measured (water to 1M atoms, docs/benchmark.md), so
    `auto` means impostors from a single atom on; a threshold above 1 fails here."""
    assert AUTO_IMPOSTOR_ATOMS <= 1
    for atoms in (1, 3, 24, 60, 10 ** 6):
        assert choose_geometry("auto", atoms) == "impostor", atoms
    assert choose_geometry("mesh", 10 ** 7) == "mesh"
    assert choose_geometry("mesh", 1) == "mesh"
    assert choose_geometry("impostor", 1) == "impostor"
    with pytest.raises(ValueError):
        choose_geometry("voxels", 10)


def test_the_stylesheet_and_the_override_pick_the_drawables(gl_ctx):
    sty = style(lights=FRONT)
    by_style = dataclasses.replace(sty, representation=dataclasses.replace(
        sty.representation, geometry="mesh"))
    for chosen, override, kind in ((sty, None, ImpostorDrawables), (by_style, None, SceneDrawables),
                                   (by_style, "impostor", ImpostorDrawables)):
        renderer = Renderer(gl_ctx, SPHERE, chosen, size=(32, 24), geometry=override)
        try:
            assert isinstance(renderer._drawables, kind)
        finally:
            renderer.release()


def test_the_proxy_quad_faces_the_eye():
    vertices, triangles = quad()
    p = vertices[triangles]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert (normals[:, 2] > 0).all()   # counter-clockwise: kept by back-face culling


@pytest.mark.parametrize("shader", ["default", "toon"])
def test_the_depth_prepass_changes_no_pixel_only_the_work(gl_ctx, shader):
    # overlapping atoms and bonds in front of each other: the pre-pass must keep
    # exactly the fragments the single pass keeps
    mol = molecule(["C", "O", "N", "C", "S"], [(-1.0, 0.0, 0.0), (-0.2, 0.3, 0.8), (0.5, -0.2, -0.5),
                                               (1.3, 0.4, 0.3), (0.1, 0.1, -1.5)],
                   [(0, 1), (1, 2), (2, 3), (2, 4)])
    sty = style(shader, lights=FRONT, post=[("ssaoPost", {})], atom_scale=0.6)
    images, depths = [], []
    for prepass in (False, True):
        renderer = Renderer(gl_ctx, mol, sty, size=SIZE, geometry="impostor")
        try:
            renderer._drawables.use_prepass = prepass
            images.append(renderer.render_image().astype(int))
            depths.append(np.frombuffer(renderer.gbuffer.depth.read(), np.float32))
        finally:
            renderer.release()
    assert foreground(images[0].astype(np.uint8)).any()
    assert np.array_equal(depths[0], depths[1])
    assert np.abs(images[0] - images[1]).max() <= 2
