"""Command-line values shared by the commands: size, view angles, counts, lists, --quiet.

Numbers are matched by pattern before int() sees them, so no text (a
5000-digit "integer" included) can raise anything but a one-line message.
"""
import argparse
import os
import re
import sys
from typing import Tuple

from molstyle.errors import MolstyleError
from molstyle.render.limits import MAX_SIDE, MIN_SIDE

DEFAULT_SIZE = "1024x768"
VIEW_HELP = ("turn the molecule by these angles in degrees: first about the screen's x axis (right), "
             "then about its y axis (up), then about its z axis (toward you), starting from the "
             "default orientation (the file's axes; for crystals the clinographic view) or a --view-file's")
_WHOLE = re.compile(r"\s*([-+]?\d{1,9})\s*")   # more digits than any count here could use


def _shown(text: str, limit: int = 40) -> str:
    text = repr(text)
    return text if len(text) <= limit else text[:limit - 4] + "...'"


def parse_size(text: str, option: str = "--size") -> Tuple[int, int]:
    """`--size WxH` (None: the default size); `option` names the option in the message."""
    text = DEFAULT_SIZE if text is None else text
    match = re.fullmatch(r"\s*([-+]?\d+)\s*[xX×]\s*([-+]?\d+)\s*", text or "")
    expected = f"expected WIDTHxHEIGHT with each side {MIN_SIDE} to {MAX_SIDE} pixels, like 1024x768"
    if match:
        if any(side.startswith("-") or side.lstrip("+0") == "" for side in match.groups()):
            raise MolstyleError(f"{option} {_shown(text)}: the size must be positive, {expected}")
        if all(len(side.lstrip("+0")) <= 5 for side in match.groups()):
            width, height = int(match.group(1)), int(match.group(2))
            if MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE:
                return width, height
    raise MolstyleError(f"{option} {_shown(text)}: {expected}")


def whole_number(text: str) -> int:
    """An argparse type: a whole number of at most 9 digits, else a one-line usage error."""
    match = _WHOLE.fullmatch(text or "")
    if not match:
        raise argparse.ArgumentTypeError(f"expected a whole number, found {_shown(text)}")
    return int(match.group(1))


def parse_angles(text: str) -> Tuple[float, float, float]:
    """`--view X,Y,Z`: rotations in degrees about the x, then y, then z axes (None: none)."""
    if text is None:
        return 0.0, 0.0, 0.0
    parts = (text or "").split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if not 1 <= len(values) <= 3 or any(v != v or abs(v) == float("inf") for v in values):
        raise MolstyleError(f"--view {_shown(text)}: expected up to three angles in degrees, like 30,45,0")
    return tuple(values + [0.0] * (3 - len(values)))


def frame_index(number, n_frames: int, source: str) -> int:
    """`--frame N` (from 1; None: 1) as an index from 0, or one clear error."""
    number = 1 if number is None else int(number)
    if not 1 <= number <= n_frames:
        raise MolstyleError(f"--frame {number}: {source} has frames 1 to {n_frames} (counted from 1)")
    return number - 1


def add_render_options(parser, several_styles: bool = False) -> None:
    """several_styles: the window takes --style more than once (switched with keys 1-9)."""
    if several_styles:
        parser.add_argument("--style", action=ListAction, default=None, metavar="STYLE",
                            help="built-in style name (see `molview styles`) or stylesheet path; "
                                 "give it several times (or A,B) and switch with keys 1-9 and Tab "
                                 "(default: default)")
    else:
        parser.add_argument("--style", default="default",
                            help="built-in style name (see `molview styles`) or stylesheet path")
    parser.add_argument("--size", default=None, help=f"image size WIDTHxHEIGHT (default {DEFAULT_SIZE})")
    parser.add_argument("--view", default=None, metavar="X,Y,Z", help=VIEW_HELP)
    parser.add_argument("--frame", type=whole_number, default=None, metavar="N",
                        help="frame (model) number, counted from 1 as in the window's title (default 1)")
    parser.add_argument("--orthographic", action="store_true", default=None,
                        help="orthographic projection whatever the style says")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None,
                        help="atoms and bonds as triangle meshes or ray-cast impostors, whatever "
                             "the style's representation.geometry says (auto: by atom count)")


# -- lists: one way everywhere ---------------------------------------------------------

def split_list(values) -> list:
    """`A B`, `A,B` and `A,B C` all mean [A, B, (C)]; a value that is an existing file
    is kept whole (a path may hold a comma)."""
    items = []
    for value in values:
        if os.path.exists(value) or "," not in value:
            items.append(value)
        else:
            items += [part.strip() for part in value.split(",") if part.strip()]
    return items


class ListAction(argparse.Action):
    """A list option: `--styles A B`, `--styles A,B` and `--styles A --styles B` give [A, B]."""

    def __call__(self, parser, namespace, values, option_string=None):
        values = [values] if isinstance(values, str) else list(values)
        previous = getattr(namespace, self.dest, None)
        kept = list(previous) if previous and previous is not self.default else []
        setattr(namespace, self.dest, kept + split_list(values))


# -- --quiet: no progress, warnings or notes on stderr ---------------------------------

QUIET_HELP = "no progress, warnings or notes on stderr (errors still print)"
_quiet = [False]


def set_quiet(quiet: bool) -> None:
    _quiet[0] = bool(quiet)


def is_quiet() -> bool:
    return _quiet[0]


def note(text: str) -> None:
    """A line for the user on stderr (`molview: ...`), unless --quiet."""
    if not _quiet[0]:
        print(f"molview: {text}", file=sys.stderr, flush=True)


def warn(text: str) -> None:
    note(f"warning: {' '.join(str(text).split())}")


def trailing_molecules(values: list) -> tuple:
    """(styles, molecules): `--styles A B caffeine.xyz` hands argparse the molecule
    as one more style (a list option takes every word after it); the words at the
    end that name a molecule (a sample, or a file that is no .json) are given back."""
    from molstyle.molecule.samples import is_sample
    from molstyle.style.sources import builtin_names
    styles, molecules = list(values or []), []
    while styles:
        last = styles[-1]
        stem = last[:-5] if last.lower().endswith(".json") else last
        named_style = stem in builtin_names() or last.lower().endswith(".json")
        if named_style or not (is_sample(last) or os.path.isfile(last) or "." in os.path.basename(last)):
            break
        molecules.insert(0, styles.pop())
    return styles, molecules
