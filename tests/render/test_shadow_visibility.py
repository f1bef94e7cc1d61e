"""`advertisement`'s soft shadow is visible where one atom shades another (issue 13,
point 4: "shadows are faint"), whatever the size of the molecule around them.

The PCF disc was a fixed share of the shadow map, i.e. of the molecule's bounding
sphere: in a protein-sized scene it spread wider than a ball-and-stick atom and
washed the shadow that atom casts on its bonded neighbour out to a smudge. A pair
of atoms along the light, with two far atoms widening the bounds to ~110 Å, is
rendered with the style's shadow and without (post effects off, to see the
shadow alone)."""
import dataclasses

import numpy as np
import pytest

from molstyle.providers.camera import View
from molstyle.render.renderer import Renderer
from molstyle.style.loader import load_style
from tests.scenes import molecule

SIZE = (400, 300)
SHADED = 2.0          # per 255: a pixel the shadow darkens


def advertisement(shadow):
    style = load_style("advertisement")
    lights = tuple(dataclasses.replace(light, shadow=shadow) if light.shadow != "none" else light
                   for light in style.lights)
    return dataclasses.replace(style, lights=lights,
                               mapping=dataclasses.replace(style.mapping, post_effects=()))


def pair_along_the_light(far):
    """Atom 0 in front, atom 1 1.5 Å behind it along the key light, a third bonded
    to the side; `far` > 0 adds two atoms that far out (and back)."""
    key = np.array(load_style("advertisement").lights[0].position, float)
    key /= np.linalg.norm(key)
    behind = -1.5 * key
    positions = [np.zeros(3), behind, behind + np.array([-1.2, -0.8, 0.0])]
    if far:
        positions += [np.array([far, 0.0, -far]), np.array([-far, 0.0, -far])]
    return molecule(["C"] * len(positions), positions, bonds=[(0, 1), (1, 2)]), behind


def shadow_darkening(gl_ctx, far):
    mol, behind = pair_along_the_light(far)
    images = []
    for shadow in ("none", "soft"):
        renderer = Renderer(gl_ctx, mol, advertisement(shadow), size=SIZE)
        renderer.set_view(View(center=tuple(float(v) for v in behind), extent=3.0))
        images.append(renderer.render_image().astype(int))
        renderer.release()
    darker = (images[0] - images[1]).mean(axis=2)
    shaded = darker > SHADED
    assert shaded.sum() > 300, f"only {shaded.sum()} pixels shaded"
    return darker[shaded]


@pytest.mark.parametrize("far", [0, 40])
def test_an_atom_visibly_shades_the_one_behind_it(gl_ctx, far):
    shade = shadow_darkening(gl_ctx, far)
    # main (d43145f), far 40 (bounds ~57 Å in radius): mean 11.7, darkest tenth 21
    assert shade.mean() >= 18.0, f"the shadow darkens by {shade.mean():.1f}/255 on average"
    assert np.percentile(shade, 90) >= 35.0, f"its darkest tenth by {np.percentile(shade, 90):.1f}/255"
