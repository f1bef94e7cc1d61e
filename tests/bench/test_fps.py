"""The FPS benchmark's smoke run: JSON shape and sane numbers (never timing limits)."""
import csv
import json
import math

import pytest

from molstyle.bench import cases, fps

SUMMARY = {"median", "mean", "q1", "q3", "min", "max"}


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bench")
    status = fps.main(["--quick", "--no-progress", "water", "anthracene",
                       "--json", str(folder / "fps.json")])
    return status, folder


def _numbers(value, path="$"):
    """Every number in a JSON value, with where it sits."""
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield path, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _numbers(item, f"{path}.{key}")
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _numbers(item, f"{path}[{i}]")


def test_quick_run_measures_every_style_of_every_molecule(quick_run):
    status, folder = quick_run
    result = json.loads((folder / "fps.json").read_text())
    assert status == 0, result["errors"]
    assert result["errors"] == []
    assert result["benchmark"] == "fps" and result["renderer"]
    assert result["size"] == [192, 144]
    pairs = {(c["molecule"], c["style"]) for c in result["cases"]}
    assert pairs == {(m, s) for m in ("water", "anthracene") for s in cases.STYLES}


def test_every_case_has_the_reported_fields(quick_run):
    _, folder = quick_run
    result = json.loads((folder / "fps.json").read_text())
    for case in result["cases"]:
        assert set(case["fps"]) == SUMMARY and set(case["frame_ms"]) == SUMMARY
        fps_ = case["fps"]
        assert fps_["min"] <= fps_["q1"] <= fps_["median"] <= fps_["q3"] <= fps_["max"]
        assert case["frames"] == len(case["frame_ms_samples"]) == fps.QUICK["frames"]
        assert "passes_ms" not in case     # no timer queries in timed frames (bench/passes.py has them)
    reference = [c for c in result["cases"] if c["style"] == cases.REFERENCE_STYLE]
    assert all(c["ratio_to_reference"] == 1.0 for c in reference)


def test_every_number_is_finite_and_positive(quick_run):
    _, folder = quick_run
    result = json.loads((folder / "fps.json").read_text())
    found = list(_numbers(result))
    assert len(found) > 100
    for path, value in found:
        assert math.isfinite(value), path
        # an idle machine has a load average of 0
        if ".load_average" in path:
            assert value >= 0, path
        else:
            assert value > 0, path


def test_csv_is_written(quick_run):
    _, folder = quick_run
    with open(folder / "fps.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 2 * len(cases.STYLES)
    assert all(float(r["fps_median"]) > 0 for r in rows)


def test_box_plot_is_written(quick_run):
    pytest.importorskip("matplotlib")  # the `bench` extra; the benchmark skips the plot without it
    _, folder = quick_run
    assert (folder / "fps.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_timed_frames_take_no_timer_queries(gl_ctx, monkeypatch):
    """Per-pass GL timer queries cost a few per cent on effect-heavy styles: the FPS
    loop builds its renderers with the pass timer off."""
    from molstyle.bench import sampler
    from molstyle.render import profiler
    from molstyle.style.loader import load_style
    seen = []
    original = profiler.PassTimer.__init__

    def spy(self, ctx, enabled=False):
        seen.append(enabled)
        original(self, ctx, enabled)
    monkeypatch.setattr(profiler.PassTimer, "__init__", spy)
    molecule = cases.read_molecule(cases.find_molecule("water").path)
    styles = {"default": load_style("default"), "advertisement": load_style("advertisement")}
    samples = sampler.measure_styles(gl_ctx, molecule, styles, (64, 48), sampler.Schedule(frames=2, warmup=1))
    assert all(len(s.frame_ms) == 2 for s in samples.values())
    assert seen == [False, False]
