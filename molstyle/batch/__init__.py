"""Batch rendering of whole molecule libraries: a process pool or a Dask cluster.

`render_batch(inputs, output, styles=...)` is the Python entry point; `molview
batch` is the same from the command line (docs/batch.md).
"""
from molstyle.batch.run import BatchResult, render_batch

__all__ = ["render_batch", "BatchResult"]
