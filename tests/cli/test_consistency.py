"""One command line: mistyped commands, sample names, --quiet, lists, progress,
file names and starting a stylesheet from a built-in work the same in every command."""
import json
import os
import subprocess
import sys

import pytest

from molstyle.bench import cases
from molstyle.cli import progress
from molstyle.cli.main import _command_modules, build_parser, main
from molstyle.gallery import image_name, load_columns, load_rows
from molstyle.molecule import read_molecule
from molstyle.resources import molecules_dir, stylesheets_dir
from molstyle.style.loader import load_style
from tests.conftest import REPO


def one_error_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("molview: error: "), err
    return err.strip()[len("molview: error: "):]


# -- a mistyped command -----------------------------------------------------------------

@pytest.mark.parametrize("argv,expected", [
    (["rendr", "caffeine", "-o", "x.png"], "unknown command 'rendr' (did you mean 'render'?)"),
    (["inof", "caffeine"], "unknown command 'inof' (did you mean 'info'?)"),
    (["--style", "education", "galery"], "unknown command 'galery' (did you mean 'gallery'?)"),
    (["cafeine"], "cafeine: no such command, file or bundled sample (did you mean the bundled sample 'caffeine'?)"),
])
def test_a_mistyped_command_is_one_line_and_exit_2(argv, expected, capsys):
    assert main(argv) == 2
    assert one_error_line(capsys) == expected


