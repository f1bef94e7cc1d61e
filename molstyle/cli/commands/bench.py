"""`molview bench`: FPS per style x molecule relative to the default style (molstyle.bench.fps)."""
from molstyle.bench import fps

NAME = "bench"
HELP = "benchmark styles: FPS per style and molecule relative to 'default', GPU ms per pass"


def add_arguments(parser) -> None:
    fps.add_arguments(parser)


def run(args) -> int:
    return fps.run(args)
