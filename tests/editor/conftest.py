"""The editor's window tests share the window tests' Xvfb."""
from tests.window.conftest import xvfb  # noqa: F401  (a fixture)
