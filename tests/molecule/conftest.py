"""Where the sample molecules are: bundled ones in molecules/, all in ../shared/molecules."""
from pathlib import Path

import pytest

from molstyle.resources import molecules_dir

REPO_ROOT = Path(__file__).resolve().parents[2]
SHARED_MOLECULES = REPO_ROOT.parent / "shared" / "molecules"


@pytest.fixture(scope="session")
def shared() -> Path:
    """The full sample set; the tests need it, so its absence is a failure, not a skip."""
    if not (SHARED_MOLECULES / "SOURCES.md").is_file():
        pytest.fail(f"sample molecules missing: expected them in {SHARED_MOLECULES}")
    return SHARED_MOLECULES


@pytest.fixture(scope="session")
def bundled() -> Path:
    return molecules_dir()
