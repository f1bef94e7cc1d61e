"""Golden images of the cartoon: crambin (two helices, a two-stranded sheet) and
haemoglobin (four helical chains, hemes as ball-and-stick), in the built-in
`default` (its protein rule) and `illustrative` styles."""
import pytest

from molstyle.molecule import read_molecule
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES
from tests.golden import check_golden
from tests.scenes import foreground

SIZE = (256, 192)
CASES = [("1crn.pdb", "default"), ("4hhb.pdb", "default"), ("1crn.pdb", "illustrative"),
         ("4hhb.pdb", "illustrative")]


@pytest.mark.parametrize("molecule,style", CASES)
def test_cartoon_golden(gl_ctx, regen_golden, molecule, style):
    image = render_array(read_molecule(BUNDLED_MOLECULES / molecule), load_style(style),
                         size=SIZE, angles=(20, 30, 0), ctx=gl_ctx)
    assert 0.05 < foreground(image).mean() < 0.9
    check_golden(image, f"{molecule.split('.')[0]}_cartoon_{style}", regen_golden)
