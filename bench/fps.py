"""FPS per style x molecule relative to `default` (same as `molview bench`); see molstyle/bench/fps.py.

    python bench/fps.py --json bench/results/fps.json
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench.fps import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
