"""`molview batch`: a whole library in one or several styles, on a process pool or a Dask cluster."""
import sys

from molstyle.cli.options import parse_angles, parse_size

NAME = "batch"
HELP = ("render every molecule of SDF libraries, folders, globs or path lists into PNGs, "
        "a manifest and a paged index.html (process pool or Dask cluster)")


def add_arguments(parser) -> None:
    parser.add_argument("inputs", nargs="+", metavar="INPUT",
                        help="SDF files (every record), molecule files, folders, globs, or .txt/.csv path lists")
    parser.add_argument("-o", "--output", required=True, metavar="DIR",
                        help="folder for STYLE/NAME.png, manifest.csv/.json and index.html (made if missing)")
    parser.add_argument("--style", action="extend", nargs="+", metavar="STYLE",
                        help="built-in style names or stylesheet paths; one image per molecule and style "
                             "(default: default)")
    parser.add_argument("--size", default="256x256", help="image size WIDTHxHEIGHT (default 256x256)")
    parser.add_argument("--supersample", type=int, default=1, metavar="N",
                        help="render N times larger and average down (default 1)")
    parser.add_argument("--view", default="0,0,0", metavar="X,Y,Z",
                        help="rotate every molecule by these angles in degrees about x, y, z")
    parser.add_argument("--fit", action="store_true",
                        help="tight framing of each molecule's visible atoms, as `molview render --fit`")
    parser.add_argument("--margin", type=float, default=None, metavar="M",
                        help="frame each molecule so its outline fills 1/M of the smaller side, 1.0 to 4.0 "
                             "(default: the style's camera margin, 1.1)")
    parser.add_argument("--no-antialias", dest="antialias", action="store_false",
                        help="no image-space anti-aliasing (FXAA) after the effects (default: on, "
                             "as in `molview render`)")
    parser.add_argument("--workers", type=int, default=None, metavar="N",
                        help="worker processes (default: the CPU count; with --scheduler: the cluster's)")
    parser.add_argument("--executor", choices=("process", "dask"), default=None,
                        help="a local process pool (default) or Dask distributed")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="an existing Dask scheduler, like tcp://host:8786 (default with "
                             "--executor dask: a local cluster of --workers processes)")
    parser.add_argument("--chunk", type=int, default=None, metavar="N",
                        help="molecules sent to a worker at a time (default: by library size, at most 32)")
    parser.add_argument("--resume", action="store_true",
                        help="skip images an earlier run into DIR made with the same input, style and options")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no summary")


def run(args) -> int:
    from molstyle.batch import render_batch   # dask, tqdm and GL only when batch runs
    from molstyle.errors import MolstyleError
    if args.chunk is not None and args.chunk < 1:
        raise MolstyleError(f"--chunk {args.chunk}: expected at least 1")
    result = render_batch(args.inputs, args.output, styles=args.style or ["default"],
                          size=parse_size(args.size), supersample=args.supersample,
                          angles=parse_angles(args.view), fit=args.fit, margin=args.margin,
                          antialias=args.antialias, workers=args.workers,
                          executor=args.executor or ("dask" if args.scheduler else "process"),
                          scheduler=args.scheduler, resume=args.resume, quiet=args.quiet,
                          chunk_size=args.chunk)
    if not args.quiet:
        print(f"{result.molecules} molecules: {result.rendered} images rendered, {result.skipped} "
              f"kept from an earlier run, {result.failed} failed ({result.seconds:.1f} s)", file=sys.stderr)
    if result.failed:
        print(f"molview: {result.failed} image(s) failed; see {result.manifest}", file=sys.stderr)
    print(result.index)
    return 1 if result.failed else 0
