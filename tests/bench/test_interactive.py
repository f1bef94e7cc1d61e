"""bench/interactive.py's smoke run: every built-in style by default, the moving
frames at the adaptive floor or above, FXAA as the window draws it (full frames
only) beside FXAA on every frame, interleaved (JSON shape, never timing limits)."""
import importlib.util
import json
from pathlib import Path

from molstyle.window.adaptive import MIN_SCALE

SCRIPT = Path(__file__).resolve().parents[2] / "bench" / "interactive.py"


def load_script():
    spec = importlib.util.spec_from_file_location("bench_interactive", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_builtin_stylesheet_is_benchmarked_by_default():
    stems = sorted(p.stem for p in (SCRIPT.parents[1] / "stylesheets").glob("*.json"))
    assert len(stems) == 10
    assert load_script().builtin_styles() == stems


def test_the_window_s_fxaa_policy_beside_fxaa_always(tmp_path):
    out = tmp_path / "interactive.json"
    bench = load_script()
    assert bench.main(["caffeine", "--styles", "default", "--size", "96x72", "--frames", "2", "--warmup", "1",
                       "--antialias", "always,window", "--json", str(out)]) == 0
    cases = json.loads(out.read_text())["cases"]
    assert [c["antialias"] for c in cases] == ["always", "window"]
    for case in cases:
        assert case["style"] == "default" and case["interactive_fps"] > 0 and case["full_fps"] > 0
        assert min(case["scales"]) >= MIN_SCALE
    # the process's shared context lives on (render/context.py: never released by its users)
    from molstyle.render.context import headless_context
    headless_context().finish()
