"""Golden-image comparison: exact on the rasteriser the goldens were made on.

tests/golden/RENDERER.txt holds the GL renderer string (renderer / version) of
the context that made the references: Mesa llvmpipe as CI installs it. On that
renderer every pixel must match. Elsewhere (another Mesa or LLVM, a GPU) a
tolerance applies: at most `max_bad_fraction` of the pixels may differ by more
than `threshold` levels. A failing run writes actual, expected and a magnified
diff to tests/_failures/ and names them. `pytest --regen-golden` rewrites the
references and the renderer string (look at them before committing).
"""
from pathlib import Path
from typing import Optional

import numpy as np
from PIL import Image

GOLDEN = Path(__file__).resolve().parent / "golden"
FAILURES = Path(__file__).resolve().parent / "_failures"
RENDERER_FILE = GOLDEN / "RENDERER.txt"


def current_renderer() -> str:
    from molstyle.render.context import headless_context, renderer_name
    return renderer_name(headless_context())


def recorded_renderer() -> Optional[str]:
    return RENDERER_FILE.read_text().strip() if RENDERER_FILE.exists() else None


def check_golden(image: np.ndarray, name: str, regen: bool, threshold: int = 24,
                 max_bad_fraction: float = 0.002, renderer: Optional[str] = None) -> None:
    """`renderer`: the GL renderer string that drew `image` (default: the headless context's)."""
    renderer = renderer or current_renderer()
    path = GOLDEN / f"{name}.png"
    if regen:
        GOLDEN.mkdir(exist_ok=True)
        Image.fromarray(image).save(path)
        RENDERER_FILE.write_text(renderer + "\n")
        return
    assert path.exists(), f"no golden image {path.name}: run pytest --regen-golden and review it"
    expected = np.asarray(Image.open(path).convert("RGB"))
    assert expected.shape == image.shape, f"{name}: size {image.shape} != golden {expected.shape}"
    diff = np.abs(image.astype(int) - expected.astype(int)).max(axis=2)
    exact = renderer == recorded_renderer()
    if exact:
        bad, allowed, what = int((diff > 0).sum()), 0, "differ (exact: same renderer as the goldens)"
    else:
        bad, allowed = int((diff > threshold).sum()), int(max_bad_fraction * diff.size)
        what = f"differ by more than {threshold} (renderer {renderer!r} is not {recorded_renderer()!r})"
    if bad > allowed:
        FAILURES.mkdir(exist_ok=True)
        Image.fromarray(image).save(FAILURES / f"{name}.actual.png")
        Image.fromarray(expected).save(FAILURES / f"{name}.expected.png")
        magnified = np.clip(diff * 8, 0, 255).astype(np.uint8)
        Image.fromarray(magnified).save(FAILURES / f"{name}.diff.png")
        raise AssertionError(f"{name}: {bad} pixels {what}, largest difference {int(diff.max())}, "
                             f"allowed {allowed}; see {FAILURES}/{name}.{{actual,expected,diff}}.png")
