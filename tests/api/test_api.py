"""The Python API: every entry point, its errors (the command line's messages),
the pictures it makes (the same pixels as `molview render`) and Jupyter display."""
import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image as PILImage

import molstyle
from molstyle.cli.main import main
from molstyle.render.headless import render_array
from molstyle.style.loader import load_style as load_builtin
from tests.conftest import BUNDLED_MOLECULES, REPO

SIZE = (64, 48)
PNG = b"\x89PNG\r\n\x1a\n"
CAFFEINE = BUNDLED_MOLECULES / "caffeine.xyz"
TRAJECTORY = BUNDLED_MOLECULES / "water_trajectory.xyz.gz"


@pytest.fixture(scope="module")
def caffeine():
    return molstyle.read(CAFFEINE)


def pixels(path) -> np.ndarray:
    return np.asarray(PILImage.open(path).convert("RGB"))


def test_import_molstyle_imports_no_gl():
    code = ("import sys, molstyle; m = molstyle.read('caffeine.xyz'); v = molstyle.View().rotate(0, 30, 0); "
            "print(m.n_atoms, [n for n in ('moderngl', 'glfw', 'glcontext') if n in sys.modules])")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO / "docs")
    assert result.returncode == 0, result.stderr
    assert result.stdout.split(None, 1) == ["24", "[]\n"]


def test_read_a_path_a_sample_name_or_text(caffeine):
    assert caffeine.n_atoms == 24 and caffeine.name == "caffeine" and isinstance(caffeine, molstyle.Molecule)
    assert molstyle.read("caffeine.xyz").n_atoms == 24          # a bundled sample, from any folder
    assert molstyle.read("4hhb").n_atoms == 4779                 # the name alone
    text = CAFFEINE.read_text()
    assert molstyle.read(text, format="xyz").n_atoms == 24
    assert molstyle.read(text).n_atoms == 24                     # the format found from the text
    assert molstyle.read(str(CAFFEINE), format="xyz").n_atoms == 24


@pytest.mark.parametrize("call, message", [
    (lambda: molstyle.read("no-such-molecule.xyz"), "no-such-molecule.xyz: no such file, and not a bundled sample (1crn.cif"),
    (lambda: molstyle.read("3\n\nO 0 0\n", format="xyz"), "<text>: the file ends after 1 of the 3 atoms"),
    (lambda: molstyle.read("caffeine.xyz", format="png"), "format 'png': expected one of xyz"),
])
def test_read_errors_name_the_source(call, message):
    with pytest.raises(molstyle.MolstyleError) as error:
        call()
    assert message in str(error.value) and "\n" not in str(error.value)


def test_render_is_the_command_lines_picture(caffeine, tmp_path, gl_ctx):
    image = molstyle.render(caffeine, style="education", size=SIZE, supersample=2)
    assert isinstance(image, np.ndarray) and image.shape == (48, 64, 3) and image.dtype == np.uint8
    out = tmp_path / "cli.png"
    assert main(["render", str(CAFFEINE), "--style", "education", "--size", "64x48", "--supersample", "2",
                 "-o", str(out)]) == 0
    np.testing.assert_array_equal(image, pixels(out))


def test_style_is_a_name_a_path_a_dict_or_a_style(caffeine, gl_ctx):
    path = REPO / "stylesheets" / "scientific.json"
    by_name = molstyle.render(caffeine, style="scientific", size=SIZE, supersample=1)
    for style in (path, str(path), json.loads(path.read_text()), load_builtin("scientific")):
        np.testing.assert_array_equal(molstyle.render(caffeine, style=style, size=SIZE, supersample=1), by_name)
    assert (by_name != molstyle.render(caffeine, size=SIZE, supersample=1)).any()


def test_a_dict_style_with_an_error_gets_the_path_message(caffeine, tmp_path, capsys):
    sheet = {"shaders": [{"name": "ink", "shader": "toon", "properties": {"steps": 0}}],
             "mapping": {"atom": "ink", "connector": "ink"}}
    with pytest.raises(molstyle.MolstyleError) as error:
        molstyle.render(caffeine, style=sheet, size=SIZE)
    message = str(error.value)
    assert message == "<style dict>: shaders[0].properties.steps: expected a whole number from 1 to 32, found 0"
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(sheet))
    assert main(["render", str(CAFFEINE), "--style", str(file), "-o", str(tmp_path / "x.png")]) == 2
    cli = capsys.readouterr().err.strip()
    assert cli.endswith(message.split(": ", 1)[1]) and cli.startswith(f"molview: error: {file}:1:")
    with pytest.raises(molstyle.MolstyleError, match="did you mean \"toon\""):
        molstyle.load_style({"shaders": [{"name": "a", "shader": "tooon"}]})
    with pytest.raises(molstyle.MolstyleError, match="not JSON data"):
        molstyle.load_style({"camera": {"bgcolor": object()}})


