"""`molview edit STYLESHEET MOLECULE`: the window with the style editor panel open."""
from pathlib import Path

from molstyle.cli.options import parse_angles, parse_size, warn
from molstyle.errors import MolstyleError

NAME = "edit"
HELP = "open the molecule in a window with the style editor panel (docs/editor.md)"


def add_arguments(parser) -> None:
    parser.add_argument("stylesheet", help="the stylesheet to edit: a file (a new .json file is created "
                        "empty) or a built-in style (read-only: save it as a new file)")
    parser.add_argument("molecule", help="molecule file (XYZ, PDB, mmCIF, SDF/MOL; .gz too) "
                                         "or a bundled sample's name (caffeine, 4hhb.pdb)")
    parser.add_argument("--size", default="1280x800", help="window size WxH (default 1280x800)")
    parser.add_argument("--view", default="0,0,0", help="initial rotation X,Y,Z in degrees")


def run(args) -> int:
    from molstyle.editor.panel import load_imgui
    from molstyle.molecule import read_molecule
    from molstyle.providers.camera import View, rotation_matrix
    from molstyle.window.app import Window
    from molstyle.window.display import check_display
    from molstyle.window.styles import StyleSet

    load_imgui()   # say at once that the editor cannot run, before opening anything
    size = parse_size(args.size)
    view = View(rotation=rotation_matrix(*parse_angles(args.view)))
    _create_if_new(args.stylesheet)
    check_display()
    molecule = read_molecule(args.molecule)
    styles = StyleSet([args.stylesheet])
    for warning in list(molecule.warnings) + (list(styles.current.style.warnings) if styles.current.loaded else []):
        warn(warning)
    with Window(molecule, styles, size=size, view=view) as window:
        window.toggle_editor()
        return window.run()


def _create_if_new(spec: str) -> None:
    """A .json path that does not exist yet starts as the empty stylesheet `{}`."""
    path = Path(spec)
    if path.suffix.lower() != ".json" or path.exists() or ("/" not in spec and "\\" not in spec
                                                           and _is_builtin(spec)):
        return
    if not path.parent.is_dir():
        raise MolstyleError(f"{spec}: no such folder for a new stylesheet")
    path.write_text("{}\n", encoding="utf-8")


def _is_builtin(spec: str) -> bool:
    from molstyle.style.sources import builtin_names
    return spec[:-5] in builtin_names()
