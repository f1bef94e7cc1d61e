"""The window's poster-still options (Shift+S): size and supersampling."""
from typing import Optional, Tuple

from molstyle.cli.options import MAX_SIDE, parse_size
from molstyle.errors import MolstyleError

DEFAULT_SUPERSAMPLE = 2


def add_still_options(parser) -> None:
    parser.add_argument("--still-size", metavar="WxH", default=None,
                        help="size of the still shift+S saves, like 3840x2160 (default: twice the window's size)")
    parser.add_argument("--still-supersample", type=int, default=DEFAULT_SUPERSAMPLE, metavar="N",
                        help=f"supersampling of that still: N x N samples a pixel (default {DEFAULT_SUPERSAMPLE})")


def still_options(args) -> Tuple[Optional[Tuple[int, int]], int]:
    """(size or None, supersample), checked before the window opens."""
    size = None if args.still_size is None else parse_size(args.still_size, "--still-size")
    n = args.still_supersample
    largest = max(size) if size else 1
    if n < 1 or largest * n > MAX_SIDE:
        raise MolstyleError(f"--still-supersample {n}: needs a whole number from 1 to "
                            f"{max(1, MAX_SIDE // largest)}" + (f" at {size[0]}x{size[1]}" if size else ""))
    return size, n
