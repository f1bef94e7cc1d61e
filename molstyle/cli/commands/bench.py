"""`molview bench`: FPS per style x molecule relative to the default style (molstyle.bench.fps)."""
from molstyle.bench import fps
from molstyle.cli.outputs import check_output_file

NAME = "bench"
HELP = "benchmark styles: FPS per style and molecule relative to 'default', GPU ms per pass"


def add_arguments(parser) -> None:
    fps.add_arguments(parser)


def run(args) -> int:
    # a run takes minutes: an output that cannot be written is said before it, not after
    for option in ("json", "csv", "plot"):
        path = getattr(args, option, None)
        if path is not None:
            check_output_file(path, f"--{option} {path}")
    return fps.run(args)
