"""`molview view` (also plain `molview [--style S ...] MOLECULE`): the interactive window."""
import sys
from pathlib import Path

from molstyle.cli.options import add_render_options, parse_angles, parse_size
from molstyle.errors import MolstyleError

NAME = "view"
HELP = "open the molecule in a window; stylesheets reload live when saved"


def add_arguments(parser) -> None:
    parser.add_argument("molecule", help="molecule file (XYZ, PDB, mmCIF, SDF/MOL; .gz too)")
    add_render_options(parser, several_styles=True)
    parser.add_argument("--screenshots", default=".", metavar="FOLDER",
                        help="where S saves screenshots (default: the current folder)")


def run(args) -> int:
    # the molecule, GL and glfw are imported only when a window is to open
    from molstyle.molecule import read_molecule
    from molstyle.providers.camera import View, rotation_matrix
    from molstyle.window.app import Window
    from molstyle.window.display import check_display
    from molstyle.window.styles import StyleSet

    size = parse_size(args.size)
    view = View(rotation=rotation_matrix(*parse_angles(args.view)), orthographic=args.orthographic)
    folder = Path(args.screenshots)
    if not folder.is_dir():
        raise MolstyleError(f"--screenshots {args.screenshots}: no such folder")
    check_display()   # say at once that no window can open, before reading anything
    molecule = read_molecule(args.molecule)
    styles = StyleSet(args.style or ["default"])
    for warning in list(molecule.warnings) + [w for s in styles.styles for w in s.style.warnings]:
        print(f"molview: warning: {warning}", file=sys.stderr)
    frame = (1 if args.frame is None else args.frame) - 1   # counted from 1, as in the title
    with Window(molecule, styles, size=size, view=view, frame=frame, screenshot_dir=folder,
                geometry=args.geometry) as window:
        return window.run()
