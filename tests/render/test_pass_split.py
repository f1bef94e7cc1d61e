"""The scene pass is timed in its parts (clear, impostor depth pre-pass, depth copy,
shading), so bench/passes.py and bench/fixed_cost.py show where a frame goes;
timing changes no pixel."""
import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.conftest import BUNDLED_MOLECULES

SIZE = (160, 120)


def frame(ctx, profile):
    renderer = Renderer(ctx, read_molecule(BUNDLED_MOLECULES / "water.xyz"), load_style("default"),
                        size=SIZE, profile=profile, geometry="impostor")
    renderer._drawables.use_prepass = True
    try:
        image = renderer.render_image()
        ctx.finish()
        return image, renderer.timer.results_ms()
    finally:
        renderer.release()


def test_the_scene_pass_reports_its_parts(gl_ctx):
    frame(gl_ctx, True)                      # llvmpipe's first query of a context is garbage
    _, passes = frame(gl_ctx, True)
    assert {"clear", "depth prepass", "depth copy", "scene"} <= set(passes)
    assert all(passes[name] is not None and passes[name] >= 0.0 for name in ("clear", "depth prepass", "scene"))


def test_timing_the_parts_changes_no_pixel(gl_ctx):
    timed, _ = frame(gl_ctx, True)
    plain, passes = frame(gl_ctx, False)
    assert passes == {} or all(v is None for v in passes.values())
    assert np.array_equal(timed, plain)
