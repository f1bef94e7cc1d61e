"""`molview render` bad input: one line on stderr naming the problem, exit 2."""
import subprocess
import sys

import pytest

from molstyle.cli.main import main
from tests.conftest import REPO

WATER = str(REPO / "molecules" / "water.xyz")


@pytest.mark.parametrize("args,expected", [
    (["--size", "0x10"], "--size '0x10'"),
    (["--size", "big"], "--size 'big'"),
    (["--size", "100000x100"], "--size '100000x100'"),
    (["--style", "eduction"], "did you mean \"education\""),
    (["--view", "a,b"], "--view 'a,b'"),
    (["--frame", "5"], "--frame 5"),
])
def test_bad_arguments(tmp_path, capsys, args, expected):
    code = main(["render", *args, "-o", str(tmp_path / "x.png"), WATER])
    err = capsys.readouterr().err
    assert code == 2
    assert expected in err and err.count("\n") == 1 and err.startswith("molview: error:")


def test_output_must_be_png(tmp_path, capsys):
    assert main(["render", "-o", str(tmp_path / "x.jpg"), WATER]) == 2
    assert ".png" in capsys.readouterr().err


def test_missing_output_folder(tmp_path, capsys):
    assert main(["render", "-o", str(tmp_path / "no" / "x.png"), WATER]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_unreadable_molecule_in_a_real_process(tmp_path):
    bad = tmp_path / "bad.xyz"
    bad.write_text("3\n\nO 0 0\n")
    result = subprocess.run([sys.executable, "-m", "molstyle", "render", "-o", str(tmp_path / "x.png"), str(bad)],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stderr.count("\n") == 1 and "bad.xyz" in result.stderr


def test_supersample_out_of_range(tmp_path, capsys):
    assert main(["render", "--supersample", "0", "-o", str(tmp_path / "x.png"), WATER]) == 2
    assert "--supersample 0" in capsys.readouterr().err


def test_library_warnings_are_one_molview_line(tmp_path):
    style = tmp_path / "inside.json"
    style.write_text('{"lights": [{"type": "point", "position": [0, 0, 0], "shadow": "hard"}]}')
    result = subprocess.run([sys.executable, "-m", "molstyle", "render", "--size", "64x48", "--style",
                             str(style), "-o", str(tmp_path / "x.png"), WATER],
                            capture_output=True, text=True)
    assert result.returncode == 0
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("molview: warning: point light")
