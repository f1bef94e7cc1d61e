"""`molview styles`: the built-in styles, one line each; `--path NAME` / `--print NAME`
to start a stylesheet of your own from one (`molview styles --print education > mine.json`)."""
import sys

from molstyle.style.loader import load_style
from molstyle.style.sources import builtin_names, resolve_builtin

NAME = "styles"
HELP = "list the built-in styles (use one with --style NAME, or extend it)"


def add_arguments(parser):
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--path", metavar="NAME", help="print the file of built-in style NAME")
    which.add_argument("--print", metavar="NAME", dest="print_name",
                       help="print the stylesheet of built-in style NAME, to start your own from it")


def run(args) -> int:
    if args.path:
        print(resolve_builtin(args.path).path)
        return 0
    if args.print_name:
        sys.stdout.write(resolve_builtin(args.print_name).path.read_text(encoding="utf-8"))
        return 0
    names = builtin_names()
    width = max(map(len, names), default=0)
    for name in names:
        print(f"{name:<{width}}  {load_style(name).description}")
    return 0
