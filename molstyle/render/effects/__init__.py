"""The GL side of the post effects: one module per effect, registered by the name
its declaration (molstyle/shading/) has in the stylesheet.

An effect is a declaration module in molstyle/shading/ (properties, no GL), a
pass module here, its GLSL files and tests; the renderer core lists none of them.
A pass module defines an EffectPass subclass under @register_pass("<name>"); the
post chain (render/postchain.py) makes one object per stylesheet instance and
calls `run(post, properties)` once a frame with a PostFrame.
"""
import importlib
import pkgutil
from types import MappingProxyType
from typing import Dict, Mapping, Type

from molstyle.shading.registry import POST, Shader, registry


class EffectPass:
    """The passes of one post effect. `glsl`: its fragment shaders (validated and
    contract-tested without being listed anywhere else); `internal_uniforms`: the
    uniforms its passes set themselves (a blur direction, say), beside the declared
    properties and the post frame's common ones; `glsl_variants`: the defines they
    compile in besides (validated too)."""

    name = ""                                   # set by register_pass
    declaration: Type[Shader] = Shader          # the declared effect, set by register_pass
    glsl: tuple = ()
    # (fragment, defines) the passes also compile over the full-screen triangle, or (vertex,
    # fragment, defines) over their own geometry (render/variants.py validates them as GLSL ES 3.00)
    glsl_variants: tuple = ()
    internal_uniforms: frozenset = frozenset()

    def uniforms(self, properties) -> Dict[str, object]:
        return self.declaration.uniforms(properties)

    def run(self, post, properties) -> None:
        raise NotImplementedError(f"post effect {self.name!r} has no run()")

    def reach(self, post, properties):
        """How many pixels beyond the pixels it is given changed (the scene's
        molecule, or the effects' before it) this effect can change, or None
        for anywhere: it then runs on the whole screen (render/region.py)."""
        return None

    def release(self) -> None:
        """Free GL objects this pass created itself (scratch targets are the chain's)."""


_PASSES: Dict[str, Type[EffectPass]] = {}


def register_pass(name: str):
    def decorate(cls):
        declaration = registry().get(name)
        if declaration is None or declaration.kind != POST:
            raise ValueError(f"{cls.__name__}: no post effect {name!r} is declared in molstyle/shading/")
        if name in _PASSES:
            raise ValueError(f"post effect {name!r} has two passes")
        cls.name, cls.declaration = name, declaration
        _PASSES[name] = cls
        return cls
    return decorate


def effect_passes() -> Mapping[str, Type[EffectPass]]:
    """Every registered effect pass, after importing this package's modules."""
    for info in pkgutil.iter_modules(__path__):
        if not info.name.startswith("_"):
            importlib.import_module(f"{__name__}.{info.name}")
    return MappingProxyType(_PASSES)


def effect_pass(name: str) -> Type[EffectPass]:
    passes = effect_passes()
    if name not in passes:
        raise KeyError(f"post effect {name!r} is declared but has no pass in molstyle/render/effects/")
    return passes[name]
