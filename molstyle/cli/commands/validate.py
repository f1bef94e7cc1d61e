"""`molview validate FILE...`: check stylesheets, every problem on its own line.

Exit 0 when every file is valid (warnings do not fail it), 2 otherwise.
Problems and warnings go to stderr as `file:line:col: message`, `ok` lines to stdout.
"""
import sys

from molstyle.errors import MolstyleError
from molstyle.style.loader import load_style
from molstyle.style.problems import StylesheetError

NAME = "validate"
HELP = "check stylesheets: JSON, keys, values and references, with line and column"


def add_arguments(parser):
    parser.add_argument("files", nargs="+", metavar="FILE",
                        help="stylesheet files (or built-in style names)")


def _check(name, quiet: bool = False) -> bool:
    """quiet: the errors only (no warnings, no `ok` lines); the exit status says the rest."""
    try:
        style = load_style(name)
    except StylesheetError as error:
        for line in ([] if quiet else list(error.warnings)) + list(error.errors):
            print(line, file=sys.stderr)
        return False
    except MolstyleError as error:
        print(error, file=sys.stderr)
        return False
    if quiet:
        return True
    for line in style.warnings:
        print(line, file=sys.stderr)
    print(f"{name}: ok" + (f", {len(style.warnings)} warning(s)" if style.warnings else ""))
    return True


def run(args) -> int:
    results = [_check(name, getattr(args, "quiet", False)) for name in args.files]
    return 0 if all(results) else 2
