"""`molview render`: a molecule in a style to a PNG, headless through EGL."""
import sys
from pathlib import Path

from molstyle.cli.options import add_render_options, parse_angles, parse_size
from molstyle.errors import MolstyleError

NAME = "render"
HELP = "render a molecule to a PNG without a window (headless EGL)"


def add_arguments(parser) -> None:
    parser.add_argument("molecule", help="molecule file (XYZ, PDB, mmCIF, SDF/MOL; .gz too)")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    add_render_options(parser)
    parser.add_argument("--supersample", type=int, default=1, metavar="N",
                        help="render N times larger and average down: smooth edges for stills (default 1, as the window)")
    parser.add_argument("--no-antialias", dest="antialias", action="store_false",
                        help="no image-space anti-aliasing (FXAA) after the effects (default: on, as in the window)")


def run(args) -> int:
    from molstyle.render.headless import RenderValueError, render_to_png  # GL only when rendering
    size = parse_size(args.size)
    angles = parse_angles(args.view)
    output = Path(args.output)
    if output.suffix.lower() != ".png":
        raise MolstyleError(f"-o {args.output}: the output must be a .png file")
    if output.parent and not output.parent.exists():
        raise MolstyleError(f"-o {args.output}: folder {output.parent} does not exist")
    try:
        warnings = render_to_png(args.molecule, args.style, output, size=size, angles=angles,
                                 frame=args.frame, orthographic=args.orthographic,
                                 geometry=args.geometry, supersample=args.supersample,
                             antialias=args.antialias)
    except RenderValueError as error:   # the library's parameter is this command's option
        raise MolstyleError(f"--{error.name} {error.value}: {error.problem}") from None
    for warning in warnings:
        print(f"molview: warning: {warning}", file=sys.stderr)
    print(output)
    return 0