@pytest.mark.parametrize("call, message", [
    (lambda m: molstyle.render(m, size=(0, 10)), "size (0, 10): expected (width, height), each 16 to 8192"),
    (lambda m: molstyle.render(m, size=SIZE, supersample=0), "supersample 0: needs a whole number"),
    (lambda m: molstyle.render(m, size=SIZE, frame=0), "frame 0: "),
    (lambda m: molstyle.render(m, size=SIZE, view=42), "view int: expected a View"),
    (lambda m: molstyle.render(m, size=SIZE, view={"zom": 2}), 'unknown key "zom" (did you mean "zoom"?)'),
    (lambda m: molstyle.render(m, size=SIZE, style="eduction"), 'did you mean "education"'),
    (lambda m: molstyle.save_png(np.zeros((4, 4), np.uint8), "x.png"), "expected an (H, W, 3) uint8 picture"),
])
def test_bad_arguments_are_one_line_errors(caffeine, call, message):
    with pytest.raises(molstyle.MolstyleError) as error:
        call(caffeine)
    assert message in str(error.value) and "\n" not in str(error.value)


def test_frames_count_from_1(gl_ctx):
    water = molstyle.read(TRAJECTORY)
    second = molstyle.render(water, size=SIZE, frame=2, supersample=1)
    np.testing.assert_array_equal(second, render_array(water, load_builtin("default"), size=SIZE, frame=1, ctx=gl_ctx,
                                                     antialias=True))   # the API anti-aliases, as molview render
    assert (second != molstyle.render(water, size=SIZE, frame=1, supersample=1)).any()
    with pytest.raises(molstyle.MolstyleError, match=f"has frames 1 to {water.n_frames} \\(counted from 1\\)"):
        molstyle.render(water, size=SIZE, frame=water.n_frames + 1)


def test_save_png_writes_what_render_made(caffeine, tmp_path):
    image = molstyle.render(caffeine, size=SIZE, supersample=1)
    path = molstyle.save_png(image, tmp_path / "c.png")
    np.testing.assert_array_equal(pixels(path), image)
    image.save(tmp_path / "d.png")
    np.testing.assert_array_equal(pixels(tmp_path / "d.png"), image)


def test_a_scene_keeps_its_renderer_across_views_styles_and_frames(gl_ctx):
    water = molstyle.read(TRAJECTORY)
    scene = molstyle.Scene(water, style="education", size=SIZE, supersample=1)
    first = scene.render()
    renderer, drawables = scene.renderer, scene.renderer._drawables
    scene.view.rotate(0, 30, 0)
    turned = scene.render()
    assert scene.renderer is renderer and scene.renderer._drawables is drawables   # a view: a matrix
    assert (turned != first).any()
    np.testing.assert_array_equal(turned, molstyle.render(water, style="education", size=SIZE, view=scene.view,
                                                          supersample=1))
    scene.style = "education-dot"                        # same representation: new uniforms only
    dotted = scene.render()
    assert scene.renderer._drawables is drawables and (dotted != turned).any()
    scene.frame = 3
    assert scene.render().shape == first.shape and scene.renderer is renderer and scene.frame == 3
    with pytest.raises(molstyle.MolstyleError, match=f"frame {water.n_frames + 1}: "):
        scene.frame = water.n_frames + 1
    scene.close()


def test_a_scene_renders_as_render_does_at_any_size_and_supersampling(caffeine, gl_ctx):
    with molstyle.Scene(caffeine, style="scientific", size=(80, 60), supersample=2) as scene:
        scene.view.rotate(20, 0, 0).zoomed(1.5)
        expected = molstyle.render(caffeine, style="scientific", size=(80, 60), view=scene.view, supersample=2)
        np.testing.assert_array_equal(scene.render(), expected)
        scene.size, scene.supersample = SIZE, 1
        np.testing.assert_array_equal(scene.render(), molstyle.render(
            caffeine, style="scientific", size=SIZE, view=scene.view, supersample=1))


def test_a_saved_view_gives_the_same_picture(caffeine, tmp_path, gl_ctx):
    scene = molstyle.Scene(caffeine, size=SIZE, supersample=1)
    scene.view.rotate(10, 40, 0)
    scene.view.pan = (0.1, -0.05)
    path = scene.current_view().save(tmp_path / "v.view.json")
    for view in (path, str(path), json.loads(path.read_text()), molstyle.View.load(path)):
        np.testing.assert_array_equal(molstyle.render(caffeine, size=SIZE, view=view, supersample=1), scene.render())
    with pytest.raises(molstyle.MolstyleError, match="current_view"):
        molstyle.View().rotate(0, 10, 0).to_dict()   # a turn after an unknown default orientation
    scene.close()


