"""The packaging config ships every data folder without setuptools warnings.

setuptools warns "Package 'molstyle.shaders.post' is absent from the `packages`
configuration ... would be ignored" for any folder under a listed package that
is not listed itself; the install log then fills with warnings about package data.
"""
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DATA = ("molstyle.shaders", "molstyle.stylesheets", "molstyle.molecules")   # data-only packages


def _config():
    return tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]


def _folders():
    """(package name, folder) for every folder below the packages setuptools is given."""
    config = _config()
    mapped = config.get("package-dir", {})
    for package in config["packages"]:
        top = REPO / mapped[package] if package in mapped else REPO / package.replace(".", "/")
        for folder in [top, *top.rglob("*")]:
            if folder.is_dir() and folder.name != "__pycache__" and not folder.name.startswith("."):
                relative = folder.relative_to(top).parts
                yield ".".join([package, *relative]), folder


def test_every_package_folder_is_listed():
    listed = set(_config()["packages"])
    missing = sorted({name for name, _ in _folders()} - listed)
    assert missing == [], f"add to [tool.setuptools] packages: {missing}"


def test_every_data_file_is_covered_by_package_data():
    config = _config()
    data = config["package-data"]
    uncovered = []
    for name, folder in _folders():
        patterns = data.get(name, [])
        for file in folder.iterdir():
            if file.is_file() and file.suffix not in (".py", ".pyc") and name.startswith(DATA) \
                    and not any(file.match(p) for p in patterns):
                uncovered.append(str(file.relative_to(REPO)))
    assert uncovered == []
