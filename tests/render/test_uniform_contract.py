"""Every active uniform of every compiled program is one its declaration knows.

A uniform the shader reads but nobody declares would silently stay zero; this
catches a renamed property or a forgotten upload (cf. Mol*'s checkActiveUniforms).
"""
import moderngl
import pytest

from molstyle.render.postchain import FULLSCREEN, POST_UNIFORMS
from molstyle.render.programs import ProgramCache
from molstyle.render.scene import SCENE_UNIFORMS
from molstyle.render.variants import program_variants
from molstyle.shading.registry import OBJECT, registry

try:  # shadows add their own scene uniforms once they exist
    from molstyle.render.shadows import SHADOW_UNIFORMS
except ImportError:
    SHADOW_UNIFORMS = frozenset()

SHADERS = sorted(registry().values(), key=lambda s: s.name)


def active_uniforms(program):
    names = set()
    for name in program:
        if isinstance(program[name], moderngl.Uniform):
            names.add(name.split("[")[0])
    return names


def declared(shader):
    return {prop.uniform_name for prop in shader.properties().values() if prop.uniform}


@pytest.mark.parametrize("shader", SHADERS, ids=[s.name for s in SHADERS])
def test_active_uniforms_are_declared(gl_ctx, shader):
    cache = ProgramCache(gl_ctx)
    variants = [v for v in program_variants()
                if (shader.kind == OBJECT and v[2].get("SHADING") == f'"{shader.glsl}"')
                or (shader.kind != OBJECT and v[0] == FULLSCREEN and v[1] in shader.glsl)]
    variants += list(getattr(shader, "extra_programs", ()))
    assert variants, f"{shader.name} builds no program"
    known = declared(shader) | set(getattr(shader, "internal_uniforms", ()))
    known |= (SCENE_UNIFORMS | SHADOW_UNIFORMS) if shader.kind == OBJECT else POST_UNIFORMS
    for vertex, fragment, defines in variants:
        program = cache.get(vertex, fragment, defines)
        unknown = {u for u in active_uniforms(program) if not u.startswith("t_")} - known
        assert not unknown, f"{vertex}+{fragment}: undeclared uniforms {sorted(unknown)}"
    cache.release()


def test_every_declared_uniform_is_read(gl_ctx):
    """The reverse: a declared uniform property that no program reads is dead."""
    cache = ProgramCache(gl_ctx)
    read = set()
    for vertex, fragment, defines in program_variants():
        read |= active_uniforms(cache.get(vertex, fragment, defines))
    for shader in SHADERS:
        for prop in shader.properties().values():
            if prop.uniform:
                assert prop.uniform_name in read, f"{shader.name}.{prop.name} is declared as a uniform but no shader reads it"
    cache.release()
