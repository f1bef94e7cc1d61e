"""Every active uniform of every compiled program is one its declaration knows.

A uniform the shader reads but nobody declares would silently stay zero; this
catches a renamed property or a forgotten upload (cf. Mol*'s checkActiveUniforms).
"""
import moderngl
import pytest

from molstyle.render.cartoon import MESH_HULL_PROGRAM
from molstyle.render.effects import effect_passes
from molstyle.render.hull import HULL_UNIFORMS
from molstyle.render.impostors import IMPOSTOR_HULL_PROGRAMS
from molstyle.render.postchain import POST_UNIFORMS
from molstyle.render.programs import ProgramCache
from molstyle.render.scene import HULL_PROGRAMS, SCENE_UNIFORMS
from molstyle.render.shadows import SHADOW_UNIFORMS
from molstyle.render.variants import effect_variants, object_variants, program_variants
from molstyle.shading.registry import OBJECT, registry

SHADERS = sorted(registry().values(), key=lambda s: s.name)


def active_uniforms(program):
    names = set()
    for name in program:
        if isinstance(program[name], moderngl.Uniform):
            names.add(name.split("[")[0])
    return names


def declared(shader):
    """The properties' uniforms and those derived from them once per draw (Shader.derive)."""
    return {prop.uniform_name for prop in shader.properties().values() if prop.uniform} | shader.derived_uniforms


@pytest.mark.parametrize("shader", SHADERS, ids=[s.name for s in SHADERS])
def test_active_uniforms_are_declared(gl_ctx, shader):
    cache = ProgramCache(gl_ctx)
    if shader.kind == OBJECT:
        checks = [(v, SCENE_UNIFORMS | SHADOW_UNIFORMS) for v in object_variants(shader.glsl)]
        if "hull_size" in shader.properties():   # the hull pass draws its outline
            checks += [(v, HULL_UNIFORMS) for v in HULL_PROGRAMS + IMPOSTOR_HULL_PROGRAMS
                       + (MESH_HULL_PROGRAM,)]
    else:
        effect = effect_passes()[shader.name]
        checks = [(v, POST_UNIFORMS | effect.internal_uniforms) for v in effect_variants(shader.name)]
    assert checks, f"{shader.name} builds no program"
    for (vertex, fragment, defines), known in checks:
        program = cache.get(vertex, fragment, defines)
        unknown = {u for u in active_uniforms(program) if not u.startswith("t_")} - known - declared(shader)
        assert not unknown, f"{vertex}+{fragment}: undeclared uniforms {sorted(unknown)}"
    cache.release()


def test_every_declared_post_effect_has_a_pass_and_every_pass_a_declaration():
    posts = {name for name, shader in registry().items() if shader.kind != OBJECT}
    assert posts and set(effect_passes()) == posts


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
        for name in shader.derived_uniforms:
            assert name in read, f"{shader.name} derives {name} but no shader reads it"
            assert name in shader.uniforms(shader.defaults()), f"{shader.name} declares {name} but derive() gives none"
    cache.release()
