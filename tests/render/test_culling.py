"""Culling (molstyle/render/culling.py) never changes a pixel, and it does cull.

Every image is rendered by two renderers, culling on and off, and compared with
np.array_equal: the golden-image molecules and styles (meshes, hulls, shadows,
post effects), 4HHB and 9BHH (impostors) whole, zoomed in until the frustum cuts
them, turning, in orthographic, at a reduced render scale, and with the depth
pre-pass forced on and off.
"""
import dataclasses
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from molstyle.molecule import read_molecule
from molstyle.molecule.model import Molecule
from molstyle.providers.camera import View, rotation_matrix
from molstyle.render import culling
from molstyle.render.renderer import Renderer
from molstyle.style import loader


def load_style(name):
    """A built-in style drawing every atom (culling cuts atom and bond instances; the
    built-ins draw a protein as a cartoon)."""
    return dataclasses.replace(loader.load_style(name), rules=())
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

SIZE = (256, 192)


def molecule_file(name):
    return BUNDLED_MOLECULES / name


def renderers(ctx, molecule, style, size=SIZE, **options):
    """(culling on, culling off)."""
    return [Renderer(ctx, molecule, load_style(style) if isinstance(style, str) else style,
                     size=size, culling=on, **options) for on in (True, False)]


def assert_same(pair, view, scale=1.0, prepass=None):
    """Both renderers at `view`: identical pixels, not background; the culled one's counts."""
    images = []
    for renderer in pair:
        renderer.set_view(view)
        renderer.set_render_scale(scale)
        if renderer._drawables.geometry == "impostor":
            renderer._drawables.use_prepass = prepass
        images.append(renderer.render_image())
    assert foreground(images[1]).any(), "the reference image is all background"
    assert np.array_equal(images[0], images[1]), (
        f"{int((images[0] != images[1]).any(axis=2).sum())} pixels differ with culling")
    return pair[0]._culling.drawn()


def release(pair):
    for renderer in pair:
        renderer.release()


@pytest.fixture(scope="module")
def hemoglobin():
    return read_molecule(molecule_file("4hhb.pdb"))


# -- exact images ------------------------------------------------------------------------

GOLDEN = [("caffeine.xyz", "default"), ("caffeine.xyz", "scientific"), ("4hhb.pdb", "default"),
          ("4hhb.pdb", "scientific"), ("anthracene.xyz", "education"), ("c60.xyz", "education-hull"),
          ("c60.xyz", "education-dot"), ("4hhb.pdb", "education")]


@pytest.mark.parametrize("molecule,style", GOLDEN)
def test_golden_views_are_identical(gl_ctx, molecule, style):
    pair = renderers(gl_ctx, read_molecule(molecule_file(molecule)), style)
    try:
        assert_same(pair, View(rotation=rotation_matrix(20, 30, 0)))
    finally:
        release(pair)


def test_advertisement_effects_are_identical(gl_ctx):
    """SSAO, depth of field and soft shadows read only the G-buffer the culled pass fills."""
    pair = renderers(gl_ctx, read_molecule(molecule_file("caffeine.xyz")), "advertisement", size=(160, 120))
    try:
        assert_same(pair, View(rotation=rotation_matrix(20, 30, 0), zoom=1.6))
    finally:
        release(pair)


@pytest.mark.parametrize("zoom", [1.0, 2.5, 6.0])
@pytest.mark.parametrize("prepass", [True, False])
def test_hemoglobin_zoomed_in_is_identical_and_culls(gl_ctx, hemoglobin, zoom, prepass):
    pair = renderers(gl_ctx, hemoglobin, "default")
    try:
        total, drawn = assert_same(pair, View(rotation=rotation_matrix(10, 40, 0), zoom=zoom,
                                              pan=(0.1, -0.05)), prepass=prepass)
    finally:
        release(pair)
    assert drawn <= total
    if zoom > 2:   # the frustum cuts the molecule
        assert drawn < 0.8 * total


def test_hemoglobin_rotation_sweep(gl_ctx, hemoglobin):
    pair = renderers(gl_ctx, hemoglobin, "default", size=(160, 120))
    try:
        for angle in range(0, 360, 45):
            assert_same(pair, View(rotation=rotation_matrix(angle * 0.5, angle, 0), zoom=1.8))
    finally:
        release(pair)


@pytest.mark.parametrize("scale,most", [(0.25, 0.7), (0.5, 1.0)])
def test_reduced_render_scale_drops_subpixel_instances(gl_ctx, hemoglobin, scale, most):
    pair = renderers(gl_ctx, hemoglobin, "default", size=(320, 240))
    try:
        # zoom 0.7: the molecule at 65 % of the height, as small as a bounding sphere framed it
        total, drawn = assert_same(pair, View(rotation=rotation_matrix(0, 20, 0), zoom=0.7), scale=scale)
    finally:
        release(pair)
    assert drawn < most * total    # at 80x60, most half-bonds cover no pixel centre


def test_orthographic_and_mesh_geometry(gl_ctx, hemoglobin):
    pair = renderers(gl_ctx, hemoglobin, "scientific", geometry="mesh")
    try:
        for zoom in (1.0, 3.0):
            total, drawn = assert_same(pair, View(rotation=rotation_matrix(0, 60, 0), zoom=zoom,
                                                  orthographic=True))
        assert drawn < total
        assert_same(pair, View(rotation=rotation_matrix(30, 0, 0), zoom=3.0))
    finally:
        release(pair)


