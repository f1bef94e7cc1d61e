"""The cartoon is drawn into the shadow maps with half its tube's sample rings
(render/shadow_cartoon.py: coarse_tube): about half the triangles, the same shadow;
a quarter while the view moves."""
import json

import numpy as np

from molstyle.molecule import read_molecule
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style_data
from tests.conftest import REPO

SIZE = (320, 240)


def cartoon_only_education():
    data = json.loads((REPO / "stylesheets" / "education.json").read_text())
    data["rules"] = [{"select": {"protein": False}, "representation": "hidden"},
                     {"select": {"protein": True}, "representation": "cartoon"}]
    return load_style_data(data, name="education-cartoon")


def shadow_primitives(gl_ctx, renderer, moving=False) -> int:
    """Primitives the shadow pass draws for the renderer's current frame."""
    renderer.set_interacting(moving)
    frame = renderer.frame()
    renderer.shadows._drawn = None   # as after a move
    query = gl_ctx.query(primitives=True)
    with query:
        renderer.shadows.render(frame)
    return query.primitives


def test_the_cartoon_casts_its_shadow_with_half_the_triangles(gl_ctx, monkeypatch):
    molecule = read_molecule(REPO / "molecules" / "1crn.pdb")
    renderer = Renderer(gl_ctx, molecule, cartoon_only_education(), size=SIZE)
    coarse_image = renderer.render_image().astype(int)
    mesh = renderer._drawables.cartoon.mesh
    drawn = shadow_primitives(gl_ctx, renderer)
    assert drawn <= 0.55 * len(mesh.triangles), (drawn, len(mesh.triangles))
    moving = shadow_primitives(gl_ctx, renderer, moving=True)
    assert moving <= 0.3 * len(mesh.triangles), ("a moving view's cartoon shadow", moving)
    # the full tube's shadow (every ring) is the same picture but for a few contour pixels
    monkeypatch.setattr("molstyle.render.shadow_cartoon.coarse_tube", lambda mesh, step: mesh.triangles)
    full = Renderer(gl_ctx, molecule, cartoon_only_education(), size=SIZE)
    full_image = full.render_image().astype(int)
    assert shadow_primitives(gl_ctx, full) >= len(mesh.triangles)
    differ = (np.abs(full_image - coarse_image).max(axis=2) > 0).mean()
    assert differ < 0.01, f"{differ:.2%} of the pixels changed"
    for r in (renderer, full):
        r.release()
