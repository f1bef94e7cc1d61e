"""tests/golden.py itself: exact on the recorded renderer, a tolerance elsewhere,
the failure images kept."""
import numpy as np
import pytest
from PIL import Image

from tests import golden

NAME = "4hhb_default"


@pytest.fixture
def reference():
    return np.asarray(Image.open(golden.GOLDEN / f"{NAME}.png").convert("RGB")).copy()


def test_the_goldens_record_the_renderer_they_were_made_on():
    recorded = golden.recorded_renderer()
    assert recorded and "llvmpipe" in recorded, recorded


def test_one_pixel_off_by_one_fails_on_the_recorded_renderer(reference, tmp_path, monkeypatch):
    monkeypatch.setattr(golden, "FAILURES", tmp_path)
    changed = reference.copy()
    changed[10, 10, 0] ^= 1
    with pytest.raises(AssertionError, match="1 pixels differ"):
        golden.check_golden(changed, NAME, regen=False, renderer=golden.recorded_renderer())
    for kind in ("actual", "expected", "diff"):
        assert (tmp_path / f"{NAME}.{kind}.png").exists()
    golden.check_golden(reference, NAME, regen=False, renderer=golden.recorded_renderer())


def test_another_renderer_gets_the_tolerance(reference, tmp_path, monkeypatch):
    monkeypatch.setattr(golden, "FAILURES", tmp_path)
    changed = reference.copy()
    changed[:20, :20] = np.clip(changed[:20, :20].astype(int) + 10, 0, 255)   # small, anti-aliasing-like
    golden.check_golden(changed, NAME, regen=False, renderer="Some GPU / 4.6")
    changed[:60, :60] = 255 - changed[:60, :60]                               # a real change
    with pytest.raises(AssertionError, match="is not"):
        golden.check_golden(changed, NAME, regen=False, renderer="Some GPU / 4.6")
