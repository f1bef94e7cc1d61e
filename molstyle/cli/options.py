"""Command-line values shared by the commands that render: size, view angles."""
import re
from typing import Tuple

from molstyle.errors import MolstyleError

MIN_SIDE, MAX_SIDE = 16, 8192
DEFAULT_SIZE = "1024x768"
VIEW_HELP = ("turn the molecule by these angles in degrees: first about the screen's x axis (right), "
             "then about its y axis (up), then about its z axis (toward you), starting from the "
             "default orientation (the file's axes; for crystals the clinographic view) or a --view-file's")


def parse_size(text: str, option: str = "--size") -> Tuple[int, int]:
    text = DEFAULT_SIZE if text is None else text
    match = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text or "")
    if match:
        width, height = int(match.group(1)), int(match.group(2))
        if MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE:
            return width, height
    raise MolstyleError(f"{option} {text!r}: expected WIDTHxHEIGHT with each side "
                        f"{MIN_SIDE} to {MAX_SIDE} pixels, like 1024x768")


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
        raise MolstyleError(f"--view {text!r}: expected up to three angles in degrees, like 30,45,0")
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
        parser.add_argument("--style", action="append", default=None, metavar="STYLE",
                            help="built-in style name (see `molview styles`) or stylesheet path; "
                                 "give it several times and switch with keys 1-9 and Tab (default: default)")
    else:
        parser.add_argument("--style", default="default",
                            help="built-in style name (see `molview styles`) or stylesheet path")
    parser.add_argument("--size", default=None, help=f"image size WIDTHxHEIGHT (default {DEFAULT_SIZE})")
    parser.add_argument("--view", default=None, metavar="X,Y,Z", help=VIEW_HELP)
    parser.add_argument("--frame", type=int, default=None, metavar="N",
                        help="frame (model) number, counted from 1 as in the window's title (default 1)")
    parser.add_argument("--orthographic", action="store_true", default=None,
                        help="orthographic projection whatever the style says")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None,
                        help="atoms and bonds as triangle meshes or ray-cast impostors, whatever "
                             "the style's representation.geometry says (auto: by atom count)")
