"""Imports every shader module in this package so that each registers itself.

A new shader is a new module here (plus its GLSL and tests); nothing to list.
"""
import importlib
import pkgutil

import molstyle.shading as _package

_INFRASTRUCTURE = {"builtin", "properties", "registry"}

for _info in pkgutil.iter_modules(_package.__path__):
    if _info.name not in _INFRASTRUCTURE and not _info.name.startswith("_"):
        importlib.import_module(f"{_package.__name__}.{_info.name}")
