"""Dependencies run one way (DESIGN.md §1): molecule, shading declarations <- style
<- providers <- render <- views <- front ends (gallery, batch, window, editor, api, cli, bench).
Nothing below imports above; the style loader (and `molview validate`) needs no OpenGL.
LAYERS gives each top-level module its true rank: one above the highest of what it
imports (modules that import each other share one), so the table says where each
module really sits, and an import that lifts a module is a change the table must show."""
import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import REPO

PACKAGE = REPO / "molstyle"
# the rank of each part of the package; a module may import its own rank or lower
LAYERS = {"errors": 0, "resources": 0, "naming": 0,   # file-name patterns: plain strings
          "shading": 0,   # the effects' property declarations: plain data
          "fileio": 1, "molecule": 1,
          "geometry": 2,  # the cartoon's meshes from the residues (molecule)
          "style": 2, "providers": 3, "render": 4,
          "views": 5,     # view documents: read the renderer's atom styling; batch, window, api use them
          "gallery": 5,
          "batch": 6,     # --fit frames with views/resolve.py
          "window": 6, "editor": 6,   # the window opens the editor panel, the panel drives the window
          "api": 7,       # the Python API (molstyle.render_batch runs the batch), re-exported by __init__
          "cli": 7, "bench": 7,       # molview bench's commands parse their options with cli.options
          "__main__": 8, "__init__": 8}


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


def dependencies():
    """{part: the other parts it imports}, over every module of the package."""
    found = {}
    for path in modules():
        own = part(".".join(path.relative_to(REPO).with_suffix("").parts))
        found.setdefault(own, set()).update(part(n) for _, n in imports(path) if n != "molstyle")
        found[own].discard(own)
    return found


def true_ranks(found):
    """One above the highest rank imported; a cycle of parts shares one rank."""
    def reach(start):
        seen, todo = set(), [start]
        while todo:
            for d in found.get(todo.pop(), ()):
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        return seen
    reaches = {p: reach(p) for p in found}
    ranks = {}

    def rank(p):
        if p not in ranks:
            below = [d for d in reaches[p] if p not in reaches.get(d, ())]
            ranks[p] = 1 + max((rank(d) for d in below), default=-1)
        return ranks[p]
    return {p: rank(p) for p in found}


def test_the_table_lists_every_module_at_its_true_rank():
    assert LAYERS == true_ranks(dependencies())


def test_true_ranks_see_chains_and_cycles():
    """The rank computation can fail: a chain climbs, a cycle shares, a leaf is 0."""
    assert true_ranks({"a": set(), "b": {"a"}, "c": {"b", "d"}, "d": {"c"}, "e": {"c"}}) == \
        {"a": 0, "b": 1, "c": 2, "d": 2, "e": 3}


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


@pytest.mark.parametrize("options,name", [({"frame": 3}, "frame"), ({"supersample": 0}, "supersample")])
def test_library_errors_name_no_command_line_flag(gl_ctx, options, name):
    """render_array is a library call: its errors name its own parameters; `molview
    render` words them as its options (tests/cli/test_render_cli.py)."""
    from molstyle.errors import MolstyleError
    from molstyle.render.headless import render_array
    from molstyle.style.loader import load_style
    from tests.scenes import molecule
    with pytest.raises(MolstyleError) as caught:
        render_array(molecule(["O"], [[0, 0, 0]]), load_style("default"), size=(32, 24), ctx=gl_ctx, **options)
    assert str(caught.value).startswith(f"{name} ") and "--" not in str(caught.value)
