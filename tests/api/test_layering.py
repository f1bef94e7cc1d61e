"""The API and the view documents are front ends: nothing below them imports them."""
import re

from tests.conftest import REPO

BELOW = ("molecule", "style", "shading", "providers", "render")
IMPORT = re.compile(r"^\s*(?:from|import)\s+molstyle\.(api|views|window|cli)\b", re.M)


def test_nothing_below_the_front_ends_imports_them():
    offenders = []
    for layer in BELOW:
        for path in (REPO / "molstyle" / layer).rglob("*.py"):
            offenders += [f"{path.relative_to(REPO)}: molstyle.{m}" for m in IMPORT.findall(path.read_text())
                          if m in ("api", "views")]
    assert not offenders, offenders


def test_the_api_is_only_reexported_at_the_top():
    users = [p.relative_to(REPO) for p in (REPO / "molstyle").rglob("*.py")
             if "molstyle.api" in p.read_text() and p.parent.name != "api" and p.name != "__init__.py"]
    assert users == []