def test_lock_framing_keeps_the_scale_while_turning(caffeine, gl_ctx):
    scene = molstyle.Scene(caffeine, size=SIZE, supersample=1)
    locked = scene.lock_framing()
    extent = locked.extent
    scene.view.rotate(0, 90, 0)
    assert scene.current_view().extent == extent
    free = molstyle.Scene(caffeine, size=SIZE, supersample=1)
    free.view.rotate(0, 90, 0)
    assert abs(free.current_view().extent - extent) > 0.05 * extent   # fitted anew for the turn
    scene.close(), free.close()


def test_center_on_and_fit_a_selection(caffeine, gl_ctx):
    scene = molstyle.Scene(caffeine, size=(120, 90), supersample=1)
    oxygens = caffeine.positions(0)[caffeine.elements == "O"]
    view = scene.center_on({"element": ["O"]})
    assert view.extent is None and np.allclose(view.center[:2], oxygens.mean(axis=0)[:2], atol=0.8)
    whole = scene.render()
    scene.fit({"element": ["O"]})
    tight = scene.render()
    red = lambda image: ((image[..., 0] > 180) & (image[..., 1] < 80)).sum()
    assert red(tight) > 4 * red(whole)      # the two oxygens now fill the frame
    with pytest.raises(molstyle.MolstyleError, match='unknown selection key "elemnt" \\(did you mean "element"\\?\\)'):
        scene.center_on({"elemnt": ["O"]})
    with pytest.raises(molstyle.MolstyleError, match="selects no visible atom"):
        scene.fit({"element": ["Fe"]})
    scene.close()


def test_molecules_scenes_and_images_show_themselves_in_jupyter(caffeine, gl_ctx):
    assert caffeine._repr_png_().startswith(PNG)
    scene = molstyle.Scene(caffeine, size=SIZE, supersample=1)
    data = scene._repr_png_()
    assert data.startswith(PNG)
    image = scene.render()
    assert image._repr_png_().startswith(PNG)
    np.testing.assert_array_equal(np.asarray(PILImage.open(__import__("io").BytesIO(data)).convert("RGB")), image)
    assert image[:, :, 0]._repr_png_() is None and "24 atoms" in repr(caffeine) and "education" not in repr(scene)
    scene.close()


def test_view_methods_chain_and_copy():
    view = molstyle.View(rotation=(0, 0, 0)).rotate(0, 90, 0).zoomed(2.0)
    assert np.allclose(view.rotation @ [1, 0, 0], [0, 0, -1]) and view.zoom == 2.0
    twin = view.copy().rotate(90, 0, 0)
    assert not np.allclose(twin.rotation, view.rotation)
    assert view.reset().zoom == 1.0 and view.oriented and np.array_equal(view.rotation, np.eye(3))
    with pytest.raises(molstyle.MolstyleError, match="zoom"):
        view.zoom = 0
    with pytest.raises(molstyle.MolstyleError, match="center"):
        view.center = (1, 2)
    assert molstyle.View.from_dict({"zoom": 3}).zoom == 3.0


def test_scene_save_writes_its_picture(caffeine, tmp_path, gl_ctx):
    with molstyle.Scene(caffeine, size=SIZE, supersample=1) as scene:
        path = scene.save(tmp_path / "s.png")
        np.testing.assert_array_equal(pixels(path), scene.render())
    assert scene.renderer is None   # closed


def test_render_batch_is_the_batch_command_from_python(tmp_path, gl_ctx):
    """molstyle.render_batch runs molview batch's pipeline: one image per record and
    style, each the picture molstyle.render makes of that record."""
    from tests.batch.conftest import sample_records
    library = tmp_path / "lib.sdf"
    library.write_text("".join(text + "$$$$\n" for text in sample_records()))
    result = molstyle.render_batch([library], tmp_path / "out", styles=["education"], size=SIZE,
                                   workers=1, fit=True)
    assert (result.molecules, result.rendered, result.failed) == (2, 2, 0)
    images = sorted((tmp_path / "out" / "education").glob("*.png"))
    assert len(images) == 2
    first = molstyle.read(sample_records()[0], format="sdf")
    scene = molstyle.Scene(first, style="education", size=SIZE, supersample=1)
    scene.fit()
    expected = scene.render()
    scene.close()
    assert any(np.array_equal(pixels(p), expected) for p in images)
    with pytest.raises(molstyle.MolstyleError, match="--margin 9"):
        molstyle.render_batch([library], tmp_path / "bad", margin=9)
