"""The command line under attack: outputs that would destroy or overwrite files,
outputs that cannot be written, numbers and names that break naive code, a full
stdout. Each ends in one line and exit 2 (or succeeds), and nothing on disk is lost."""
import contextlib
import errno
import io
import json
import os
import shutil

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from molstyle.cli.main import main
from molstyle.cli.options import MAX_SIDE, MIN_SIDE, parse_size
from molstyle.errors import MolstyleError
from molstyle.fileio import create_new, replace
from tests.capped import GiB, molview, one_clean_line
from tests.conftest import REPO

WATER = REPO / "molecules" / "water.xyz"
CAFFEINE = REPO / "molecules" / "caffeine.xyz"
HUGE = "9" * 5000


def status(argv) -> int:
    """main's exit status, whether it returns it or argparse exits with it."""
    try:
        return main(argv)
    except SystemExit as done:
        return done.code


def err_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.fixture
def failing_png(monkeypatch):
    """Pillow's PNG encoder writes part of the file, then the disk is full."""
    def encode(image, handle, filename):
        handle.write(b"\x89PNG\r\n\x1a\n-truncated")
        raise OSError(errno.ENOSPC, "No space left on device")
    Image.init()   # registers the plugins now, so that none re-registers over the patch
    monkeypatch.setitem(Image.SAVE, "PNG", encode)


def png_bytes(color=(1, 2, 3)) -> bytes:
    out = io.BytesIO()
    Image.new("RGB", (8, 8), color).save(out, format="PNG")
    return out.getvalue()


GOOD_PNG = png_bytes()


# -- nothing on disk is lost (points 6, 7) -----------------------------------------------------

def test_a_failed_render_leaves_the_old_image(tmp_path, capsys, failing_png):
    old = tmp_path / "old.png"
    old.write_bytes(GOOD_PNG)
    assert main(["render", "--size", "32x24", "-o", str(old), str(WATER)]) == 2
    assert "No space left on device" in err_line(capsys)
    assert old.read_bytes() == GOOD_PNG
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.png"], "no temporary file left behind"


def test_a_render_replaces_a_link_instead_of_writing_through_it(tmp_path, capsys):
    elsewhere = tmp_path / "elsewhere.png"
    elsewhere.write_bytes(b"keep")
    (tmp_path / "out.png").symlink_to(elsewhere)
    assert main(["render", "--size", "32x24", "-o", str(tmp_path / "out.png"), str(WATER)]) == 0
    assert elsewhere.read_bytes() == b"keep" and not (tmp_path / "out.png").is_symlink()
    assert Image.open(tmp_path / "out.png").size == (32, 24)


@pytest.mark.parametrize("how", ["same", "relative", "symlink", "hardlink"])
def test_render_refuses_to_overwrite_its_input(tmp_path, capsys, monkeypatch, how):
    molecule = tmp_path / "m.png"   # an XYZ file that happens to end in .png
    shutil.copy(WATER, molecule)
    output = {"same": molecule, "relative": "sub/../m.png", "symlink": tmp_path / "link.png",
              "hardlink": tmp_path / "hard.png"}[how]
    (tmp_path / "sub").mkdir()
    if how == "symlink":
        output.symlink_to(molecule)
    if how == "hardlink":
        os.link(molecule, output)
    monkeypatch.chdir(tmp_path)
    assert main(["render", "--size", "32x24", str(molecule), "-o", str(output)]) == 2
    assert "this is the input file" in err_line(capsys)
    assert molecule.read_bytes() == WATER.read_bytes()


def test_create_new_never_follows_a_dangling_link(tmp_path):
    target = tmp_path / "outside" / "planted.png"
    target.parent.mkdir()
    (tmp_path / "shot.png").symlink_to(target)
    with pytest.raises(FileExistsError):
        create_new(tmp_path / "shot.png", lambda handle: handle.write(b"data"))
    assert not target.exists() and (tmp_path / "shot.png").is_symlink()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["outside", "shot.png"]


def test_replace_keeps_the_old_file_when_writing_fails(tmp_path):
    path = tmp_path / "index.html"
    path.write_text("old page")

    def half(handle):
        handle.write(b"<html>")
        raise OSError(errno.ENOSPC, "No space left on device")
    with pytest.raises(OSError):
        replace(path, half)
    assert path.read_text() == "old page" and len(list(tmp_path.iterdir())) == 1


# -- the gallery (points 5, 17, 20) ----------------------------------------------------------------

