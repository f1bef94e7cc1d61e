"""`molview render` view options: --zoom, --center, --center-on, --fit, and the
documented order of the --view rotations."""
import json

import numpy as np
import pytest
from PIL import Image

from molstyle.cli.main import main
from tests.conftest import BUNDLED_MOLECULES
from tests.scenes import foreground

CAFFEINE = str(BUNDLED_MOLECULES / "caffeine.xyz")
FIRST_OXYGEN = (0.4700, 2.5688, 0.0006)   # caffeine.xyz, atom 0


def render(tmp_path, *options, name="out.png"):
    out = tmp_path / name
    assert main(["render", CAFFEINE, "--size", "120x90", "-o", str(out), *options]) == 0
    return np.asarray(Image.open(out).convert("RGB"))


def height(image) -> float:
    rows = np.nonzero(foreground(image).any(axis=1))[0]
    return (rows.max() - rows.min() + 1) / image.shape[0]


def centre_pixel(image):
    return image[image.shape[0] // 2, image.shape[1] // 2].astype(int)


def is_oxygen_red(rgb) -> bool:
    return rgb[0] > 120 and rgb[1] < 60 and rgb[2] < 60


def test_zoom_scales_the_picture(tmp_path, capsys):
    plain, half = render(tmp_path, "--orthographic"), render(tmp_path, "--orthographic", "--zoom", "0.5")
    assert height(half) == pytest.approx(height(plain) / 2, abs=0.03)


def test_center_puts_a_point_at_the_image_centre(tmp_path, capsys):
    assert not is_oxygen_red(centre_pixel(render(tmp_path)))
    moved = render(tmp_path, "--center", ",".join(map(str, FIRST_OXYGEN)))
    assert is_oxygen_red(centre_pixel(moved))
    assert height(moved) > 0.5     # the extent is fitted about the new centre: all still in view


def test_center_on_a_selection(tmp_path, capsys):
    image = render(tmp_path, "--center-on", '{"element": ["O"], "index": [0]}')
    assert is_oxygen_red(centre_pixel(image))


def test_fit_frames_tightly_and_fits_a_selection(tmp_path, capsys):
    # FXAA off: its softened rim pixels would count toward the outline's height
    assert height(render(tmp_path, "--fit", "--no-antialias")) == pytest.approx(0.95, abs=0.015)
    one = render(tmp_path, "--center-on", '{"index": [0]}', "--fit")
    red = np.mean([is_oxygen_red(p) for p in one.reshape(-1, 3)])
    assert red > 0.3   # one oxygen fills the frame


def test_view_turns_about_x_then_y_then_z(tmp_path, capsys):
    """--view 90,90,0 is a quarter turn about the screen's x axis, then one about its y axis."""
    about_x = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)
    about_y = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], float)
    view = tmp_path / "v.view.json"
    view.write_text(json.dumps({"rotation": (about_y @ about_x).tolist()}))
    by_angles = render(tmp_path, "--view", "90,90,0", name="a.png")
    np.testing.assert_array_equal(by_angles, render(tmp_path, "--view-file", str(view), name="b.png"))
    wrong_order = tmp_path / "w.view.json"
    wrong_order.write_text(json.dumps({"rotation": (about_x @ about_y).tolist()}))
    assert (by_angles != render(tmp_path, "--view-file", str(wrong_order), name="c.png")).any()


def test_help_documents_the_rotation_order(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "first about the screen's x axis (right), then about its y axis (up), then about its z axis" in text
    for option in ("--zoom", "--center X,Y,Z", "--center-on SELECTION", "--fit", "--view-file"):
        assert option in text


@pytest.mark.parametrize("options, message", [
    (["--zoom", "0"], "--zoom 0: expected a number above 0"),
    (["--center", "1,2"], "--center '1,2': expected three numbers X,Y,Z in ångström"),
    (["--center-on", "{oops"], "--center-on '{oops': not JSON"),
    (["--center-on", '{"elemnt": ["O"]}'], 'unknown selection key "elemnt" (did you mean "element"?)'),
    (["--center-on", '{"element": "O"}'], "--center-on.element: 'O' is not of type 'array'"),
    (["--center-on", '{"element": ["Fe"]}'], "selects no visible atom of"),
    (["--center", "0,0,0", "--center-on", "{}"], "--center and --center-on: give one or the other"),
    (["--frame", "0"], "--frame 0: "),
])
def test_bad_view_options_are_one_line(tmp_path, capsys, options, message):
    assert main(["render", CAFFEINE, "-o", str(tmp_path / "x.png"), *options]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and err.startswith("molview: error:")


@pytest.mark.parametrize("options, message", [
    (["--still-size", "10x10"], "--still-size '10x10': expected WIDTHxHEIGHT"),
    (["--still-size", "3840x2160", "--still-supersample", "3"],
     "--still-supersample 3: needs a whole number from 1 to 2 at 3840x2160"),
    (["--still-supersample", "0"], "--still-supersample 0"),
])
def test_bad_still_options_are_reported_before_the_window_opens(capsys, options, message):
    assert main(["view", CAFFEINE, *options]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
