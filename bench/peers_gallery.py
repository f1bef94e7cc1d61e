"""molstyle, VTK and PyMOL side by side on the same views; see molstyle/bench/peers_gallery.py.

    python bench/peers_gallery.py --out docs/images
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench.peers_gallery import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
