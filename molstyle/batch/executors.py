"""Where chunks run: a local process pool, or a Dask cluster (existing or local).

Both look the same to the run: submit(fn, *args) returns a future, next_done()
blocks for the first finished one, `workers` says how many work at once. The
run keeps only a few chunks in flight, so a huge library never sits in a queue.
Worker processes start fresh (spawn), never forked from a process that may
hold a GL context already.
"""
import logging
import multiprocessing
from concurrent import futures
from concurrent.futures.process import BrokenProcessPool
from typing import Optional

from molstyle.errors import MolstyleError

EXECUTORS = ("process", "dask")


class ProcessExecutor:
    def __init__(self, workers: int):
        self.workers = workers
        self._pending = set()
        self._pool = self._new_pool()

    def _new_pool(self):
        return futures.ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))

    def submit(self, fn, *args):
        try:
            future = self._pool.submit(fn, *args)
        except BrokenProcessPool:   # a worker died (its chunk's items fail): start a new pool
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = self._new_pool()
            future = self._pool.submit(fn, *args)
        self._pending.add(future)
        return future

    @property
    def pending(self) -> int:
        return len(self._pending)

    def next_done(self):
        done, _ = futures.wait(self._pending, return_when=futures.FIRST_COMPLETED)
        future = done.pop()
        self._pending.discard(future)
        return future

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor:
    """A Dask client on `scheduler`, or on a LocalCluster of `workers` one-thread processes."""

    def __init__(self, workers: int, scheduler: Optional[str] = None):
        try:
            from distributed import Client, LocalCluster, as_completed
        except ImportError:
            raise MolstyleError("--executor dask: needs Dask distributed "
                                "(pip install 'molstyle[batch]')") from None
        self.cluster = None
        if scheduler:
            self.client = _connect(Client, scheduler)
        else:
            self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=logging.CRITICAL)
            self.client = Client(self.cluster, set_as_default=False)
        self.workers = max(1, len(self.client.scheduler_info().get("workers", {})) or workers)
        self._done = as_completed(loop=self.client.loop)
        self._count = 0

    def submit(self, fn, *args):
        future = self.client.submit(fn, *args, pure=False)
        self._done.add(future)
        self._count += 1
        return future

    @property
    def pending(self) -> int:
        return self._count

    def next_done(self):
        future = next(self._done)
        self._count -= 1
        return future

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def _connect(client_class, address: str):
    try:
        return client_class(address, set_as_default=False, timeout="20s")
    except (OSError, TimeoutError) as error:
        raise MolstyleError(f"--scheduler {address}: cannot reach a Dask scheduler there "
                            f"({' '.join(str(error).split())})") from None


def check_executor(kind: str, workers: int, scheduler: Optional[str] = None) -> None:
    """Mistakes in the executor options, found before any work starts."""
    if kind not in EXECUTORS:
        raise MolstyleError(f"--executor {kind}: expected one of {', '.join(EXECUTORS)}")
    if scheduler and kind != "dask":
        raise MolstyleError(f"--scheduler {scheduler}: a scheduler address needs --executor dask")
    if workers < 1:
        raise MolstyleError(f"--workers {workers}: expected at least 1")


def open_executor(kind: str, workers: int, scheduler: Optional[str] = None):
    check_executor(kind, workers, scheduler)
    return DaskExecutor(workers, scheduler) if kind == "dask" else ProcessExecutor(workers)
