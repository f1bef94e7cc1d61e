"""Every (vertex, fragment, defines) program the renderer can build.

The shader validation test runs glslangValidator over each of them, so a new
shader or post effect is checked as GLSL ES 3.00 without being listed anywhere.
"""
from typing import Dict, Iterator, Tuple

from molstyle.render.impostors import (IMPOSTOR_HULL_PROGRAMS, IMPOSTOR_SHADOW_PROGRAMS,
                                       impostor_program_variants)
from molstyle.render.postchain import FULLSCREEN
from molstyle.render.scene import CYLINDER_VERTEX, SCENE_FRAGMENT, SPHERE_VERTEX
from molstyle.render.shadows import SHADOW_PROGRAMS
from molstyle.shading.registry import OBJECT, registry

Variant = Tuple[str, str, Dict[str, object]]


def program_variants() -> Iterator[Variant]:
    """Each program once, though several shaders may share one (the hull's, say)."""
    seen = set()
    for variant in _all_variants():
        key = (variant[0], variant[1], tuple(sorted(variant[2].items())))
        if key not in seen:
            seen.add(key)
            yield variant


def _all_variants() -> Iterator[Variant]:
    for shader in registry().values():
        if shader.kind == OBJECT:
            glsl = f'"{shader.glsl}"'
            yield SPHERE_VERTEX, SCENE_FRAGMENT, {"SHADING": glsl}
            yield CYLINDER_VERTEX, SCENE_FRAGMENT, {"SHADING": glsl, "CONNECTOR": True}
            yield from impostor_program_variants(shader.glsl)
        else:
            for fragment in shader.glsl:
                yield FULLSCREEN, fragment, {}
        for extra in getattr(shader, "extra_programs", ()):
            yield extra
    yield from SHADOW_PROGRAMS  # the shadow pass belongs to the renderer, not to a shader
    yield from IMPOSTOR_SHADOW_PROGRAMS
    yield from IMPOSTOR_HULL_PROGRAMS   # (the mesh hull's come with HullOutline's extra_programs)
    yield FULLSCREEN, "post/copy.frag", {}
