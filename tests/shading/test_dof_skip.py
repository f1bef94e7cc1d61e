"""dofPost leaves out a layer no pixel falls in (issue 15: the pass costs what the
picture needs): C60 in focus from its front has no near layer, a molecule in front
of the focus no far one, and leaving them out changes no pixel by more than the
8-bit rounding of the premultiplied layer it leaves out (a few levels where its
coverage is small)."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.effects import dof
from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.shading.test_quality_dof import with_dof

SIZE = (320, 240)


def defines_used(gl_ctx, molecule, style):
    chosen = []
    original = dof.layer_defines

    def spy(post, layers):
        chosen.append(original(post, layers))
        return chosen[-1]
    dof.layer_defines = spy
    try:
        renderer = Renderer(gl_ctx, molecule, style, size=SIZE)
        image = renderer.render_image()
        renderer.release()
    finally:
        dof.layer_defines = original
    return chosen[-1], image


def everything(post, layers, original=dof.layer_defines):
    return {k: v for k, v in original(post, layers).items() if not k.startswith("DOF_NO_")}


@pytest.mark.parametrize("name, properties, left_out", [
    ("c60.xyz", {}, "DOF_NO_NEAR"),                                     # autofocus on the front
    ("caffeine.xyz", {"autofocus": False, "layers": [0.0, 0.0, 1.0, 1.0]}, "DOF_NO_FAR"),
    ("water.xyz", {"autofocus": False, "layers": [0.0, 0.0, 1.0, 1.0]}, "DOF_NO_NEAR")])
def test_a_layer_without_pixels_is_left_out_and_changes_nothing(gl_ctx, monkeypatch, name, properties,
                                                              left_out):
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    style = with_dof(load_style("advertisement"), **properties)
    chosen, skipped = defines_used(gl_ctx, molecule, style)
    assert left_out in chosen, chosen
    monkeypatch.setattr(dof, "layer_defines", everything)
    full = render_array(molecule, style, size=SIZE, ctx=gl_ctx)
    change = np.abs(skipped.astype(int) - full.astype(int))
    assert change.max() <= 4, f"leaving the layer out changes a pixel by {change.max()}"


def test_near_and_far_atoms_keep_both_layers(gl_ctx):
    molecule = read_molecule(BUNDLED_MOLECULES / "c60.xyz")
    style = with_dof(load_style("advertisement"), autofocus=False, layers=[0.3, 0.4, 0.6, 0.7])
    chosen, _ = defines_used(gl_ctx, molecule, style)
    assert "DOF_NO_NEAR" not in chosen and "DOF_NO_FAR" not in chosen, chosen


def test_a_left_out_layer_gets_no_render_target(gl_ctx, monkeypatch):
    """C60 focused on its front (no near layer, one radius): the split and both
    blur passes write the far layer only, the split its per-pixel weights beside
    it and no radius (post/dof_targets.glsl)."""
    from molstyle.render.postchain import Scratch
    counts = {}
    original = Scratch.get_many

    def spy(self, key, size, count, *args, **kwargs):
        counts[key] = count
        return original(self, key, size, count, *args, **kwargs)
    monkeypatch.setattr(Scratch, "get_many", spy)
    chosen, image = defines_used(gl_ctx, read_molecule(BUNDLED_MOLECULES / "c60.xyz"),
                                 with_dof(load_style("advertisement")))
    assert {"DOF_NO_NEAR", "DOF_ONE_RADIUS"} <= set(chosen), chosen
    assert counts == {"dof-layers": 2, "dof-across": 1, "dof-blurred": 1}, counts


def test_the_blur_compiles_for_its_tap_count(gl_ctx, monkeypatch):
    """The blur's loop runs a compile-time count of taps (post/dof_blur.frag:
    DOF_TAPS), the kernel's length, not up to a uniform over a padded array."""
    from molstyle.render.postchain import PostFrame
    compiled = []
    original = PostFrame.program

    def spy(self, fragment, defines=None):
        if fragment == "post/dof_blur.frag":
            compiled.append(dict(defines or {}))
        return original(self, fragment, defines)
    monkeypatch.setattr(PostFrame, "program", spy)
    defines_used(gl_ctx, read_molecule(BUNDLED_MOLECULES / "c60.xyz"), with_dof(load_style("advertisement")))
    assert compiled and all("DOF_TAPS" in d for d in compiled), compiled
    kernel = dof.blur_kernel(3.3)
    assert len(kernel["u_kernel"]) == 5 and abs(sum(w for _, w in kernel["u_kernel"]) - 1.0) < 1e-6
