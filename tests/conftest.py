"""Shared test fixtures: repository paths, the headless GL context, golden images."""
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
BUNDLED_MOLECULES = REPO / "molecules"


def pytest_addoption(parser):
    parser.addoption("--regen-golden", action="store_true", default=False,
                     help="rewrite the golden images from this run (review them by eye before committing)")


@pytest.fixture(scope="session")
def regen_golden(request):
    return request.config.getoption("--regen-golden")


@pytest.fixture
def gl_ctx():
    """The process's headless EGL context, current for this test (a window test may
    have made its own current before). No EGL is a failure, not a skip."""
    from molstyle.render.context import headless_context
    return headless_context()
