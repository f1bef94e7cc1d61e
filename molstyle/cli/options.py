"""Command-line values shared by the commands that render: size, view angles."""
import re
from typing import Tuple

from molstyle.errors import MolstyleError
from molstyle.render.limits import MAX_SIDE, MIN_SIDE


def parse_size(text: str) -> Tuple[int, int]:
    match = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text or "")
    if match:
        width, height = int(match.group(1)), int(match.group(2))
        if MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE:
            return width, height
    raise MolstyleError(f"--size {text!r}: expected WIDTHxHEIGHT with each side "
                        f"{MIN_SIDE} to {MAX_SIDE} pixels, like 1024x768")


def parse_angles(text: str) -> Tuple[float, float, float]:
    """`--view X,Y,Z`: rotations in degrees about the x, y and z axes."""
    parts = (text or "").split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if not 1 <= len(values) <= 3 or any(v != v or abs(v) == float("inf") for v in values):
        raise MolstyleError(f"--view {text!r}: expected up to three angles in degrees, like 30,45,0")
    return tuple(values + [0.0] * (3 - len(values)))


def add_render_options(parser, several_styles: bool = False) -> None:
    """several_styles: the window takes --style more than once (switched with keys 1-9)."""
    if several_styles:
        parser.add_argument("--style", action="append", default=None, metavar="STYLE",
                            help="built-in style name (see `molview styles`) or stylesheet path; "
                                 "give it several times and switch with keys 1-9 and Tab (default: default)")
    else:
        parser.add_argument("--style", default="default",
                            help="built-in style name (see `molview styles`) or stylesheet path")
    parser.add_argument("--size", default="1024x768", help="image size WIDTHxHEIGHT (default 1024x768)")
    parser.add_argument("--view", default="0,0,0", metavar="X,Y,Z",
                        help="rotate the molecule by these angles in degrees about x, y, z")
    parser.add_argument("--frame", type=int, default=0, help="frame (model) number, from 0")
    parser.add_argument("--orthographic", action="store_true", default=None,
                        help="orthographic projection whatever the style says")
    parser.add_argument("--geometry", choices=("auto", "mesh", "impostor"), default=None,
                        help="atoms and bonds as triangle meshes or ray-cast impostors, whatever "
                             "the style's representation.geometry says (auto: by atom count)")
