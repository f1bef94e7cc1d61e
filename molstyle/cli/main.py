"""`molview`: one command, a subcommand per module in molstyle.cli.commands.

Each command module defines NAME, HELP, add_arguments(parser) and run(args) -> int.
`molview [--style S ...] MOLECULE` with no subcommand opens the window (`view`).
Bad input (MolstyleError), a bad argument or an output that cannot be written
(standard output on a full disk included) ends as one line on stderr and exit
status 2.
"""
import argparse
import difflib
import importlib
import os
import pkgutil
import re
import sys
import warnings
from pathlib import Path

from molstyle import __version__
from molstyle.cli.options import QUIET_HELP, set_quiet, warn
from molstyle.errors import MolstyleError, printable
from molstyle.cli import commands
from molstyle.molecule.samples import is_sample, suggestion

DEFAULT_COMMAND = "view"
# options whose value may start with "-" (`--size -5x10`, `--view -30,0,0`, `--center -1,2,3`): joined as --size=-5x10
_SIGNED_VALUES = ("--size", "--view", "--center", "--still-size", "--zoom")


class _Parser(argparse.ArgumentParser):
    """Usage mistakes as one line, `molview render: error: ...` (--help still shows the usage)."""

    def error(self, message):
        self.exit(2, printable(f"{self.prog}: error: {' '.join(message.split())}\n"))


def _command_modules():
    found = {}
    for info in pkgutil.iter_modules(commands.__path__):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        if hasattr(module, "NAME"):
            found[module.NAME] = module
    return dict(sorted(found.items()))


def build_parser(modules) -> argparse.ArgumentParser:
    parser = _Parser(
        prog="molview",
        description="Render molecules in the style a JSON stylesheet describes.",
        epilog="Without a command, `molview [--style S ...] MOLECULE` opens the window.",
    )
    parser.add_argument("--version", action="version", version=f"molview {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    parser.commands = {}
    for name, module in modules.items():
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        if "--quiet" not in p._option_string_actions:   # one --quiet, on every command
            p.add_argument("-q", "--quiet", action="store_true", help=QUIET_HELP)
        parser.commands[name] = p
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Library warnings (a point light inside the molecule, say) as molview's own lines."""
    warn(message)


def main(argv=None) -> int:
    warnings.showwarning = _one_line_warning
    if hasattr(sys.stdout, "reconfigure"):
        sys.stdout.reconfigure(errors="backslashreplace")   # a path that is not UTF-8 still prints
    real, sys.stdout = sys.stdout, _Stdout(sys.stdout)
    try:
        try:
            return _dispatch(list(sys.argv[1:] if argv is None else argv))
        finally:
            sys.stdout.flush()   # a full disk or a closed pipe shows here, not at interpreter exit
    except _StdoutFailed as failed:
        _discard_stdout(real)
        if isinstance(failed.error, BrokenPipeError):   # `molview shaders | head`: the reader left
            return 0
        print(f"molview: error: cannot write to standard output ({failed.error.strerror or failed.error})",
              file=sys.stderr)
        return 2
    finally:
        sys.stdout = real


class _StdoutFailed(Exception):
    def __init__(self, error: OSError):
        super().__init__(str(error))
        self.error = error


class _Stdout:
    """sys.stdout, with its write errors told apart from every other OSError."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as error:
            raise _StdoutFailed(error) from None

    def flush(self):
        try:
            self._stream.flush()
        except OSError as error:
            raise _StdoutFailed(error) from None

    def __getattr__(self, name):
        return getattr(self._stream, name)


def _dispatch(argv) -> int:
    argv = _signed_values(argv)
    modules = _command_modules()
    parser = build_parser(modules)
    first = first_word(argv, parser, modules)
    if DEFAULT_COMMAND in modules and first is not None and first not in modules \
            and not any(a in ("-h", "--help", "--version") for a in argv[:1]):
        mistyped = unknown_command(first, modules)
        if mistyped:
            print(printable(f"molview: error: {mistyped}"), file=sys.stderr)
            return 2
        argv = [DEFAULT_COMMAND] + argv
    args, extra = parser.parse_known_args(argv)
    if extra:   # said by the command's own parser, so the line names the command
        parser.commands.get(args.command, parser).error(f"unrecognized arguments: {' '.join(extra)}")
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


def _signed_values(argv):
    out, i = [], 0
    while i < len(argv):
        if argv[i] in _SIGNED_VALUES and i + 1 < len(argv) and re.match(r"-[\d.]", argv[i + 1]):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def _discard_stdout(stream) -> None:
    """What is still buffered for stdout goes nowhere, so the exit does not fail again."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
    except (OSError, ValueError, AttributeError):   # a stand-in stdout without a descriptor
        pass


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
