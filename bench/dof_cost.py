"""GPU time of the dofPost pass alone, variants interleaved on the same frame.

    python bench/dof_cost.py molecules/c60.xyz molecules/water.xyz --against d43145f

One renderer per molecule renders the style once (advertisement by default);
then only the depth-of-field pass runs, many times, with the same input, output
and region the post chain gives it (its region grown by the reach of the effects
before it), each run timed by the wall clock between two glFinish with the
chain's fill of the output outside the region (bench/effect_cost.py). Variants, round-robin in every round so the machine's drift hits all:
  new    the pass as it is in this checkout;
  old    the pass of an older commit (`--against`: its Python pass module and its
         post/dof_* shaders from git), when given;
  copy   the floor: one full-resolution copy of the input over the same region
         into the same output, what any full-resolution post effect pays.
Prints the median milliseconds of each, the ratios of the medians to `new` and
the median of the ratios within a round, and each variant's draws (timed in a
second run of the same pass, a glFinish after each).
"""
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from bench import effect_cost  # noqa: E402
from bench.effect_cost import CopyPass  # noqa: E402

EFFECT, PASS_MODULE, PASS_CLASS, SHADERS = "dofPost", "molstyle/render/effects/dof.py", "DOFPass", ("dof",)


def floors(post, properties, new) -> dict:
    return {"copy": (CopyPass(), post.programs)}


def main(argv=None):
    effect_cost.main(__doc__.splitlines()[0], EFFECT, PASS_MODULE, PASS_CLASS, SHADERS, floors, argv)


if __name__ == "__main__":
    main()
