"""Every program the renderer can build is valid GLSL ES 3.00 (glslangValidator).

This is the check that keeps the shaders portable to OpenGL ES 3.0 phones; the
desktop driver alone accepts things ES does not. A missing validator fails.
"""
import shutil
import subprocess

import pytest

from molstyle.render.glsl import preprocess
from molstyle.editor.programs import PROGRAMS as EDITOR_PROGRAMS
from molstyle.render.variants import program_variants
from molstyle.resources import shaders_dir

VALIDATOR = shutil.which("glslangValidator")
VARIANTS = list(program_variants()) + list(EDITOR_PROGRAMS)   # the front ends' own: the editor's


def test_validator_is_installed():
    assert VALIDATOR, "glslangValidator not found: apt-get install glslang-tools"


def test_every_shader_file_is_used():
    used = set()
    for vertex, fragment, defines in VARIANTS:
        used |= set(preprocess(shaders_dir(), vertex, {**defines, "VERTEX_SHADER": True}).files)
        used |= set(preprocess(shaders_dir(), fragment, {**defines, "FRAGMENT_SHADER": True}).files)
    on_disk = {str(p.relative_to(shaders_dir())) for p in shaders_dir().rglob("*")
               if p.suffix in (".glsl", ".vert", ".frag")}
    assert on_disk - used == set(), "shader files no program uses"


@pytest.mark.parametrize("vertex,fragment,defines", VARIANTS,
                         ids=[f"{v}+{f}+{','.join(sorted(d))}" for v, f, d in VARIANTS])
def test_glsl_es_300(tmp_path, vertex, fragment, defines):
    assert VALIDATOR, "glslangValidator not found: apt-get install glslang-tools"
    for path, stage, flag in ((vertex, "vert", "VERTEX_SHADER"), (fragment, "frag", "FRAGMENT_SHADER")):
        source = preprocess(shaders_dir(), path, {**defines, flag: True})
        assert source.text.startswith("#version 300 es\n")
        target = tmp_path / f"program.{stage}"
        target.write_text(source.text)
        result = subprocess.run([VALIDATOR, str(target)], capture_output=True, text=True)
        assert result.returncode == 0, source.explain(result.stdout + result.stderr)