def gallery(capsys, *args):
    code = main(["gallery", "--quiet", "--size", "32x24", *map(str, args)])
    return code, capsys.readouterr()


def test_gallery_names_that_slug_alike_get_their_own_images(tmp_path, capsys):
    shutil.copy(WATER, tmp_path / "a b.xyz")
    shutil.copy(CAFFEINE, tmp_path / "a-b.xyz")
    (tmp_path / "my style.json").write_text('{"camera": {"bgcolor": [255, 0, 0]}}')
    (tmp_path / "my-style.json").write_text('{"camera": {"bgcolor": [0, 0, 255]}}')
    out = tmp_path / "out"
    code, _ = gallery(capsys, "--styles", tmp_path / "my style.json", tmp_path / "my-style.json",
                      "--molecules", tmp_path / "a b.xyz", tmp_path / "a-b.xyz", "-o", out)
    assert code == 0
    images = sorted(out.glob("*.png"))
    assert len(images) == 4
    page = (out / "index.html").read_text()
    sources = [name for name in (p.name for p in images) if f'src="{name.replace(" ", "%20")}"' in page]
    assert len(sources) == 4, "every image on the page, once"
    corners = {tuple(np.asarray(Image.open(p).convert("RGB"))[0, 0]) for p in images}
    assert corners == {(255, 0, 0), (0, 0, 255)}
    pixels = {np.asarray(Image.open(p).convert("RGB")).tobytes() for p in images}
    assert len(pixels) == 4, "four different pictures"


def test_gallery_escapes_text_that_is_not_utf8(tmp_path, capsys):
    odd = os.fsdecode(b"odd\xff.xyz")
    shutil.copy(WATER, tmp_path / odd)
    style = tmp_path / "s.json"
    style.write_text('{"description": "lone \\ud800 surrogate"}')
    out = tmp_path / "out"
    result = molview("gallery", "--quiet", "--size", "32x24", "--styles", style, "--molecules",
                     tmp_path / odd, "-o", out, timeout=120)
    assert result.returncode == 0, result.stderr.decode()
    page = (out / "index.html").read_text(encoding="utf-8")
    assert "odd\\udcff.xyz" in page and "lone \\ud800 surrogate" in page


@pytest.mark.parametrize("case", ["under a file", "unwritable", "index is a folder", "image is a folder"])
def test_gallery_output_problems_are_found_before_rendering(tmp_path, capsys, monkeypatch, case):
    import molstyle.render.headless as headless
    monkeypatch.setattr(headless, "render_array", lambda *a, **k: pytest.fail("rendered"))
    (tmp_path / "file").write_text("x")
    out = {"under a file": tmp_path / "file" / "sub", "unwritable": "/proc/self",
           "index is a folder": tmp_path / "g1", "image is a folder": tmp_path / "g2"}[case]
    if case == "index is a folder":
        (out / "index.html").mkdir(parents=True)
    if case == "image is a folder":
        (out / "water-default.png").mkdir(parents=True)
    code, captured = gallery(capsys, "--styles", "default", "--molecules", "water.xyz", "-o", out)
    assert code == 2 and "Traceback" not in captured.err and captured.err.count("\n") == 1, captured.err
    assert captured.err.startswith(f"molview: error: -o {out}")


def test_gallery_refuses_to_overwrite_an_input(tmp_path, capsys):
    sheet = tmp_path / "index.html"   # a stylesheet where the page would go
    sheet.write_text('{"description": "mine"}')
    code, captured = gallery(capsys, "--styles", sheet, "--molecules", "water.xyz", "-o", tmp_path)
    assert code == 2 and "this is the input file" in captured.err
    assert sheet.read_text() == '{"description": "mine"}' and not list(tmp_path.glob("*.png"))


# -- bench checks its outputs first (point 20) --------------------------------------------------

@pytest.mark.parametrize("option", ["--json", "--csv", "--plot"])
@pytest.mark.parametrize("where", ["missing/out.x", "/proc/self/out.x", "."])
def test_bench_output_problems_are_found_before_the_run(tmp_path, capsys, monkeypatch, option, where):
    import molstyle.bench.fps as fps
    monkeypatch.setattr(fps, "run", lambda args: pytest.fail("the benchmark ran"))
    monkeypatch.chdir(tmp_path)
    assert main(["bench", "--quick", option, where]) == 2
    assert err_line(capsys).startswith(f"molview: error: {option} {where}")


# -- numbers and argument syntax (points 19, 21) -----------------------------------------------------