def test_9bhh_views(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "9bhh.cif.gz")
    pair = renderers(gl_ctx, molecule, "default", size=(192, 144))
    try:
        for view, scale in ((View(rotation=rotation_matrix(0, 30, 0)), 1.0),
                            (View(rotation=rotation_matrix(20, 200, 0), zoom=4.0, pan=(0.2, 0.1)), 1.0),
                            (View(rotation=rotation_matrix(0, 90, 0), zoom=2.0), 0.5)):
            assert_same(pair, view, scale=scale, prepass=True)
    finally:
        release(pair)


# -- one atom at a time: culled means nothing drawn ---------------------------------------

def one_atom(position, radius):
    return Molecule(elements=np.array(["C", "C"]), numbers=np.array([6, 6], np.int16),
                    frames=np.array([[position, [0.0, 0.0, 0.0]]], np.float32),
                    bonds=np.zeros((0, 2), np.int32), bond_orders=np.zeros(0, np.int8),
                    name="probe", format="xyz", source="test")


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(x=st.floats(-30, 30), y=st.floats(-30, 30), z=st.floats(-30, 30),
       radius=st.floats(0.01, 0.6), geometry=st.sampled_from(["impostor", "mesh"]),
       orthographic=st.booleans())
def test_a_culled_atom_draws_no_pixel(gl_ctx, x, y, z, radius, geometry, orthographic):
    """Small, distant or off-screen atoms: whatever culling drops, the unculled image lacks."""
    from dataclasses import replace
    style = load_style("scientific")
    style = replace(style, representation=replace(style.representation, element_radii={"C": radius},
                                                  atom_scale=1.0))
    molecule = one_atom([x, y, z], radius)
    pair = renderers(gl_ctx, molecule, style, size=(64, 48), geometry=geometry)
    try:
        view = View(zoom=2.5, orthographic=orthographic)
        images = []
        for renderer in pair:
            renderer.set_view(view)
            images.append(renderer.render_image())
        assert np.array_equal(images[0], images[1])
        kept = pair[0]._culling.groups[0].kept
    finally:
        release(pair)
    # both atoms are one group; the one at the origin is always in view
    if 0 not in kept:
        probe = render_alone(gl_ctx, molecule, style, view, geometry)
        assert not foreground(probe).any()


def render_alone(ctx, molecule, style, view, geometry):
    """The probe atom by itself, the camera framing both atoms as before (same bounds)."""
    renderer = Renderer(ctx, molecule, style, size=(64, 48), culling=False, geometry=geometry)
    try:
        renderer.set_view(view)
        renderer._drawables.groups[0].count = 1      # the first instance only: the probe
        return renderer.render_image()
    finally:
        renderer.release()


# -- work per frame ----------------------------------------------------------------------

def test_an_unchanged_view_recomputes_nothing(gl_ctx, hemoglobin, monkeypatch):
    renderer = Renderer(gl_ctx, hemoglobin, load_style("default"), size=(160, 120))
    calls = []
    original = culling.CulledGroup.cull
    monkeypatch.setattr(culling.CulledGroup, "cull", lambda self, *a: calls.append(1) or original(self, *a))
    try:
        # zoomed in, the frustum cuts the molecule: every new view is tested
        renderer.set_view(View(rotation=rotation_matrix(0, 10, 0), zoom=4.0))
        renderer.render_frame()
        first = len(calls)
        renderer.render_frame()
        assert first > 0 and len(calls) == first
        renderer.set_view(View(rotation=rotation_matrix(0, 12, 0), zoom=4.0))
        renderer.render_frame()
        assert len(calls) == 2 * first
    finally:
        renderer.release()


def test_pixel_centres():
    """A box holds a pixel centre i + 0.5 only if it reaches one (margin aside)."""
    first, last = culling._centres(np.array([-1.0, -1.0 + 0.3 / 32, 0.9]),
                                   np.array([-1.0 + 0.4 / 32, -1.0 + 0.6 / 32, 2.0]), 64)
    # in pixels, box 0: 0..0.4 (no centre); box 1: 0.3..0.6 (centre 0.5); box 2: 60.8 on, off the edge
    assert first[0] > last[0]
    assert (first[1], last[1]) == (0, 0)
    assert (first[2], last[2]) == (61, 63)


def test_culling_is_skipped_where_it_keeps_almost_everything(gl_ctx, hemoglobin):
    """A whole molecule at full size keeps most instances: after one test at that
    projection and size, turning the view draws the full groups without testing."""
    renderer = Renderer(gl_ctx, hemoglobin, load_style("default"), size=(320, 240))
    try:
        renderer._drawables.use_prepass = False
        # framing fixed as the window fixes it: turning keeps the projection
        start = renderer.resolved_view(View(rotation=rotation_matrix(0, 10, 0)))
        renderer.set_view(start)
        renderer.render_frame()
        total, drawn = renderer._culling.drawn()
        assert drawn > culling.WORTH_KEEPING_AT_MOST * total
        renderer.set_view(replace(start, rotation=rotation_matrix(0, 14, 0)))
        renderer.render_frame()
        assert renderer._culling._skipped and renderer._culling.drawn() == (total, total)
        renderer.set_view(replace(start, rotation=rotation_matrix(0, 14, 0), zoom=4.0))
        renderer.render_frame()       # a new projection tests again: the frustum cuts it
        assert renderer._culling.drawn()[1] < 0.5 * total
    finally:
        renderer.release()
