"""GPU time of the ssaoPost pass alone, per draw, variants interleaved on the same frame.

    python bench/ssao_cost.py molecules/c60.xyz molecules/water.xyz --against b4869e6

One renderer per molecule renders the style once (advertisement by default);
then only the occlusion effect runs, many times, with the same input, output and
region the post chain gives it, each run with the chain's fill of the output
outside the region, from a finished GL to a finished GL: its wall milliseconds
(`total`: draws, clears and copies; not GL timer queries, see
bench/effect_cost.py). Then each draw alone, by fragment shader (a second run).
Variants, round-robin in every round so the machine's drift hits all:
  new     the pass as it is in this checkout, as a still frame;
  moving  the same while the view moves (`frame.interacting`: fewer taps);
  old     the pass of an older commit (`--against`: its Python pass module and
          its post/ssao* and post/blur_bilateral shaders from git), when given;
  half    a floor: one half-resolution pass over the region the occlusion covers
          that only fetches depth (what any half-resolution surface layout pays);
  copy    the floor: one full-resolution copy of the input over the region into
          the output, what any full-resolution post effect (the blend) pays.
Prints the median milliseconds of each, the ratios to `new` (of the medians, and
the median of the ratios within a round), and each variant's draws. The machine
is shared: read ratios within one run.
"""
import dataclasses
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from bench import effect_cost  # noqa: E402
from bench.effect_cost import CopyPass  # noqa: E402
from molstyle.render.targets import half_size  # noqa: E402

EFFECT, PASS_MODULE, PASS_CLASS = "ssaoPost", "molstyle/render/effects/ssao.py", "SSAOPass"
SHADERS = ("ssao", "blur_bilateral")   # prefixes of the pass's shaders in shaders/post/


class HalfDepthPass:
    """A floor: one half-resolution pass that fetches depth only, over the region
    grown as far as the occlusion's surface layout covers, into a one-float target
    (post/copy.frag reading the depth texture; its one bilinear read per texel)."""

    def __init__(self, grow: float):
        self.grow = grow

    def reach(self, post, properties):
        return 0

    def run(self, post, properties):
        _, fbo = post.scratch.get("floor-half-depth", half_size(post.size), components=1, dtype="f4")
        post.draw(post.program("post/copy.frag"), fbo, {"color": post.depth}, grow=self.grow)


class Moving:
    """The pass run on the frame as it is while the view moves."""

    def __init__(self, effect):
        self.effect = effect

    def reach(self, post, properties):
        return self.effect.reach(post, properties)

    def run(self, post, properties):
        self.effect.run(dataclasses.replace(post, frame=dataclasses.replace(post.frame, interacting=True)), properties)


def floors(post, properties, new) -> dict:
    reach = float(properties["radius"]) * post.size[1] + 4
    return {"moving": (Moving(new), post.programs), "half": (HalfDepthPass(reach + 24), post.programs),
            "copy": (CopyPass(), post.programs)}


def main(argv=None):
    effect_cost.main(__doc__.splitlines()[0], EFFECT, PASS_MODULE, PASS_CLASS, SHADERS, floors, argv)


if __name__ == "__main__":
    main()
