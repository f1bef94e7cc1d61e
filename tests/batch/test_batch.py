"""`molview batch`: images, manifest, errors that do not stop the run, --resume, options."""
import csv
import json

import numpy as np
import pytest

from molstyle.batch import render_batch
from molstyle.cli.main import main
from tests.batch.conftest import SIZE, SMALL, drawn, pixels, write_library


def manifest_rows(out):
    with open(out / "manifest.csv", newline="") as handle:
        return list(csv.DictReader(handle))


def run_cli(capsys, *args):
    code = main(["batch", *args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture(scope="module")
def six(tmp_path_factory):
    """A 6-record SDF rendered once by the command, two workers."""
    folder = tmp_path_factory.mktemp("six")
    library = write_library(folder / "six.sdf", 6)
    out = folder / "out"
    code = main(["batch", str(library), "-o", str(out), *SMALL, "--workers", "2", "--quiet"])
    return library, out, code


def test_six_records_give_six_images_and_a_manifest(six):
    library, out, code = six
    assert code == 0
    pngs = sorted((out / "default").glob("*.png"))
    assert [p.stem for p in pngs] == sorted(f"mol-{k}" for k in range(1, 7))
    for png in pngs:
        image = pixels(png)
        assert image.shape == (SIZE[1], SIZE[0], 3) and drawn(image) > 200, png
    rows = manifest_rows(out)
    assert [(r["index"], r["name"], r["record"], r["status"]) for r in rows] == \
        [(str(k), f"mol-{k + 1}", str(k + 1), "ok") for k in range(6)]
    assert all(r["input"] == str(library) and r["output"] == f"default/{r['name']}.png"
               and float(r["ms"]) > 0 and len(r["hash"]) == 20 and not r["error"] for r in rows)
    assert len({r["hash"] for r in rows}) == 6
    data = json.loads((out / "manifest.json").read_text())
    assert data["summary"] == {**data["summary"], "molecules": 6, "rendered": 6, "failed": 0}
    assert [i["output"] for i in data["items"]] == [r["output"] for r in rows]
    assert data["items"][0]["record"] == 1 and isinstance(data["items"][0]["ms"], float)
    assert not (out / "manifest.csv.part").exists() and not (out / ".tmp").exists()


def test_caffeine_and_anthracene_records_look_different(six):
    _, out, _ = six
    assert not np.array_equal(pixels(out / "default" / "mol-1.png"), pixels(out / "default" / "mol-2.png"))
    assert np.array_equal(pixels(out / "default" / "mol-1.png"), pixels(out / "default" / "mol-3.png"))


def test_a_broken_record_is_one_error_line_and_the_run_goes_on(tmp_path, capsys):
    library = write_library(tmp_path / "lib.sdf", 6, broken_at=2)
    out = tmp_path / "out"
    code, printed, err = run_cli(capsys, str(library), "-o", str(out), *SMALL, "--workers", "2", "--quiet")
    assert code == 1
    assert len(list((out / "default").glob("*.png"))) == 5
    rows = manifest_rows(out)
    assert [r["status"] for r in rows] == ["ok", "ok", "error", "ok", "ok", "ok"]
    bad = rows[2]
    assert bad["name"] == "mol-3" and bad["output"] == "" and bad["record"] == "3"
    assert bad["error"].startswith(f"{library}: line ") and "record 3: expected the counts line" in bad["error"]
    assert not (out / "default" / "mol-3.png").exists()
    assert f"1 image(s) failed; see {out / 'manifest.csv'}" in err
    assert printed.strip() == str(out / "index.html")


def test_resume_renders_nothing_the_second_time(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 6)
    out = tmp_path / "out"
    first = render_batch(str(library), out, styles="default", size=SIZE, workers=2)   # one of each
    stamps = {p.name: p.stat().st_mtime_ns for p in (out / "default").glob("*.png")}
    again = render_batch([library], out, size=SIZE, workers=2, resume=True)
    assert (first.rendered, first.skipped) == (6, 0)
    assert (again.rendered, again.skipped, again.failed) == (0, 6, 0) and again.ok
    assert {p.name: p.stat().st_mtime_ns for p in (out / "default").glob("*.png")} == stamps
    assert [r["status"] for r in manifest_rows(out)] == ["skipped"] * 6
    third = render_batch([library], out, size=SIZE, workers=2, resume=True)
    assert third.rendered == 0 and third.skipped == 6   # a resumed run's rows count as done too


def test_resume_renders_what_changed(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 4, broken_at=1)
    out = tmp_path / "out"
    render_batch([library], out, size=SIZE, workers=1)
    (out / "default" / "mol-3.png").unlink()              # a lost image
    write_library(library, 4)                              # the broken record fixed
    again = render_batch([library], out, size=SIZE, workers=1, resume=True)
    assert (again.rendered, again.skipped, again.failed) == (2, 2, 0)
    other = render_batch([library], out, size=SIZE, workers=1, resume=True, angles=(90, 0, 0))
    assert other.rendered == 4                             # other options: another hash


def test_several_styles_give_an_image_per_molecule_and_style(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 2)
    out = tmp_path / "out"
    result = render_batch([library], out, styles=["default", "education"], size=SIZE, workers=1)
    assert result.rendered == 4
    rows = manifest_rows(out)
    assert [(r["name"], r["style"]) for r in rows] == [
        ("mol-1", "default"), ("mol-1", "education"), ("mol-2", "default"), ("mol-2", "education")]
    a, b = pixels(out / "default" / "mol-1.png"), pixels(out / "education" / "mol-1.png")
    assert not np.array_equal(a, b)


def test_view_fit_and_supersample_reach_the_images(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 1)
    def image(**options):
        out = tmp_path / "-".join(f"{k}{v}" for k, v in options.items())
        render_batch([library], out, size=SIZE, workers=1, **options)
        return pixels(out / "default" / "lib.png")
    plain = image()
    assert drawn(image(margin=2.0)) < 0.5 * drawn(plain)         # half the size: a quarter of the area
    assert drawn(image(margin=1.0)) > drawn(plain)
    assert drawn(image(fit=True)) > drawn(plain)                 # tight framing (FIT_MARGIN 1.05 < 1.1)
    assert not np.array_equal(image(angles=(90.0, 0.0, 0.0)), plain)
    smooth = image(supersample=2)
    assert len(np.unique(smooth.reshape(-1, 3), axis=0)) > len(np.unique(plain.reshape(-1, 3), axis=0))


def test_the_progress_bar_shows_throughput_and_time_left(tmp_path, capsys):
    library = write_library(tmp_path / "lib.sdf", 3)
    code, _, err = run_cli(capsys, str(library), "-o", str(tmp_path / "a"), *SMALL, "--workers", "1")
    assert code == 0
    assert "3/3" in err and "img/s" in err and "<00:00" in err
    assert "3 molecules: 3 images rendered, 0 kept from an earlier run, 0 failed" in err
    code, _, err = run_cli(capsys, str(library), "-o", str(tmp_path / "b"), *SMALL, "--workers", "1", "--quiet")
    assert code == 0 and err == ""


def test_outputs_are_readable_by_others_as_with_open(six):
    # written through a temporary file (0600 by default) yet with the usual permissions
    _, out, _ = six
    import os
    umask = os.umask(0o022)
    os.umask(umask)
    for path in [out / "default" / "mol-1.png", out / "index.html", out / "manifest.csv", out / "manifest.json"]:
        assert path.stat().st_mode & 0o777 == 0o666 & ~umask, path


def test_a_stylesheet_file_and_the_files_it_extends_reach_the_workers_and_the_hash(tmp_path):
    (tmp_path / "base.json").write_text('{"extends": "education", "camera": {"bgcolor": [0, 0, 0]}}')
    (tmp_path / "night.json").write_text('{"extends": "base.json"}')
    library = write_library(tmp_path / "lib.sdf", 2)
    out = tmp_path / "out"
    first = render_batch([library], out, styles=[tmp_path / "night.json"], size=SIZE, workers=1)
    image = pixels(out / "night" / "mol-1.png")
    assert first.rendered == 2 and image[0, 0].tolist() == [0, 0, 0]
    assert render_batch([library], out, styles=[tmp_path / "night.json"], size=SIZE, workers=1,
                        resume=True).rendered == 0
    (tmp_path / "base.json").write_text('{"extends": "education", "camera": {"bgcolor": [0, 0, 90]}}')
    again = render_batch([library], out, styles=[tmp_path / "night.json"], size=SIZE, workers=1, resume=True)
    assert again.rendered == 2                      # the parent changed: every hash did
    assert pixels(out / "night" / "mol-1.png")[0, 0].tolist() == [0, 0, 90]


def test_an_image_that_cannot_be_written_stops_the_run_in_one_line(tmp_path, capsys):
    library = write_library(tmp_path / "lib.sdf", 2)
    out = tmp_path / "out"
    out.mkdir()
    (out / "default").write_text("a file where the style's folder would go")
    code, _, err = run_cli(capsys, str(library), "-o", str(out), *SMALL, "--workers", "1", "--quiet")
    assert code == 2
    assert err.startswith(f"molview: error: {out / 'default' / 'mol-1.png'}: cannot write the image (")
    assert err.count("\n") == 1
    assert (out / "manifest.csv.part").is_file()       # what was done is kept for --resume


def test_fit_is_render_fit_and_antialiasing_is_renders_pixel_for_pixel(tmp_path, capsys):
    """`batch --fit` frames as `render --fit` does (views/resolve.py), and both anti-alias
    (FXAA) unless told not to: the same molecule gives the same pixels from both commands."""
    library = write_library(tmp_path / "lib.sdf", 1)
    for extra in (["--fit"], ["--fit", "--no-antialias"], ["--view", "30,60,0"]):
        out = tmp_path / "-".join(extra)
        assert main(["batch", str(library), "-o", str(out), *SMALL, "--workers", "1", "--quiet", *extra]) == 0
        png = tmp_path / f"render{'-'.join(extra)}.png"
        assert main(["render", str(library), "-o", str(png), *SMALL, "--quiet", *extra]) == 0
        assert np.array_equal(pixels(out / "default" / "lib.png"), pixels(png)), extra
    capsys.readouterr()
    fit, unsmoothed = (pixels(tmp_path / k / "default" / "lib.png") for k in ("--fit", "--fit---no-antialias"))
    assert not np.array_equal(fit, unsmoothed)
