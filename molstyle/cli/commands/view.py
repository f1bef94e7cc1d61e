"""`molview view` (also plain `molview [--style S ...] MOLECULE`): the interactive window."""
import sys
from dataclasses import replace
from pathlib import Path

from molstyle.cli.options import (ListAction, add_render_options, frame_index, is_quiet, parse_angles,
                                  parse_size, trailing_molecules, warn)
from molstyle.cli.stillopts import add_still_options, still_options
from molstyle.errors import MolstyleError

NAME = "view"
HELP = "open the molecule in a window; stylesheets reload live when saved"


def add_arguments(parser) -> None:
    parser.add_argument("molecule", nargs="?", help="molecule file (XYZ, PDB, mmCIF, SDF/MOL; .gz too) "
                                                    "or a bundled sample's name (caffeine, 4hhb.pdb)")
    add_render_options(parser, several_styles=True)
    parser.add_argument("--styles", nargs="+", action=ListAction, dest="style", metavar="STYLE",
                        help="several styles at once: --styles A B or --styles A,B (as --style A --style B)")
    parser.add_argument("--screenshots", default=".", metavar="FOLDER",
                        help="where S saves screenshots, shift+S stills and V views (default: the current folder)")
    add_still_options(parser)
    parser.add_argument("--view-file", metavar="FILE",
                        help="open at a saved view (V writes one; docs/views.md)")


def run(args) -> int:
    # the molecule, GL and glfw are imported only when a window is to open
    from molstyle.molecule import read_molecule
    from molstyle.providers.camera import View, rotation_matrix
    from molstyle.window.app import Window
    from molstyle.window.display import check_display
    from molstyle.window.styles import StyleSet

    if args.molecule is None:   # `--styles A B caffeine`: the list took the molecule
        args.style, found = trailing_molecules(args.style)
        if len(found) != 1:
            raise MolstyleError("the window needs one MOLECULE (a file or a bundled sample's name)")
        args.molecule = found[0]
    from molstyle.views.document import ViewDocument, load_view
    document = load_view(args.view_file) if args.view_file else ViewDocument()
    size = parse_size(args.size) if args.size is not None or document.size is None else document.size
    view = document.view.rotated(rotation_matrix(*parse_angles(args.view)))
    if args.orthographic is not None:
        view = replace(view, orthographic=args.orthographic)
    still = still_options(args)
    folder = Path(args.screenshots)
    if not folder.is_dir():
        raise MolstyleError(f"--screenshots {args.screenshots}: no such folder")
    check_display()   # say at once that no window can open, before reading anything
    molecule = read_molecule(args.molecule)
    styles = StyleSet(args.style or ["default"])
    for warning in list(molecule.warnings) + [w for s in styles.styles for w in s.style.warnings if s.loaded]:
        warn(warning)
    for live in styles.styles:   # a broken stylesheet opens anyway, to be edited live
        if live.error:
            print(f"molview: error: {live.error} (showing a neutral style until it loads)", file=sys.stderr)
    frame = frame_index(args.frame if args.frame is not None else document.frame, molecule.n_frames,
                        molecule.source)   # counted from 1, as in the title
    err = _ErrorsOnly(sys.stderr) if is_quiet() else sys.stderr
    with Window(molecule, styles, size=size, view=view, frame=frame, screenshot_dir=folder,
                geometry=args.geometry, err=err) as window:
        window.still_size, window.still_supersample = still
        return window.run()


class _ErrorsOnly:
    """--quiet for the window: its error lines pass, its notes (reloaded, hints) do not."""

    def __init__(self, stream):
        self.stream = stream

    def write(self, text: str) -> int:
        if "error:" in text:
            self.stream.write(text)
        return len(text)

    def flush(self) -> None:
        self.stream.flush()
