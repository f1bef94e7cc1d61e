"""Anti-aliasing (issue 13, point 3): FXAA after the effects blends silhouettes
in `molview render` by default and in the window; a resting window's jittered
frames average toward the supersampled image."""
import subprocess
import sys

import numpy as np
from PIL import Image

from molstyle.molecule import read_molecule
from molstyle.render.accumulate import FRAMES, Accumulation
from molstyle.render.antialias import jitter
from molstyle.render.headless import render_array
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES, REPO
from tests.scenes import dilate, foreground

SIZE = (320, 240)


def caffeine():
    return read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")


def outer_ring_blend(image, reference):
    """Of the background pixels just outside the un-anti-aliased silhouette, the
    fraction that the image blends with the molecule."""
    mask = foreground(reference)
    ring = dilate(mask, 1) & ~mask
    return float(foreground(image)[ring].mean())


def test_fxaa_blends_the_silhouette(gl_ctx):
    style = load_style("default")
    plain = render_array(caffeine(), style, size=SIZE, ctx=gl_ctx)
    smooth = render_array(caffeine(), style, size=SIZE, ctx=gl_ctx, antialias=True)
    assert outer_ring_blend(plain, plain) == 0.0
    assert outer_ring_blend(smooth, plain) > 0.25
    # and it leaves flat areas alone: the background and most of the molecule
    assert (smooth[~dilate(foreground(plain), 2)] == 255).all()
    changed = (np.abs(smooth.astype(int) - plain.astype(int)).max(axis=2) > 0)
    assert changed.mean() < 0.1


def test_molview_render_anti_aliases_by_default(tmp_path):
    outputs = []
    for extra in ([], ["--no-antialias"]):
        out = tmp_path / f"c{len(outputs)}.png"
        subprocess.run([sys.executable, "-m", "molstyle", "render", str(BUNDLED_MOLECULES / "caffeine.xyz"),
                        "-o", str(out), "--size", "320x240", *extra], check=True, cwd=REPO, capture_output=True)
        outputs.append(np.asarray(Image.open(out).convert("RGB")))
    assert outer_ring_blend(outputs[0], outputs[1]) > 0.25
    assert outer_ring_blend(outputs[1], outputs[1]) == 0.0


def test_jittered_accumulation_converges_to_the_supersampled_image(gl_ctx):
    style = load_style("default")
    reference = render_array(caffeine(), style, size=SIZE, ctx=gl_ctx, supersample=4).astype(float)
    renderer = Renderer(gl_ctx, caffeine(), style, size=SIZE, antialias=True)
    accumulation = Accumulation(gl_ctx, renderer.programs)
    errors = []
    try:
        for _ in range(FRAMES):
            renderer.jitter = jitter(accumulation.count)
            shown = renderer.render_frame()
            mean = accumulation.add(renderer.unfiltered, shown)
            errors.append(np.abs(renderer.read_pixels(mean).astype(float) - reference).mean())
    finally:
        accumulation.release()
        renderer.release()
    # (the first frame shown is FXAA's; the mean then takes over)
    assert errors[-1] < 0.5 * errors[0], errors
    assert errors[-1] <= min(errors) + 0.05, "the mean drifts away again"
    assert errors[FRAMES // 2] < errors[1]
