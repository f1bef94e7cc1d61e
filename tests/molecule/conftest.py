"""Where the sample molecules are: all of them in molecules/ (the largest gzip-compressed)."""
from pathlib import Path

import pytest

from molstyle.resources import molecules_dir


@pytest.fixture(scope="session")
def shared() -> Path:
    """The full sample set (the shared one, copied into the repository)."""
    return molecules_dir()


@pytest.fixture(scope="session")
def bundled() -> Path:
    return molecules_dir()
