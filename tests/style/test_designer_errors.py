"""Bad values for the designer shaders' new property kinds: one line each, naming the place."""
import subprocess
import sys

from tests.style.style_helpers import at, one_line, only_problem


def xtoon(**properties):
    return {"shaders": [{"name": "x", "shader": "xtoon", "properties": properties}],
            "mapping": {"atom": "x", "connector": "x"}}


def test_a_ramp_stop_that_is_not_a_colour():
    text = one_line(xtoon(ramp=[[10, 20], [1, 2, 3]]))
    assert only_problem(text) == (at(text, "[[10") + ": shaders[0].properties.ramp: expected a list of "
                                  "1 to 8 colours [r, g, b] of whole numbers 0-255, found [[10, 20], [1, 2, 3]]")


def test_a_ramp_with_too_many_stops():
    text = one_line(xtoon(ramp=[[0, 0, 0]] * 9))
    assert "expected a list of 1 to 8 colours" in only_problem(text)


def test_an_empty_ramp():
    text = one_line(xtoon(ramp=[]))
    assert "expected a list of 1 to 8 colours" in only_problem(text)


def test_a_misspelt_choice_gets_did_you_mean():
    text = one_line(xtoon(detail="depht"))
    assert only_problem(text) == (at(text, '"depht"') + ': shaders[0].properties.detail: expected one of '
                                  '"depth", "orientation", found "depht" (did you mean "depth"?)')


def test_molview_validate_exits_2_with_one_line(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(one_line({"shaders": [{"name": "h", "shader": "hatch", "properties": {"space": "paper"}}],
                              "mapping": {"atom": "h", "connector": "h"}}))
    done = subprocess.run([sys.executable, "-m", "molstyle", "validate", str(path)],
                          capture_output=True, text=True)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "shaders[0].properties.space" in lines[0] and "Traceback" not in done.stderr
