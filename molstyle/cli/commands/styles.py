"""`molview styles`: the built-in styles, one line each."""
from molstyle.style.loader import load_style
from molstyle.style.sources import builtin_names

NAME = "styles"
HELP = "list the built-in styles (use one with --style NAME, or extend it)"


def add_arguments(parser):
    pass


def run(args) -> int:
    names = builtin_names()
    width = max(map(len, names), default=0)
    for name in names:
        print(f"{name:<{width}}  {load_style(name).description}")
    return 0
