"""bench/ratio_floor.py: each style's floors are what they say (no timing limits)."""
import numpy as np

from bench import ratio_floor
from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.shading.registry import OBJECT, registry
from molstyle.style.loader import load_style_data
from tests.conftest import REPO

SIZE = (160, 120)
WATER = REPO / "molecules" / "water.xyz"


def test_every_style_has_its_floors():
    assert list(ratio_floor.variants("education")) == [
        "education", "education:copy-edge", "education:phong", "education:no-shadow", "education:floor"]
    assert list(ratio_floor.variants("advertisement")) == [
        "advertisement", "advertisement:copy-occlusion", "advertisement:copy-focus", "advertisement:copy-post",
        "advertisement:phong", "advertisement:no-shadow", "advertisement:floor"]
    assert list(ratio_floor.variants("scientific")) == ["scientific", "scientific:phong", "scientific:floor"]
    floor, copies = ratio_floor.variants("advertisement")["advertisement:floor"]
    assert copies == ("occlusion", "focus")
    assert all(light["shadow"] == "none" for light in floor["lights"])
    assert {s["shader"] for s in floor["shaders"] if registry()[s["shader"]].kind == OBJECT} == {"default"}


def test_a_post_effect_reduced_to_a_copy_leaves_the_scene_as_drawn(gl_ctx):
    """education:copy-edge is education without its edges, pixel for pixel."""
    molecule = read_molecule(WATER)
    data, copies = ratio_floor.variants("education")["education:copy-edge"]
    copied = ratio_floor.make(gl_ctx, molecule, data, copies, SIZE, "copy")
    plain_data = {**data, "mapping": {**data["mapping"], "post_effects": []}}
    plain = Renderer(gl_ctx, molecule, load_style_data(plain_data, name="plain"), size=SIZE)
    edged = ratio_floor.make(gl_ctx, molecule, data, (), SIZE, "edged")
    images = [r.render_image().astype(int) for r in (copied, plain, edged)]
    assert np.array_equal(images[0], images[1])
    assert np.abs(images[2] - images[1]).max() > 100, "the edge pass draws no edges here: the test shows nothing"
    for r in (copied, plain, edged):
        r.release()


def test_one_run_measures_default_beside_every_variant(gl_ctx):
    times = ratio_floor.measure(gl_ctx, read_molecule(WATER), ["scientific"], SIZE, frames=2, warmup=0)
    assert list(times) == ["default", "scientific", "scientific:phong", "scientific:floor"]
    assert all(len(v) == 2 and min(v) > 0 for v in times.values())
