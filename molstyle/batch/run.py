"""render_batch: a library of molecules in one or several styles, to PNGs, manifest and sheet.

The run, step by step: load the styles and check the inputs (exit 2 before any
work), count the molecules (for the progress bar), then stream them: each is
skipped (--resume, same hash), recorded as an error (unreadable) or put in a
chunk of texts for a worker. A few chunks are in flight at a time; results are
written atomically and journalled in input order. At the end the journal
becomes the manifest and the contact sheet is written from it.
"""
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterator, List, Optional, Sequence, Tuple

from molstyle import __version__
from molstyle.errors import MolstyleError
from molstyle.batch import manifest
from molstyle.batch.executors import check_executor, open_executor
from molstyle.batch.files import temp_dir, write_bytes
from molstyle.batch.inputs import count_molecules, expand, iter_entries
from molstyle.batch.job import Job, item_hash, make_job
from molstyle.batch.sheet import write_sheet
from molstyle.batch.worker import Task, render_chunk

MAX_CHUNK = 32
FLUSH_EVERY = 256   # molecules journalled between flushes, besides one per chunk


@dataclass
class BatchResult:
    out_dir: Path
    molecules: int
    rendered: int
    skipped: int
    failed: int
    seconds: float
    peak_rss_kb: Dict[str, int] = field(default_factory=dict)   # per worker (host:pid)
    first_rss_kb: Dict[str, int] = field(default_factory=dict)  # the same after its first chunk

    @property
    def ok(self) -> bool:
        return self.failed == 0

    @property
    def index(self) -> Path:
        return self.out_dir / "index.html"

    @property
    def manifest(self) -> Path:
        return self.out_dir / manifest.CSV


