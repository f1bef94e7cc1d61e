"""ms/frame against atom count (1k to 1M) per geometry mode; see molstyle/bench/scaling.py.

    python bench/scaling.py --json bench/results/scaling.json --plot docs/images/scaling.png
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench.scaling import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
