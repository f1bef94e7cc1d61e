"""The style commands: validate, styles, shaders, schema; and docs/shaders.md is current."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from molstyle.cli.commands.shaders import markdown
from molstyle.cli.main import main
from molstyle.shading.registry import registry
from molstyle.style.schema import editor_schema
from molstyle.style.sources import builtin_names

from tests.style.style_helpers import at

REPO = Path(__file__).resolve().parents[2]


def test_validate_good_files(write, capsys):
    good = write("good.json", {"camera": {"fov": 40}})
    assert main(["validate", str(good), "education"]) == 0
    out = capsys.readouterr()
    assert out.out.splitlines() == [f"{good}: ok", "education: ok"] and out.err == ""


def test_validate_reports_every_problem_on_its_own_line(write, capsys):
    bad = write("bad.json", '{"camera": {"fov": 1, "bgcolor": "#fff"},\n "lihgts": []}')
    good = write("good.json", {})
    assert main(["validate", str(bad), str(good)]) == 2
    out = capsys.readouterr()
    assert out.err.splitlines() == [
        f'{bad}:1:34: warning: camera.bgcolor: "#fff" read as [255, 255, 255]',
        f"{bad}:1:20: camera.fov: expected a number from 5 to 120, found 1",
        f'{bad}:2:2: lihgts: unknown key "lihgts" (did you mean "lights"?)',
    ]
    assert out.out.splitlines() == [f"{good}: ok"]


def test_validate_warnings_do_not_fail(write, capsys):
    path = write("w.json", {"camera": {"orthographic": "true"}})
    assert main(["validate", str(path)]) == 0
    out = capsys.readouterr()
    assert "warning: camera.orthographic" in out.err and out.out == f"{path}: ok, 1 warning(s)\n"


def test_validate_missing_file(tmp_path, capsys):
    assert main(["validate", str(tmp_path / "none.json")]) == 2
    assert "none.json: no such file" in capsys.readouterr().err


def test_validate_in_a_real_process_prints_one_line_and_no_traceback(write):
    text = '{"shaders": [{"name": "x", "shader": "ton"}]}'
    bad = write("bad.json", text)
    run = subprocess.run([sys.executable, "-m", "molstyle", "validate", str(bad)],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert "Traceback" not in run.stderr
    assert run.stderr.splitlines() == [at(text, '"ton"', source=str(bad)) + ': shaders[0].shader: unknown '
                                       f'shader "ton" (did you mean "toon"?), the shaders are {", ".join(registry())}']


def test_styles_lists_each_built_in_with_its_description(capsys):
    assert main(["styles"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines] == builtin_names()
    assert any(line.startswith("education ") and "toon" in line for line in lines)


def test_shaders_lists_every_shader_and_property(capsys):
    assert main(["shaders"]) == 0
    out = capsys.readouterr().out
    for name, cls in registry().items():
        assert f"{name}  ({'object' if cls.kind == 'object' else 'post'}" in out
        for prop_name, prop in cls.properties().items():
            assert prop_name in out and prop.help in out


def test_shaders_markdown_is_the_committed_page(capsys):
    assert main(["shaders", "--markdown"]) == 0
    assert capsys.readouterr().out == markdown()
    committed = (REPO / "docs" / "shaders.md").read_text(encoding="utf-8")
    assert committed == markdown(), "regenerate it: molview shaders --markdown > docs/shaders.md"


def test_schema_prints_the_schema(capsys):
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == editor_schema()


@pytest.mark.parametrize("command", ["validate", "styles", "shaders", "schema"])
def test_commands_have_help(command, capsys):
    with pytest.raises(SystemExit) as done:
        main([command, "--help"])
    assert done.value.code == 0 and capsys.readouterr().out
