"""Terms that are the same for every fragment of a draw are computed once on the CPU
(Shader.derive): llvmpipe would repeat them, and the pow() calls behind them, for
every fragment. The pictures stay bit-identical (the goldens of scientific,
advertisement and education are exact), and the per-fragment pow() calls go."""
import re

import numpy as np
import pytest

from molstyle.resources import shaders_dir
from molstyle.shading.registry import get


def shade_body(glsl: str) -> str:
    """The GLSL a fragment runs for a shader file: everything but its uniform lines."""
    text = (shaders_dir() / glsl).read_text()
    code = re.sub(r"//.*", "", text)
    return "\n".join(line for line in code.splitlines() if not line.strip().startswith("uniform"))


@pytest.mark.parametrize("name, pows", [("basic", 0), ("toon", 1)])
def test_per_fragment_pow_calls(name, pows):
    body = shade_body(get(name).glsl)
    assert body.count("pow(") == pows, f"{name}: {body.count('pow(')} pow() calls per fragment"


def test_basic_terms_are_the_shaders_former_float32_arithmetic():
    f = np.float32
    for smoothness, metallic in ((0.5, 0.2), (0.6, 0.1), (0.0, 1.0), (0.93, 0.0)):
        terms = get("basic").uniforms({**get("basic").defaults(), "smoothness": smoothness,
                                       "metallic": metallic})["u_basic_terms"]
        roughness = np.clip(f(1) - f(smoothness), f(0), f(1))
        alpha = min(roughness * roughness + f(0.07), f(1))
        expected = (alpha * alpha, (roughness + f(1)) * (roughness + f(1)) / f(8), f(0.25) + roughness,
                    f(1) - f(metallic))
        assert [f(t) for t in terms] == list(expected), (smoothness, metallic)
    assert "u_smoothness" not in shade_body("shading/basic.glsl")


def test_toon_levels_are_the_bands_diffuse_factors():
    toon = get("toon")
    values = {**toon.defaults(), "scale": 0.8, "bias": 0.3, "exponent": 2.0, "steps": 3}
    uniforms = toon.uniforms(values)
    top = 1.1 ** 2.0
    assert uniforms["u_toon_top"] == pytest.approx(top, rel=1e-6)
    levels = uniforms["u_toon_levels"]
    assert len(levels) == 32 and levels[3:] == (0.0,) * 29
    assert levels[:3] == pytest.approx([top * ((k + 1) / 3) ** 2.2 for k in range(3)], rel=1e-6)
    assert "#define TOON_MAX_STEPS 32" in (shaders_dir() / "shading" / "toon.glsl").read_text()
    assert toon.properties()["steps"].max == 32
