"""The worker side: a chunk of molecule texts in, PNG bytes and timings out.

Runs in a pool process or a Dask worker. Each process makes one headless EGL
context on its first chunk and renders every later molecule with it; styles
are loaded once per process and kept. Only text arrives and only bytes leave,
so a worker's memory stays flat over a whole library. Nothing a molecule does
stops the chunk: its failure becomes that item's error message.
"""
import io
import os
import resource
import threading
import time
import warnings
from dataclasses import dataclass, replace
from typing import Dict, List, Optional, Sequence, Tuple

from PIL import Image

from molstyle.errors import MolstyleError
from molstyle.molecule.readers.records import Record, parse_record, parse_text

# A Dask worker with several threads must not render in two at once: one context.
_LOCK = threading.Lock()
_STYLES: Dict[Tuple[str, str], object] = {}


@dataclass(frozen=True)
class Task:
    """One molecule to render in some of the job's styles (indices into Job.styles)."""
    index: int
    input: str
    record: Optional[int]
    line: int            # the record's first line in its file (for messages)
    text: str
    styles: Tuple[int, ...]


@dataclass(frozen=True)
class Result:
    index: int
    style: int
    error: Optional[str]
    ms: float
    png: Optional[bytes]


@dataclass(frozen=True)
class ChunkResult:
    results: List[Result]
    worker: str           # host:pid
    peak_rss_kb: int      # the worker process's peak resident memory so far


def render_chunk(job, tasks: Sequence[Task]) -> ChunkResult:
    from molstyle.render.context import headless_context   # GL only inside a worker
    with _LOCK, warnings.catch_warnings():
        warnings.simplefilter("ignore")    # library notes would scramble the progress bar
        ctx = headless_context()
        results = [r for task in tasks for r in _render_task(job, task, ctx)]
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return ChunkResult(results, f"{os.uname().nodename}:{os.getpid()}", peak)


def _render_task(job, task: Task, ctx) -> List[Result]:
    started = time.perf_counter()
    try:
        molecule = _parse(task)
    except Exception as error:   # a broken record: every style of it fails alike
        message = _message(error)
        return [Result(task.index, k, message, 0.0, None) for k in task.styles]
    parse_ms = (time.perf_counter() - started) * 1000.0
    return [_render_style(job, task, k, molecule, ctx, parse_ms) for k in task.styles]


def _render_style(job, task, k, molecule, ctx, parse_ms) -> Result:
    from molstyle.render.headless import render_array
    started = time.perf_counter()
    try:
        style = _style(job, k)
        image = render_array(molecule, style, size=job.size, view=_view(job, molecule, style), ctx=ctx,
                             supersample=job.supersample, antialias=job.antialias)
        png = encode_png(image)
    except Exception as error:
        return Result(task.index, k, _message(error), 0.0, None)
    ms = parse_ms + (time.perf_counter() - started) * 1000.0
    return Result(task.index, k, None, round(ms, 2), png)


def _parse(task: Task):
    if task.record is None:
        return parse_text(task.text, os.path.basename(task.input), task.input)
    return parse_record(Record(task.record, task.line, task.text), task.input)


def _style(job, k: int):
    """The job's k-th style, loaded once per process (with --margin's framing if given)."""
    from molstyle.style.loader import load_style, load_style_text
    spec = job.styles[k]
    key = (spec.digest, repr(job.margin))
    if key not in _STYLES:
        style = load_style(spec.spec) if spec.builtin else load_style_text(spec.text, spec.spec)
        if job.margin is not None:
            style = replace(style, camera=replace(style.camera, margin=job.margin))
        _STYLES[key] = style
    return _STYLES[key]


def _view(job, molecule, style):
    """The camera view: the job's turn; with --fit, framed tightly on the visible atoms
    by the same code as `molview render --fit` (views/resolve.py)."""
    from molstyle.providers.camera import View, rotation_matrix
    view = View(rotation=rotation_matrix(*job.angles))
    if not job.fit:
        return view
    from molstyle.views.resolve import fitted
    return fitted(view, molecule, style, job.size[0] / job.size[1])


def encode_png(image) -> bytes:
    buffer = io.BytesIO()
    Image.fromarray(image, "RGB").save(buffer, format="PNG")
    return buffer.getvalue()


def _message(error: Exception) -> str:
    """One line for the manifest: bad input as it is, anything else with its type."""
    text = " ".join(str(error).split())
    return text if isinstance(error, MolstyleError) else f"{type(error).__name__}: {text}"
