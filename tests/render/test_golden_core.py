"""Golden images of the renderer core: caffeine and 4HHB in `default` and `scientific`."""
import numpy as np
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.golden import check_golden
from tests.scenes import foreground

SIZE = (256, 192)
CASES = [(m, s) for m in ("caffeine.xyz", "4hhb.pdb") for s in ("default", "scientific")]


@pytest.mark.parametrize("molecule,style", CASES)
def test_golden(gl_ctx, regen_golden, molecule, style):
    image = render_array(read_molecule(BUNDLED_MOLECULES / molecule), load_style(style),
                         size=SIZE, angles=(20, 30, 0), ctx=gl_ctx)
    assert 0.05 < foreground(image).mean() < 0.9
    check_golden(image, f"{molecule.split('.')[0]}_{style}", regen_golden)


def test_caffeine_oxygens_are_red(gl_ctx):
    image = render_array(read_molecule(BUNDLED_MOLECULES / "caffeine.xyz"), load_style("default"),
                         size=SIZE, ctx=gl_ctx)
    px = image.reshape(-1, 3).astype(int)
    red = (px[:, 0] > 150) & (px[:, 1] < 90) & (px[:, 2] < 90)
    # two oxygen balls of radius ~8 px at this size cover well over 100 pixels
    assert red.sum() > 100


def test_render_command_writes_the_png(tmp_path):
    from molstyle.cli.main import main
    out = tmp_path / "c.png"
    assert main(["render", "--size", "64x48", "-o", str(out), str(BUNDLED_MOLECULES / "water.xyz")]) == 0
    from PIL import Image
    image = np.asarray(Image.open(out))
    assert image.shape == (48, 64, 3) and foreground(image).any()
