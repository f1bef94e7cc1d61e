"""Golden images of the comic styles: C60 and anthracene in the three `education` styles."""
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.golden import check_golden
from tests.scenes import foreground

SIZE = (256, 192)
STYLES = ("education", "education-dot", "education-hull")
CASES = [(m, s) for m in ("c60.xyz", "anthracene.xyz") for s in STYLES]


def molecule_path(name):
    return BUNDLED_MOLECULES / name


@pytest.mark.parametrize("molecule,style", CASES)
def test_golden(gl_ctx, regen_golden, molecule, style):
    image = render_array(read_molecule(molecule_path(molecule)), load_style(style),
                         size=SIZE, angles=(20, 30, 0), ctx=gl_ctx)
    assert 0.05 < foreground(image).mean() < 0.9
    # every comic style draws black outlines
    assert (image.max(axis=2) < 40).sum() > 100
    check_golden(image, f"{molecule.split('.')[0]}_{style}", regen_golden)
