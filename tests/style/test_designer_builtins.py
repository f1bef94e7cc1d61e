"""The built-in styles of the designer shaders: `technical` (Gooch) and `print`
(hatching, black and white), listed, in the gallery, and drawn as they say."""
import numpy as np

from molstyle.gallery import load_columns
from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.resources import molecules_dir
from molstyle.style.loader import load_style
from molstyle.style.sources import builtin_names
from tests.scenes import foreground


def test_listed_and_in_the_gallery():
    assert {"technical", "print"} <= set(builtin_names())
    assert {"technical", "print"} <= {c.name for c in load_columns()}


def test_technical_is_gooch_with_the_papers_values_and_outlines():
    style = load_style("technical")
    gooch = style.shaders[style.mapping.atom]
    assert gooch.shader == "gooch" and style.shaders[style.mapping.connector].shader == "gooch"
    p = gooch.properties
    assert (p["cool"], p["warm"], p["alpha"], p["beta"]) == ((0, 0, 102), (102, 102, 0), 0.2, 0.6)
    assert [style.shaders[n].shader for n in style.mapping.post_effects] == ["outlinePost"]


def test_print_is_hatching_in_black_and_white(gl_ctx):
    style = load_style("print")
    assert style.shaders[style.mapping.atom].shader == "hatch"
    renderer = Renderer(gl_ctx, read_molecule(molecules_dir() / "caffeine.xyz"), style, size=(200, 150))
    image = renderer.render_image().astype(int)
    renderer.release()
    assert np.abs(image - image.mean(axis=2, keepdims=True)).max() <= 1     # no colour at all
    inside = image[foreground(image.astype(np.uint8))][:, 0]
    assert (inside < 60).mean() > 0.2 and (inside > 200).mean() > 0.1        # ink and paper


def test_technical_is_cool_and_warm(gl_ctx):
    style = load_style("technical")
    renderer = Renderer(gl_ctx, read_molecule(molecules_dir() / "caffeine.xyz"), style, size=(200, 150))
    image = renderer.render_image().astype(int)
    renderer.release()
    inside = image[foreground(image.astype(np.uint8))]
    warm = (inside[:, 0] > inside[:, 2] + 30).mean()
    cool = (inside[:, 2] > inside[:, 0] + 30).mean()
    assert warm > 0.1 and cool > 0.1
