"""`molview`: one command, a subcommand per module in molstyle.cli.commands.

Each command module defines NAME, HELP, add_arguments(parser) and run(args) -> int.
`molview [--style S ...] MOLECULE` with no subcommand opens the window (`view`).
Bad input (MolstyleError) ends as one line on stderr and exit status 2.
"""
import argparse
import difflib
import importlib
import os
import pkgutil
import sys
import warnings
from pathlib import Path

from molstyle import __version__
from molstyle.cli.options import QUIET_HELP, set_quiet, warn
from molstyle.errors import MolstyleError
from molstyle.cli import commands
from molstyle.molecule.samples import is_sample, suggestion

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
        if "--quiet" not in p._option_string_actions:   # one --quiet, on every command
            p.add_argument("-q", "--quiet", action="store_true", help=QUIET_HELP)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Library warnings (a point light inside the molecule, say) as molview's own lines."""
    warn(message)


def main(argv=None) -> int:
    warnings.showwarning = _one_line_warning
    argv = list(sys.argv[1:] if argv is None else argv)
    modules = _command_modules()
    parser = build_parser(modules)
    first = first_word(argv, parser, modules)
    if DEFAULT_COMMAND in modules and first is not None and first not in modules \
            and not any(a in ("-h", "--help", "--version") for a in argv[:1]):
        mistyped = unknown_command(first, modules)
        if mistyped:
            print(f"molview: error: {mistyped}", file=sys.stderr)
            return 2
        argv = [DEFAULT_COMMAND] + argv
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    set_quiet(getattr(args, "quiet", False))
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


def first_word(argv, parser, modules):
    """The first argument that is neither an option nor an option's value (the
    window's options come before its molecule: `molview --style S caffeine.xyz`)."""
    view = parser._subparsers._group_actions[0].choices.get(DEFAULT_COMMAND) if DEFAULT_COMMAND in modules else None
    takes_value = {s for a in (view._actions if view else ()) if a.nargs != 0 for s in a.option_strings}
    skip = False
    for arg in argv:
        if skip:
            skip = False
        elif arg.startswith("-"):
            skip = arg in takes_value   # `--style=S` carries its own value
        else:
            return arg
    return None


def unknown_command(word: str, modules) -> str:
    """The one-line message for a word that is no command and no molecule, or ''.

    `molview MOLECULE` opens the window, so an existing file or a bundled sample's
    name is a molecule; a bare word (no folder, no file extension) that is neither
    is taken for a mistyped command."""
    if Path(word).exists() or is_sample(word) or Path(word).parent != Path(".") or Path(word).suffix:
        return ""
    close = difflib.get_close_matches(word, list(modules), n=1, cutoff=0.6)
    if close:
        return f"unknown command {word!r} (did you mean {close[0]!r}?)"
    sample = suggestion(word)
    if sample:
        return f"{word}: no such command, file or bundled sample{sample}"
    return f"unknown command {word!r} (commands: {', '.join(modules)}; or a molecule file to open in the window)"


if __name__ == "__main__":
    sys.exit(main())
