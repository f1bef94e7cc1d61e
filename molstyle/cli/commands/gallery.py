"""`molview gallery`: every style on every molecule, as PNGs and an index.html contact sheet."""
from pathlib import Path

from molstyle.cli.options import ListAction, QUIET_HELP, parse_angles, parse_size
from molstyle.errors import MolstyleError

NAME = "gallery"
HELP = "render every style on every molecule into PNGs and one index.html contact sheet"


def add_arguments(parser) -> None:
    parser.add_argument("--styles", nargs="+", action=ListAction, metavar="STYLE",
                        help="built-in style names or stylesheet paths, as A B or A,B "
                             "(default: every built-in style)")
    parser.add_argument("--molecules", nargs="+", action=ListAction, metavar="MOLECULE",
                        help="molecule files, or names of the bundled samples like caffeine.xyz, "
                             "as A B or A,B (default: every bundled sample)")
    parser.add_argument("-o", "--output", required=True, metavar="DIR",
                        help="folder for the images and index.html (made if missing)")
    parser.add_argument("--size", default="320x240", help="size of each image WIDTHxHEIGHT (default 320x240)")
    parser.add_argument("--view", default="0,0,0", metavar="X,Y,Z",
                        help="rotate every molecule by these angles in degrees about x, y, z")
    parser.add_argument("-q", "--quiet", action="store_true", help=QUIET_HELP)


def run(args) -> int:
    from molstyle.gallery import Progress, check_output, load_columns, load_rows, render_gallery
    size = parse_size(args.size)
    angles = parse_angles(args.view)
    output = Path(args.output)
    if output.exists() and not output.is_dir():
        raise MolstyleError(f"-o {args.output}: not a folder")
    # everything is read (and every mistake reported) before the first image renders
    columns = load_columns(args.styles)
    rows = load_rows(args.molecules)
    check_output(output, rows, columns)
    progress = Progress(len(columns) * len(rows), enabled=not args.quiet)
    index = render_gallery(columns, rows, output, size=size, angles=angles, progress=progress)
    print(index)
    return 0