def render_batch(inputs: Sequence[str], output, styles: Sequence[str] = ("default",),
                 size: Tuple[int, int] = (256, 256), supersample: int = 1,
                 angles=(0.0, 0.0, 0.0), fit: bool = False, margin: Optional[float] = None,
                 antialias: bool = True, workers: Optional[int] = None,
                 executor: str = "process", scheduler: Optional[str] = None, resume: bool = False,
                 quiet: bool = True, chunk_size: Optional[int] = None) -> BatchResult:
    """Renders every molecule of `inputs` in every style into the folder `output`.

    inputs: SDF files (every record), molecule files, folders, globs, .txt/.csv path lists.
    styles: built-in names or stylesheet paths; angles: the view in degrees about x, y, z;
    fit: tight framing of each molecule's visible atoms (as `molview render --fit`);
    margin: the framing margin otherwise (the camera's `margin`, 1.0-4.0); antialias:
    FXAA after the effects (as `molview render`); workers: processes (default
    the CPU count); executor: "process" or "dask" (on `scheduler`, else a LocalCluster);
    resume: skip images an earlier run made with the same hash. Bad arguments raise
    MolstyleError before any work; a bad molecule is a failed row in the manifest.
    """
    started = time.perf_counter()
    inputs = [inputs] if isinstance(inputs, (str, Path)) else list(inputs)
    styles = [styles] if isinstance(styles, (str, Path)) else list(styles)
    workers = (os.cpu_count() or 1) if workers is None else int(workers)
    check_executor(executor, workers, scheduler)
    job = make_job([str(s) for s in styles], size, supersample, angles, fit, margin, antialias)
    files = expand(inputs)
    out_dir = _output_folder(Path(output))
    counts = count_molecules(files)
    done = manifest.previous_hashes(out_dir) if resume else set()
    pool = open_executor(executor, workers, scheduler)
    try:
        run = _Run(job, out_dir, temp_dir(out_dir), manifest.Journal(out_dir), done,
                   _progress(sum(counts.values()) * len(job.styles), quiet))
        try:
            chunk = chunk_size or max(1, min(MAX_CHUNK, sum(counts.values()) // (pool.workers * 4)))
            run.work(pool, _chunks(run.plan(iter_entries(files, counts)), chunk), 2 * pool.workers)
        finally:
            run.close()
    finally:
        pool.close()
    molecules = run.next_index   # the count was for the bar; a corrupt file may hold fewer
    result = BatchResult(out_dir, molecules, run.journal.counts[manifest.OK],
                         run.journal.counts[manifest.SKIPPED], run.journal.counts[manifest.ERROR],
                         time.perf_counter() - started, run.peaks, run.first_peaks)
    _finish(run, result, molecules)
    return result


def _output_folder(path: Path) -> Path:
    if path.exists() and not path.is_dir():
        raise MolstyleError(f"-o {path}: not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise MolstyleError(f"-o {path}: cannot make the folder ({error.strerror or error})") from None
    return path


def _progress(total: int, quiet: bool):
    from tqdm import tqdm
    return tqdm(total=total, unit="img", desc="molview batch", disable=quiet, file=sys.stderr,
                smoothing=0.1, mininterval=0.5, dynamic_ncols=True)


def _chunks(tasks: Iterator[Task], size: int) -> Iterator[List[Task]]:
    chunk = []
    for task in tasks:
        chunk.append(task)
        if len(chunk) == size:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


class _Run:
    """The driver's state: each molecule's rows until its turn in the journal, workers' memory."""

    def __init__(self, job: Job, out_dir: Path, tmp: Path, journal, done, bar):
        self.job, self.out_dir, self.tmp, self.journal, self.done, self.bar = \
            job, out_dir, tmp, journal, done, bar
        self.rows: Dict[int, List[dict]] = {}   # index -> one row per style
        self.left: Dict[int, int] = {}          # index -> styles still rendering
        self.next_index = 0                     # the journal has every row before it
        self.peaks: Dict[str, int] = {}
        self.first_peaks: Dict[str, int] = {}

    def plan(self, entries) -> Iterator[Task]:
        """Tasks for the molecules that need rendering; the others' rows are final at once."""
        for index, entry in enumerate(entries):
            rows = [self._row(index, entry, spec) for spec in self.job.styles]
            todo = tuple(k for k, row in enumerate(rows) if not self._settled(row, entry.error))
            self.rows[index], self.left[index] = rows, len(todo)
            if todo:
                yield Task(index, entry.input, entry.record, entry.line, entry.text, todo)
            self._flush()

    def close(self) -> None:
        self.bar.close()
        self.journal.close()

    def _row(self, index, entry, spec) -> dict:
        output = f"{spec.name}/{entry.name}.png"
        return {"index": index, "name": entry.name, "style": spec.name, "input": entry.input,
                "record": entry.record or "", "output": output, "status": "", "error": "",
                "ms": "", "hash": item_hash(entry.text, spec, self.job, output)}

    def _settled(self, row: dict, error: Optional[str]) -> bool:
        """An unreadable molecule fails, a --resume hit is skipped: neither goes to a worker."""
        if error:
            self._fail(row, error)
            return True
        if row["hash"] in self.done and (self.out_dir / row["output"]).is_file():
            row["status"] = manifest.SKIPPED
            self.bar.total -= 1
            return True
        return False

    def _fail(self, row: dict, error: str) -> None:
        row.update(status=manifest.ERROR, error=error, output="")
        self.bar.update(1)

    def work(self, pool, chunks, window: int) -> None:
        in_flight = {}
        for tasks in chunks:
            in_flight[pool.submit(render_chunk, self.job, tasks)] = tasks
            while pool.pending >= window:
                self._collect(pool.next_done(), in_flight)
        while pool.pending:
            self._collect(pool.next_done(), in_flight)
        self._flush()

    def _collect(self, future, in_flight) -> None:
        tasks = in_flight.pop(future)
        try:
            chunk = future.result()
        except Exception as error:   # the worker died or the cluster lost it: these items fail
            message = f"worker failed: {type(error).__name__}: {' '.join(str(error).split())}"
            for task in tasks:
                for k in task.styles:
                    self._fail(self.rows[task.index][k], message)
                self.left[task.index] = 0
        else:
            self.first_peaks.setdefault(chunk.worker, chunk.peak_rss_kb)
            self.peaks[chunk.worker] = max(self.peaks.get(chunk.worker, 0), chunk.peak_rss_kb)
            for result in chunk.results:
                self._store(result)
        self._flush()
        self.journal.flush()

    def _store(self, result) -> None:
        row = self.rows[result.index][result.style]
        if result.png is None:
            self._fail(row, result.error)
        else:
            path = self.out_dir / row["output"]
            try:
                write_bytes(path, result.png, self.tmp)
            except OSError as error:   # a full disk stops the run; --resume goes on from here
                raise MolstyleError(f"{path}: cannot write the image ({error.strerror or error})") from None
            row.update(status=manifest.OK, ms=f"{result.ms:.1f}")
            self.bar.update(1)
        self.left[result.index] -= 1

    def _flush(self) -> None:
        """Journal every finished molecule from the cursor on: the journal stays in input order."""
        while self.left.get(self.next_index) == 0:
            self.journal.write(self.rows.pop(self.next_index))
            del self.left[self.next_index]
            self.next_index += 1
            if self.next_index % FLUSH_EVERY == 0:   # long runs of --resume skips are kept too
                self.journal.flush()
        failed = self.journal.counts[manifest.ERROR]
        if failed:
            self.bar.set_postfix(failed=failed, refresh=False)


def _finish(run: _Run, result: BatchResult, molecules: int) -> None:
    """The manifest from the journal, then the contact sheet from the manifest."""
    job = run.job
    header = {"molstyle": __version__, "command": "batch", "options": job.options(),
              "summary": {"molecules": molecules, "rendered": result.rendered,
                          "skipped": result.skipped, "failed": result.failed,
                          "seconds": round(result.seconds, 3)}}
    csv_path = manifest.finish(run.journal, run.tmp, header)
    summary = (f"{molecules} molecules, {result.rendered} images rendered, {result.skipped} kept "
               f"from an earlier run, {result.failed} failed.")
    write_sheet(run.out_dir, manifest.read_rows(csv_path), molecules, [s.name for s in job.styles],
                job.size, run.tmp, summary)
    run.tmp.rmdir()
