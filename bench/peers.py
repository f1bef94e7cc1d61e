"""Our renderer beside VTK's vtkMoleculeMapper on the same view; see molstyle/bench/peers.py.

    python bench/peers.py 4hhb --json bench/results/peers.json
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from molstyle.bench.peers import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
