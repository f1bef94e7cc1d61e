"""`molview`: one command, a subcommand per module in molstyle.cli.commands.

Each command module defines NAME, HELP, add_arguments(parser) and run(args) -> int.
`molview [--style S ...] MOLECULE` with no subcommand opens the window (`view`).
Bad input (MolstyleError) ends as one line on stderr and exit status 2.
"""
import argparse
import importlib
import os
import pkgutil
import sys
import warnings

from molstyle import __version__
from molstyle.errors import MolstyleError
from molstyle.cli import commands

DEFAULT_COMMAND = "view"


def _command_modules():
    found = {}
    for info in pkgutil.iter_modules(commands.__path__):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        if hasattr(module, "NAME"):
            found[module.NAME] = module
    return dict(sorted(found.items()))


def build_parser(modules) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="molview",
        description="Render molecules in the style a JSON stylesheet describes.",
        epilog="Without a command, `molview [--style S ...] MOLECULE` opens the window.",
    )
    parser.add_argument("--version", action="version", version=f"molview {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module in modules.items():
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Library warnings (a point light inside the molecule, say) as molview's own lines."""
    print(f"molview: warning: {' '.join(str(message).split())}", file=sys.stderr)


def main(argv=None) -> int:
    warnings.showwarning = _one_line_warning
    argv = list(sys.argv[1:] if argv is None else argv)
    modules = _command_modules()
    first = next((a for a in argv if not a.startswith("-")), None)
    if DEFAULT_COMMAND in modules and first is not None and first not in modules \
            and not any(a in ("-h", "--help", "--version") for a in argv[:1]):
        argv = [DEFAULT_COMMAND] + argv
    parser = build_parser(modules)
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return int(modules[args.command].run(args) or 0)
    except MolstyleError as error:
        print(f"molview: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `molview shaders | head`: the reader left, nothing to report
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
