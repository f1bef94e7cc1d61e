"""One Frame per frame reaches every pass; a post effect plugs in without the renderer core."""
import subprocess
import sys

from molstyle.render.frame import Frame
from molstyle.render.renderer import Renderer
from tests.conftest import REPO
from tests.scenes import light, molecule, style

WATER = molecule(["O", "H", "H"], [[0, 0, 0], [0.76, 0.59, 0], [-0.76, 0.59, 0]], [(0, 1), (0, 2)])


def test_every_pass_reads_the_same_frame(gl_ctx):
    renderer = Renderer(gl_ctx, WATER, style(post=[("edgePost", {})], lights=[light((0, 0, 10))]),
                        size=(64, 48), pixel_ratio=2.0)
    seen = []

    def spy(owner, name):
        original = getattr(owner, name)
        setattr(owner, name, lambda frame, *rest: seen.append((name, frame)) or original(frame, *rest))
    try:
        renderer.set_render_scale(0.5)
        for owner, name in ((renderer.shadows, "render"), (renderer._drawables, "draw_scene"),
                            (renderer.hull, "draw"), (renderer._chain, "run")):
            spy(owner, name)
        renderer.render_frame()
    finally:
        renderer.release()
    assert [name for name, _ in seen] == ["render", "draw_scene", "draw", "run"]
    frames = {id(frame) for _, frame in seen}
    frame = seen[0][1]
    assert len(frames) == 1 and isinstance(frame, Frame)
    assert frame.pixel_scale == 1.0 and frame.size == renderer.gbuffer.size
    assert frame.depth_range[0] < frame.depth_range[1]


NEW_EFFECT = '''
import numpy as np
from molstyle.render.effects import EffectPass, register_pass
from molstyle.render.headless import render_array
from molstyle.shading.properties import Float
from molstyle.shading.registry import PostEffect, register_post
from tests.render.test_frame import WATER
from tests.scenes import light, style

@register_post("invertPost")
class InvertPost(PostEffect):
    summary = "a test effect"
    strength = Float(1.0, min=0.0, max=1.0, help="unused")

runs = []

@register_pass("invertPost")
class InvertPass(EffectPass):
    glsl = ("post/copy.frag",)
    def run(self, post, properties):
        runs.append(post.frame.camera)
        post.draw(post.program("post/copy.frag"), post.output, {"color": post.color})

plain = render_array(WATER, style(lights=[light((0, 0, 10))]), size=(32, 24))
image = render_array(WATER, style(post=[("invertPost", {})], lights=[light((0, 0, 10))]), size=(32, 24))
assert len(runs) == 1 and np.array_equal(plain, image)
print("ok")
'''


def test_a_new_post_effect_is_a_declaration_and_a_pass(tmp_path):
    """Declared below the renderer, its pass registered for the same name: the chain runs
    it, the renderer core unchanged (in a fresh interpreter: the registries are global)."""
    out = subprocess.run([sys.executable, "-c", NEW_EFFECT], cwd=REPO, capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]
