"""`render`'s view options: a saved view file, zoom, centre, fit.

The view is built in one order: the --view-file (or the default view), then
--view turns it further about the screen axes, --orthographic, --zoom, --center
or --center-on, and --fit last (it frames what the others left in view).
"""
from dataclasses import replace
from typing import Tuple

from molstyle.cli.options import frame_index, parse_angles, parse_size
from molstyle.errors import MolstyleError

FIT_HELP = ("frame the visible atoms tightly for this rotation (their outline fills 95 %% of the image "
            "in its tighter direction), replacing the view file's centre and extent; with --center-on, "
            "frame the selection")


def add_view_options(parser) -> None:
    parser.add_argument("--view-file", metavar="FILE",
                        help="a saved view (the window's V key writes one; docs/views.md): rotation, "
                             "zoom, centre, projection, frame and size; other options override it")
    parser.add_argument("--zoom", type=float, metavar="Z", help="magnify Z times (default 1: the fitted framing)")
    parser.add_argument("--center", metavar="X,Y,Z",
                        help="the point at the image centre, turned about, in the file's coordinates (ångström)")
    parser.add_argument("--center-on", metavar="SELECTION",
                        help='centre on the atoms a selection picks, in the rules\' selection syntax as JSON, '
                             'like \'{"residue": ["HEM"], "chain": ["A"]}\' (docs/rules.md)')
    parser.add_argument("--fit", action="store_true", help=FIT_HELP)


def view_from_args(args, molecule, style) -> Tuple[object, int, Tuple[int, int]]:
    """(camera View, frame index from 0, size) for `render`."""
    from molstyle.providers.camera import rotation_matrix
    from molstyle.views.document import ViewDocument, load_view
    from molstyle.views import resolve
    document = load_view(args.view_file) if args.view_file else ViewDocument()
    size = parse_size(args.size) if args.size is not None or document.size is None else document.size
    frame = frame_index(args.frame if args.frame is not None else document.frame, molecule.n_frames,
                        molecule.source or molecule.name)
    view = document.view
    if args.view is not None:
        view = view.rotated(rotation_matrix(*parse_angles(args.view)))
    if args.orthographic is not None:
        view = replace(view, orthographic=args.orthographic)
    if args.zoom is not None:
        if not args.zoom > 0 or args.zoom == float("inf"):
            raise MolstyleError(f"--zoom {args.zoom:g}: expected a number above 0, like 1.5")
        view = replace(view, zoom=args.zoom)
    aspect = size[0] / size[1]
    if args.center is not None and args.center_on is not None:
        raise MolstyleError("--center and --center-on: give one or the other")
    selection = resolve.parse_selection(args.center_on) if args.center_on else None
    if args.center is not None:
        view = replace(view, center=resolve.center_point(args.center), pan=(0.0, 0.0),
                       extent=None if args.view_file is None else view.extent)
    if args.fit:
        view = resolve.fitted(replace(view, center=view.center if args.center else None),
                              molecule, style, aspect, selection)
    elif selection is not None:
        view = resolve.centred(view, molecule, style, aspect, selection)
    return view, frame, size