@pytest.mark.parametrize("args, expected", [
    (["--size", f"{HUGE}x10"], "--size '999"),
    (["--size", f"10x{HUGE}"], "--size '10x999"),
    (["--size", "-5x10"], "the size must be positive"),
    (["--size", "10x-5"], "the size must be positive"),
    (["--size", "0x0"], "the size must be positive"),
    (["--frame", HUGE], "molview render: error: argument --frame: expected a whole number"),
    (["--supersample", HUGE], "molview render: error: argument --supersample: expected a whole number"),
    (["--geometry", "cubes"], "molview render: error: argument --geometry: invalid choice"),
    (["--no-such-option"], "molview render: error: unrecognized arguments: --no-such-option"),
])
def test_bad_arguments_are_one_line(tmp_path, capsys, args, expected):
    assert status(["render", *args, "-o", str(tmp_path / "x.png"), str(WATER)]) == 2
    line = err_line(capsys)
    assert expected in line and len(line) < 300


def test_missing_arguments_are_one_line_naming_the_command(capsys):
    with pytest.raises(SystemExit) as done:
        main(["render"])
    assert done.value.code == 2
    assert err_line(capsys).startswith("molview render: error: the following arguments are required")


def test_help_still_shows_the_usage(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--help"])
    assert capsys.readouterr().out.startswith("usage: molview render")


def test_negative_view_angles_are_values_not_options(tmp_path, capsys):
    assert main(["render", "--view", "-30,0,0", "--size", "32x24", "-o", str(tmp_path / "x.png"), str(WATER)]) == 0


@settings(max_examples=200, deadline=None)
@given(st.text(st.sampled_from("0123456789xX×-+ ."), max_size=30) | st.text(max_size=30))
def test_any_size_text_parses_or_is_one_line(text):
    try:
        width, height = parse_size(text)
    except MolstyleError as error:
        assert "\n" not in str(error) and len(str(error)) < 200
    else:
        assert MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE


# -- standard output that cannot be written (point 20) --------------------------------------------

@pytest.mark.parametrize("command", [["schema"], ["shaders"], ["shaders", "--markdown"], ["styles"], ["--help"],
                                     ["info", WATER], ["validate", "default"]])
def test_a_full_stdout_is_one_line_and_exit_2(command):
    with open("/dev/full", "w") as full:
        result = molview(*command, timeout=60, memory=2 * GiB, stdout=full)
    assert "No space left on device" in one_clean_line(result)


def test_a_closed_pipe_is_still_quiet(tmp_path):
    import subprocess
    import sys
    reader = subprocess.Popen([sys.executable, "-m", "molstyle", "shaders"], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, cwd=REPO, env={**os.environ, "PYTHONPATH": str(REPO)})
    reader.stdout.read(10)
    reader.stdout.close()
    err = reader.stderr.read().decode()
    assert reader.wait(timeout=60) == 0 and err == ""


def test_validate_prints_surrogates_escaped(tmp_path):
    sheet = tmp_path / os.fsdecode(b"bad\xfe.json")
    sheet.write_text(json.dumps({"lights": [{"shadow": "\ud800"}]}))
    result = molview("validate", sheet, timeout=60, memory=2 * GiB)
    err = result.stderr.decode("utf-8")
    assert result.returncode == 2 and "Traceback" not in err
    assert "bad\\udcfe.json" in err and "\\ud800" in err


TOKENS = st.sampled_from(["--size", "--view", "--frame", "--supersample", "--style", "--geometry", "-o",
                          "--orthographic", "-5x10", "64x48", HUGE, "-30,0,0", "nan", "inf", "-1", "0", "3",
                          "impostor", "eduction", "default", "\udcff", "", " ", "--", "-", "x.png", str(WATER)])


@settings(max_examples=150, deadline=None)
@given(st.lists(TOKENS, max_size=8))
def test_any_render_command_line_is_a_result_or_one_line(stubbed_render, argv):
    out, errors = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(errors):
        code = status(["render", *argv])
    err = errors.getvalue()
    assert code in (0, 2), (argv, err)
    assert "Traceback" not in err and err.count("\n") <= 1, (argv, err)


@pytest.fixture(scope="module")
def stubbed_render(tmp_path_factory):
    """render_to_png stubbed (the fuzz is about the command line, not pixels), in a fresh folder."""
    import molstyle.render.headless as headless
    patch = pytest.MonkeyPatch()
    patch.setattr(headless, "render_to_png", lambda *args, **options: [])
    patch.chdir(tmp_path_factory.mktemp("fuzz"))
    yield
    patch.undo()
