"""Fixtures for the stylesheet tests."""
import json

import pytest


@pytest.fixture
def write(tmp_path):
    """write(name, data) -> path of a stylesheet file (text or dict) in a fresh folder."""
    def write_file(name, data):
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(data if isinstance(data, str) else json.dumps(data, indent=2), encoding="utf-8")
        return path
    return write_file
