"""Golden images of the photographic `advertisement` style (SSAO, DoF, soft shadows)."""
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.golden import check_golden
from tests.scenes import foreground

SIZE = (256, 192)


def molecule_path(name):
    if not (BUNDLED_MOLECULES / name).exists():
        pytest.fail(f"sample molecule {name} not found in {BUNDLED_MOLECULES}")
    return BUNDLED_MOLECULES / name


@pytest.mark.parametrize("golden,filename", [("mg_advertisement", "mg_hcp_4x4x3.extxyz"),
                                             ("4hhb_advertisement", "4hhb.pdb")])
def test_advertisement_golden(gl_ctx, regen_golden, golden, filename):
    style = load_style("advertisement")
    renderer = Renderer(gl_ctx, read_molecule(molecule_path(filename)), style, size=SIZE)
    image = renderer.render_image()
    assert len(renderer.shadows.maps) == 1, "the advertisement key light casts a shadow"
    renderer.release()
    mask = foreground(image, style.camera.bgcolor)
    assert 0.05 < mask.mean() < 0.95, "blank or full image"
    check_golden(image, golden, regen_golden)
