"""tests/mutants.py stays runnable: every mutant's text is in its file exactly once, and
the list holds the mutants issue #16 names (running them is `python tests/mutants.py`)."""
import pytest

from tests.conftest import REPO
from tests.mutants import MUTANTS

NAMED_IN_THE_ISSUE = (
    "random-normal reflection", "no 1/(1+depth)", "inverted", "aspect correction", "offsets doubled",
    "on the rim", "intensity ignored", "exponent k ignored", "blur disabled", "not bilateral",
    "no gamma in (a+b)^g", "light colour ignored", "floor -> round", "offsets x0.25",
    "near transition swapped", "far transition swapped", "depth gradient along x only",
    "normal gradient along x only")


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_the_mutant_applies(mutant):
    assert (REPO / mutant.path).read_text().count(mutant.old) == 1
    assert mutant.tests and all((REPO / t).exists() for t in mutant.tests)


def test_the_issues_mutants_are_listed():
    names = " | ".join(m.name for m in MUTANTS)
    assert [n for n in NAMED_IN_THE_ISSUE if n not in names] == []
    assert any(m.path.startswith("molstyle/molecule/") for m in MUTANTS), "no reader mutant"
