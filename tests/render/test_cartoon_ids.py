"""The cartoon in the object-ID target (outlinePost): one object per shader
instance, so it is lined where it meets the background and other objects."""
import json
from pathlib import Path

import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.render.scene import object_group
from molstyle.resources import stylesheets_dir
from molstyle.style.loader import load_style_text
from tests.scenes import erode

REPO = Path(__file__).resolve().parents[2]


def lined_default(**properties):
    doc = json.loads((stylesheets_dir() / "default.json").read_text())
    doc["shaders"] = doc["shaders"] + [{"name": "lines", "shader": "outlinePost", "properties": properties}]
    doc["mapping"] = {**doc["mapping"], "post_effects": ["lines"]}
    return load_style_text(json.dumps(doc))


def render_crambin(gl_ctx, style):
    renderer = Renderer(gl_ctx, read_molecule(REPO / "molecules" / "1crn.pdb"), style, size=(256, 192))
    image = renderer.render_image().astype(int)
    width, height = renderer.gbuffer.size
    ids = np.frombuffer(renderer.gbuffer.id.read(), np.uint8).reshape(height, width, 4)[::-1]
    instance = renderer._drawables.cartoon.groups[0].shader.instance
    renderer.release()
    return image, ids, instance


def test_the_cartoon_writes_its_instances_id(gl_ctx):
    image, ids, instance = render_crambin(gl_ctx, lined_default(line_color=[255, 0, 0], width=1.5))
    drawn = ids[..., 3] != 0
    assert 0.1 < drawn.mean() < 0.9                              # the cartoon, amid background
    assert (ids[drawn][:, 3] == object_group(instance)).all()    # crambin: all cartoon, one instance
    assert len(np.unique(ids[drawn][:, :3], axis=0)) == 1        # one object
    red = (image[..., 0] > 200) & (image[..., 1] < 80) & (image[..., 2] < 80)
    assert red.sum() > 200                                       # its silhouette is lined
    assert not red[erode(drawn, 3)].any()                        # and nothing inside it
