"""`molview`: one command, a subcommand per module in molstyle.cli.commands.

Each command module defines NAME, HELP, add_arguments(parser) and run(args) -> int.
`molview [--style S ...] MOLECULE` with no subcommand opens the window (`view`).
Bad input (MolstyleError), a bad argument or an output that cannot be written
(standard output on a full disk included) ends as one line on stderr and exit
status 2.
"""
import argparse
import importlib
import os
import pkgutil
import re
import sys
import warnings

from molstyle import __version__
from molstyle.errors import MolstyleError, printable
from molstyle.cli import commands

DEFAULT_COMMAND = "view"
# options whose value may start with "-" (`--size -5x10`, `--view -30,0,0`): joined as --size=-5x10
_SIGNED_VALUES = ("--size", "--view")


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
        parser.commands[name] = p
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """Library warnings (a point light inside the molecule, say) as molview's own lines."""
    print(f"molview: warning: {' '.join(str(message).split())}", file=sys.stderr)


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
    modules = _command_modules()
    first = next((a for a in argv if not a.startswith("-")), None)
    if DEFAULT_COMMAND in modules and first is not None and first not in modules \
            and not any(a in ("-h", "--help", "--version") for a in argv[:1]):
        argv = [DEFAULT_COMMAND] + argv
    parser = build_parser(modules)
    args, extra = parser.parse_known_args(_signed_values(argv))
    if extra:   # said by the command's own parser, so the line names the command
        parser.commands.get(args.command, parser).error(f"unrecognized arguments: {' '.join(extra)}")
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


if __name__ == "__main__":
    sys.exit(main())