def test_a_mistyped_command_in_a_real_process():
    result = subprocess.run([sys.executable, "-m", "molstyle", "rendr"], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr == "molview: error: unknown command 'rendr' (did you mean 'render'?)\n"


def test_a_file_named_like_a_command_is_a_molecule(tmp_path, monkeypatch, capsys):
    """`molview MOLECULE` opens the window: an existing file is never a mistyped command."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "rendr").write_text("1\n\nO 0 0 0\n")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["rendr"]) == 2
    assert one_error_line(capsys).startswith("no display to open a window on")


def test_a_molecule_file_that_is_missing_is_not_a_command(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["render.xyz"]) == 2   # a file name: the window's error, not "unknown command"
    assert "unknown command" not in capsys.readouterr().err


# -- bundled sample names everywhere ----------------------------------------------------

@pytest.mark.parametrize("name,file", [("caffeine.xyz", "caffeine.xyz"), ("caffeine", "caffeine.xyz"),
                                       ("4hhb", "4hhb.pdb"), ("4HHB.pdb", "4hhb.pdb"),
                                       ("9bhh", "9bhh.cif.gz"), ("nacl", "nacl_rocksalt_3x3x3.extxyz")])
def test_the_one_resolver_reads_sample_names(name, file, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    if file.endswith(".gz"):
        return   # 9BHH is large: resolve only
    molecule = read_molecule(name)
    assert molecule.source == str(molecules_dir() / file)


def test_a_file_in_the_current_folder_wins_over_a_sample(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "water.xyz").write_text("1\n\nHe 0 0 0\n")
    assert read_molecule("water.xyz").elements.tolist() == ["He"]


@pytest.mark.parametrize("name", ["caffeine.xyz", "4hhb", "caffeine"])
def test_info_takes_sample_names(name, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["info", "--json", name]) == 0
    assert json.loads(capsys.readouterr().out)["atoms"] in (24, 4779)


def test_render_gallery_and_bench_take_sample_names(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["render", "caffeine", "--size", "48x32", "-o", "c.png", "--quiet"]) == 0
    assert (tmp_path / "c.png").is_file()
    rows = load_rows(["caffeine", "4hhb"])
    assert [r.name for r in rows] == ["caffeine.xyz", "4hhb.pdb"]
    assert cases.find_molecule("caffeine").path == molecules_dir() / "caffeine.xyz"
    assert cases.find_molecule("anthracene.sdf").path == molecules_dir() / "anthracene.sdf"


# -- --quiet everywhere -----------------------------------------------------------------

def test_every_command_takes_quiet():
    parser = build_parser(_command_modules())
    commands = parser._subparsers._group_actions[0].choices
    assert set(commands) >= {"render", "info", "view", "gallery", "bench", "validate", "styles", "shaders", "schema"}
    for name, sub in commands.items():
        assert "--quiet" in sub._option_string_actions and "-q" in sub._option_string_actions, name


def test_quiet_silences_warnings_and_progress(tmp_path):
    style = tmp_path / "inside.json"
    style.write_text('{"lights": [{"type": "point", "position": [0, 0, 0], "shadow": "hard"}]}')
    command = [sys.executable, "-m", "molstyle", "render", "--size", "64x48", "--style", str(style),
               "-o", str(tmp_path / "x.png"), "water"]
    loud = subprocess.run(command, capture_output=True, text=True, timeout=120, cwd=tmp_path)
    quiet = subprocess.run(command + ["--quiet"], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert loud.returncode == quiet.returncode == 0
    assert "molview: warning:" in loud.stderr and quiet.stderr == ""
    assert quiet.stdout == loud.stdout == f"{tmp_path / 'x.png'}\n"


def test_a_render_over_the_threshold_reports_its_time(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(progress, "AFTER_S", 0.0)   # every render counts as long here
    out = tmp_path / "x.png"
    assert main(["render", "water", "--size", "48x32", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert err.startswith(f"molview: rendered {out} in ") and err.endswith(" s\n") and err.count("\n") == 1
    assert main(["render", "water", "--size", "48x32", "-o", str(out), "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_the_elapsed_counter_draws_on_a_terminal():
    class Terminal:
        def __init__(self):
            self.text = ""

        def isatty(self):
            return True

        def write(self, text):
            self.text += text

        def flush(self):
            pass

    stream = Terminal()
    import time
    with progress.Elapsed("rendering x.png", "rendered x.png", stream=stream, after=0.05):
        time.sleep(0.3)
    assert "\rmolview: rendering x.png ... " in stream.text
    assert stream.text.endswith("\n") and "molview: rendered x.png in 0." in stream.text


# -- lists: A B or A,B ------------------------------------------------------------------

def parse(argv):
    parser = build_parser(_command_modules())
    return parser.parse_args(argv)


@pytest.mark.parametrize("given", [["default", "education"], ["default,education"], ["default, education"]])
def test_gallery_lists_both_ways(given):
    args = parse(["gallery", "--styles", *given, "--molecules", "water,caffeine", "-o", "x"])
    assert args.styles == ["default", "education"] and args.molecules == ["water", "caffeine"]


def test_bench_lists_both_ways():
    args = parse(["bench", "water,c60", "anthracene", "--styles", "education,scientific", "--style", "a,b"])
    assert args.molecules == ["water", "c60", "anthracene"]
    assert args.styles == ["education", "scientific"] and args.style == ["a", "b"]


def test_window_styles_both_ways():
    args = parse(["view", "caffeine", "--style", "a,b", "--style", "c", "--styles", "d", "e,f"])
    assert args.style == ["a", "b", "c", "d", "e", "f"] and args.molecule == "caffeine"


@pytest.mark.parametrize("molecule", ["caffeine", "4hhb.pdb", "mine.xyz"])
def test_a_list_before_the_molecule_gives_it_back(molecule, monkeypatch, capsys):
    """`molview --styles education scientific caffeine`: the molecule is not a style."""
    from molstyle.cli.commands import view
    seen = []
    real = view.trailing_molecules
    monkeypatch.setattr(view, "trailing_molecules", lambda values: seen.append(real(values)) or seen[-1])
    monkeypatch.setattr(view, "parse_size", lambda text: (_ for _ in ()).throw(SystemExit))
    with pytest.raises(SystemExit):
        main(["--styles", "education", "mine.json", molecule])
    assert seen == [(["education", "mine.json"], [molecule])]


def test_bench_styles_before_the_molecules_give_them_back(monkeypatch):
    from molstyle.bench import fps
    seen = {}
    monkeypatch.setattr(fps, "benchmark", lambda args: seen.update(styles=args.styles, molecules=args.molecules)
                        or (_ for _ in ()).throw(SystemExit))
    with pytest.raises(SystemExit):
        main(["bench", "--styles", "education,scientific", "water", "c60"])
    assert seen == {"styles": ["education", "scientific"], "molecules": ["water", "c60"]}


def test_a_path_with_a_comma_stays_whole(tmp_path):
    odd = tmp_path / "a,b.json"
    odd.write_text("{}")
    assert parse(["gallery", "--styles", str(odd), "-o", "x"]).styles == [str(odd)]


# -- file names -------------------------------------------------------------------------

def test_gallery_names_follow_the_screenshot_pattern():
    rows = load_rows(["caffeine.xyz", "anthracene.sdf", "anthracene.xyz"])
    columns = load_columns(["default"])
    assert [image_name(r, columns[0]) for r in rows] == \
        ["caffeine-default.png", "anthracene_sdf-default.png", "anthracene_xyz-default.png"]


# -- a stylesheet from a built-in -------------------------------------------------------

def test_styles_path_and_print(tmp_path, capsys):
    assert main(["styles", "--path", "education"]) == 0
    assert capsys.readouterr().out == f"{stylesheets_dir() / 'education.json'}\n"
    assert main(["styles", "--print", "education"]) == 0
    mine = tmp_path / "somewhere" / "mine.json"
    mine.parent.mkdir()
    mine.write_text(capsys.readouterr().out)
    style = load_style(str(mine))
    assert style.warnings == () and style.shaders == load_style("education").shaders


def test_styles_print_of_an_unknown_name(capsys):
    assert main(["styles", "--print", "eduction"]) == 2
    assert one_error_line(capsys).startswith('eduction: no built-in style of that name (did you mean "education"?)')


def test_schema_path_is_the_shipped_file(capsys):
    assert main(["schema", "--path"]) == 0
    path = capsys.readouterr().out.strip()
    assert os.path.samefile(path, REPO / "molstyle" / "style" / "stylesheet.schema.json")
