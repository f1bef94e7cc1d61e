"""Every (vertex, fragment, defines) program the renderer can build.

The shader validation test runs glslangValidator over each of them, so a new
shader or post effect is checked as GLSL ES 3.00 without being listed anywhere.
"""
from typing import Dict, Iterator, Tuple

from molstyle.render.cartoon import MESH_HULL_PROGRAM, MESH_SHADOW_PROGRAM, MESH_VERTEX
from molstyle.render.effects import effect_passes
from molstyle.render.impostors import (IMPOSTOR_FRAGMENT, IMPOSTOR_GAP_PROGRAMS, IMPOSTOR_HULL_PROGRAMS,
                                       IMPOSTOR_SHADOW_PROGRAMS, SPHERE_IMPOSTOR_VERTEX, TESTED, impostor_program_variants)
from molstyle.render.postchain import FULLSCREEN
from molstyle.render.scene import (CYLINDER_VERTEX, HULL_PROGRAMS, SCENE_FRAGMENT, SHADOW_PROGRAMS,
                                   SPHERE_VERTEX)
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


def object_variants(glsl: str) -> Iterator[Variant]:
    """The scene programs of one object shader (its shading-function file)."""
    yield SPHERE_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"'}
    yield CYLINDER_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"', "CONNECTOR": True}
    yield MESH_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"'}
    yield from impostor_program_variants(glsl)
    # fewer shadow maps than samplers (scene.scene_defines): none, and one
    for maps in (0, 1):
        yield SPHERE_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"', "SHADOW_MAPS": maps}
        yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{glsl}"', "SHADOW_MAPS": maps, **TESTED}
    # no rim light (scene.scene_defines): its code left out
    yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{glsl}"', "NO_RIM": True, **TESTED}
    yield CYLINDER_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"', "CONNECTOR": True, "NO_RIM": True}
    # the style's light count compiled in (scene.scene_defines): one light, and two
    for lights in (1, 2):
        yield SPHERE_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT, {"SHADING": f'"{glsl}"', "SHADOW_MAPS": 0,
                                                          "LIGHT_COUNT": lights, "DIRECTIONAL_LIGHTS": True, **TESTED}
        yield CYLINDER_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"', "CONNECTOR": True, "LIGHT_COUNT": lights}
        yield MESH_VERTEX, SCENE_FRAGMENT, {"SHADING": f'"{glsl}"', "SHADOW_MAPS": 0, "LIGHT_COUNT": lights}


def effect_variants(name: str) -> Iterator[Variant]:
    """The full-screen programs of one post effect's passes."""
    effect = effect_passes()[name]
    for fragment in effect.glsl:
        yield FULLSCREEN, fragment, {}
    for variant in effect.glsl_variants:   # (fragment, defines), or (vertex, fragment, defines)
        yield variant if len(variant) == 3 else (FULLSCREEN, *variant)


# the renderer's own passes, whatever the style: shadows, hulls, anti-aliasing
# (antialias.py, accumulate.py), the final copy
RENDERER_VARIANTS = (*SHADOW_PROGRAMS, *IMPOSTOR_SHADOW_PROGRAMS, *HULL_PROGRAMS,
                     *IMPOSTOR_HULL_PROGRAMS, *IMPOSTOR_GAP_PROGRAMS, (FULLSCREEN, "post/copy.frag", {}),
                     (FULLSCREEN, "post/fxaa.frag", {}), (FULLSCREEN, "post/upscale.frag", {}),
                     (FULLSCREEN, "post/upscale_pack.frag", {}),
                     (FULLSCREEN, "post/accumulate.frag", {}),
                     (FULLSCREEN, "post/accumulate_present.frag", {}))
# the cartoon's (render/cartoon.py): its shadow and hull passes
CARTOON_VARIANTS = (MESH_SHADOW_PROGRAM, MESH_HULL_PROGRAM)


def _all_variants() -> Iterator[Variant]:
    for shader in registry().values():
        if shader.kind == OBJECT:
            yield from object_variants(shader.glsl)
        else:
            yield from effect_variants(shader.name)
    yield from RENDERER_VARIANTS
    yield from CARTOON_VARIANTS
