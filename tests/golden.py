"""Golden-image comparison with a tolerance, and diagnostics when it fails.

Images are compared by counting pixels whose largest channel difference exceeds
`threshold`; a few anti-aliasing pixels may move between driver versions. A
failing run writes actual, expected and a magnified diff to tests/_failures/.
`pytest --regen-golden` rewrites the references (look at them before committing).
"""
from pathlib import Path

import numpy as np
from PIL import Image

GOLDEN = Path(__file__).resolve().parent / "golden"
FAILURES = Path(__file__).resolve().parent / "_failures"


def check_golden(image: np.ndarray, name: str, regen: bool, threshold: int = 24,
                 max_bad_fraction: float = 0.002) -> None:
    path = GOLDEN / f"{name}.png"
    if regen:
        GOLDEN.mkdir(exist_ok=True)
        Image.fromarray(image).save(path)
        return
    assert path.exists(), f"no golden image {path.name}: run pytest --regen-golden and review it"
    expected = np.asarray(Image.open(path).convert("RGB"))
    assert expected.shape == image.shape, f"{name}: size {image.shape} != golden {expected.shape}"
    diff = np.abs(image.astype(int) - expected.astype(int)).max(axis=2)
    bad = int((diff > threshold).sum())
    allowed = int(max_bad_fraction * diff.size)
    if bad > allowed:
        FAILURES.mkdir(exist_ok=True)
        Image.fromarray(image).save(FAILURES / f"{name}.actual.png")
        Image.fromarray(expected).save(FAILURES / f"{name}.expected.png")
        magnified = np.clip(diff * 8, 0, 255).astype(np.uint8)
        Image.fromarray(magnified).save(FAILURES / f"{name}.diff.png")
        raise AssertionError(f"{name}: {bad} pixels differ by more than {threshold} "
                             f"(allowed {allowed}); see {FAILURES}/{name}.*.png")
