"""The GLSL preprocessor: includes, defines, #line bookkeeping, error places."""
import pytest

from molstyle.errors import MolstyleError
from molstyle.render.glsl import preprocess


def write(root, name, text):
    path = root / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_version_first_then_defines(tmp_path):
    write(tmp_path, "a.frag", "#version 300 es\nvoid main() {}\n")
    source = preprocess(tmp_path, "a.frag", {"STEPS": 4, "FLAG": True, "OFF": False})
    lines = source.text.splitlines()
    assert lines[0] == "#version 300 es"
    assert "#define STEPS 4" in lines and "#define FLAG" in lines
    assert not any("OFF" in line for line in lines)
    assert source.text.count("#version") == 1


def test_include_expands_once_with_line_markers(tmp_path):
    write(tmp_path, "lib/x.glsl", "float x() { return 1.0; }\n")
    write(tmp_path, "a.frag", '#version 300 es\n#include "lib/x.glsl"\n#include "lib/x.glsl"\nvoid main() {}\n')
    source = preprocess(tmp_path, "a.frag")
    assert source.text.count("float x()") == 1
    assert source.files == ("a.frag", "lib/x.glsl")
    assert "#line 1 1" in source.text and "#line 3 0" in source.text


def test_include_cycle_is_harmless(tmp_path):
    write(tmp_path, "a.glsl", '#include "b.glsl"\nfloat a;\n')
    write(tmp_path, "b.glsl", '#include "a.glsl"\nfloat b;\n')
    source = preprocess(tmp_path, "a.glsl")
    assert source.text.count("float a;") == 1 and source.text.count("float b;") == 1


def test_include_by_define(tmp_path):
    write(tmp_path, "shade/one.glsl", "vec3 shade() { return vec3(1.0); }\n")
    write(tmp_path, "a.frag", "#version 300 es\n#include SHADING\n")
    source = preprocess(tmp_path, "a.frag", {"SHADING": '"shade/one.glsl"'})
    assert "vec3 shade()" in source.text


def test_include_by_missing_define_names_file_and_line(tmp_path):
    write(tmp_path, "a.frag", "#version 300 es\n\n#include SHADING\n")
    with pytest.raises(MolstyleError, match=r"a\.frag:3: #include SHADING"):
        preprocess(tmp_path, "a.frag")


def test_missing_include_is_one_error(tmp_path):
    write(tmp_path, "a.frag", '#include "nope.glsl"\n')
    with pytest.raises(MolstyleError, match="nope.glsl"):
        preprocess(tmp_path, "a.frag")


def test_explain_maps_source_numbers_to_files(tmp_path):
    write(tmp_path, "lib/x.glsl", "float x;\n")
    write(tmp_path, "a.frag", '#include "lib/x.glsl"\n')
    source = preprocess(tmp_path, "a.frag")
    assert source.explain("ERROR: 1:7: 'foo' : undeclared") == "ERROR: lib/x.glsl:7: 'foo' : undeclared"
