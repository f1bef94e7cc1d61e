"""`molview render`: a molecule in a style to a PNG, headless through EGL."""
from pathlib import Path

from molstyle.cli.options import add_render_options, is_quiet, parse_size, warn, whole_number
from molstyle.cli.outputs import check_output_file
from molstyle.cli.progress import Elapsed
from molstyle.cli.viewopts import add_view_options, view_from_args
from molstyle.errors import MolstyleError
from molstyle.molecule.samples import resolve_molecule

NAME = "render"
HELP = "render a molecule to a PNG without a window (headless EGL)"


def add_arguments(parser) -> None:
    parser.add_argument("molecule", help="molecule file (XYZ, PDB, mmCIF, SDF/MOL; .gz too) "
                                         "or a bundled sample's name (caffeine, 4hhb.pdb)")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    add_render_options(parser)
    add_view_options(parser)
    parser.add_argument("--supersample", type=whole_number, default=1, metavar="N",
                        help="render N times larger and average down: smooth edges for stills (default 1, as the window)")
    parser.add_argument("--no-antialias", dest="antialias", action="store_false",
                        help="no image-space anti-aliasing (FXAA) after the effects (default: on, as in the window)")


def run(args) -> int:
    from molstyle.molecule import read_molecule
    from molstyle.render.headless import RenderValueError, render_array, save_png  # GL only when rendering
    from molstyle.style.loader import load_style
    output = Path(args.output)
    if output.suffix.lower() != ".png":
        raise MolstyleError(f"-o {args.output}: the output must be a .png file")
    if output.parent and not output.parent.exists():
        raise MolstyleError(f"-o {args.output}: folder {output.parent} does not exist")
    if args.size is not None:
        parse_size(args.size)   # a bad size is reported before anything is read
    check_output_file(output, f"-o {args.output}", inputs=[resolve_molecule(args.molecule), args.style])
    try:
        with Elapsed(f"rendering {output}", f"rendered {output}", enabled=not is_quiet()):
            molecule = read_molecule(args.molecule)
            style = load_style(args.style)
            view, frame, size = view_from_args(args, molecule, style)
            image = render_array(molecule, style, size=size, frame=frame, view=view, geometry=args.geometry,
                                 supersample=args.supersample, antialias=args.antialias)
            save_png(image, output)
    except RenderValueError as error:   # the library's parameter is this command's option
        raise MolstyleError(f"--{error.name} {error.value}: {error.problem}") from None
    for warning in list(molecule.warnings) + list(getattr(style, "warnings", ())):
        warn(warning)
    print(output)
    return 0
