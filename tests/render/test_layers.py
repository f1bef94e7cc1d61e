"""Dependencies run one way (DESIGN.md §1): molecule <- shading declarations <- style
<- providers <- render <- front ends (cli, window, gallery, bench). Nothing below
imports above; the style loader (and `molview validate`) needs no OpenGL."""
import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import REPO

PACKAGE = REPO / "molstyle"
# the rank of each part of the package; a module may import its own rank or lower
LAYERS = {"errors": 0, "resources": 0, "fileio": 0, "molecule": 1, "shading": 2, "style": 3, "providers": 4, "geometry": 4,
          "render": 5, "cli": 6, "window": 6, "editor": 6, "gallery": 6, "bench": 6, "__main__": 7, "__init__": 7}


def part(module: str) -> str:
    return module.split(".")[1] if module.count(".") else "__init__"


def imports(path: Path):
    """(line, module) of every molstyle import in a file, function-level ones too."""
    module = ".".join(path.relative_to(REPO).with_suffix("").parts)
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:   # relative: from the file's own package
                base = ".".join(module.split(".")[:-node.level] + ([base] if base else []))
            names = [base]
        else:
            continue
        for name in names:
            if name == "molstyle" or name.startswith("molstyle."):
                yield node.lineno, name


def modules(under: str = ""):
    return sorted(p for p in (PACKAGE / under).rglob("*.py") if "__pycache__" not in p.parts)


def test_nothing_under_render_imports_a_front_end():
    found = [f"{p.relative_to(REPO)}:{line}: {name}" for p in modules("render")
             for line, name in imports(p) if part(name) in ("cli", "window", "gallery", "bench")]
    assert found == []


def test_shading_declarations_import_no_renderer():
    found = [f"{p.relative_to(REPO)}:{line}: {name}" for p in modules("shading")
             for line, name in imports(p) if part(name) == "render"]
    assert found == []


def test_every_import_points_down_the_layers():
    upward = []
    for path in modules():
        own = part(".".join(path.relative_to(REPO).with_suffix("").parts))
        for line, name in imports(path):
            if name != "molstyle" and LAYERS[part(name)] > LAYERS[own]:
                upward.append(f"{path.relative_to(REPO)}:{line}: {own} imports {name}")
    assert upward == []


def test_the_scan_sees_function_level_imports():
    """The scan can fail: it finds the CLI's import of the renderer inside run()."""
    found = [name for _, name in imports(PACKAGE / "cli" / "commands" / "render.py")]
    assert "molstyle.render.headless" in found


def loaded_after(code: str):
    """The sys.modules names a fresh interpreter holds after running `code`."""
    script = f"import sys, json\n{code}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True, check=True)
    return set(json.loads(out.stdout.strip().splitlines()[-1]))


@pytest.mark.parametrize("code", [
    "import molstyle.style.loader",
    "from molstyle.style.loader import load_style; load_style('advertisement'); load_style('education')",
    "from molstyle.cli.main import main; assert main(['validate', 'stylesheets/advertisement.json']) == 0",
])
def test_loading_a_style_imports_no_opengl(code):
    loaded = loaded_after(code)
    assert "moderngl" not in loaded
    # the CLI's size limits (render/limits.py, plain numbers) aside, no renderer module
    assert {m for m in loaded if m.startswith("molstyle.render")} <= {"molstyle.render", "molstyle.render.limits"}
