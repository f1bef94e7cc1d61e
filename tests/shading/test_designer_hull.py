"""The hull outline on the designer shaders (gooch, xtoon, hatch): the mixin's
properties draw what they do on toon and basic."""
import pytest

from tests.scenes import foreground
from tests.shading.probe import FRONT_LIGHT, SPHERE, render, stylesheet

NEW = ["gooch", "xtoon", "hatch"]


def drawn(gl_ctx, shader, **properties):
    return render(gl_ctx, SPHERE, stylesheet(shader, properties, lights=FRONT_LIGHT))


@pytest.mark.parametrize("shader", NEW)
def test_hull_size_draws_a_line_around_the_atom(gl_ctx, shader):
    plain = foreground(drawn(gl_ctx, shader, hull_size=0.0)).sum()
    hulled = foreground(drawn(gl_ctx, shader, hull_size=0.05)).sum()
    assert hulled > plain * 1.1


@pytest.mark.parametrize("shader", NEW)
def test_outline_color_colours_the_hull(gl_ctx, shader):
    image = drawn(gl_ctx, shader, hull_size=0.05, outline_color=[0, 255, 0])
    edge = image[64, 2:40]
    green = [p for p in edge if p[1] > 200 and p[0] < 40 and p[2] < 40]
    assert len(green) >= 2
