"""Where the work runs: Dask gives the process pool's pixels; one GL context per worker; kills resume."""
import csv
import logging
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from molstyle.batch import render_batch
from molstyle.batch.job import make_job
from molstyle.batch.worker import Task, render_chunk
from molstyle.cli.main import main
from tests.batch.conftest import SIZE, SMALL, assert_no_processes_left, pixels, running_children, write_library
from tests.conftest import REPO


def images(out):
    return {p.relative_to(out).as_posix(): pixels(p) for p in sorted(out.glob("*/*.png"))}


@pytest.fixture(scope="module")
def cluster():
    """A distributed.LocalCluster of 2 one-thread worker processes, closed (and checked gone) after."""
    from distributed import LocalCluster
    before = {p.pid for p in running_children()}
    local = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                         dashboard_address=None, silence_logs=logging.CRITICAL)
    yield local
    local.close()
    assert_no_processes_left(before)


def test_dask_gives_the_same_images_as_the_process_pool(tmp_path, cluster):
    library = write_library(tmp_path / "lib.sdf", 6)
    styles = ["default", "education"]
    pool = render_batch([library], tmp_path / "pool", styles=styles, size=SIZE, workers=2, chunk_size=1)
    dask = render_batch([library], tmp_path / "dask", styles=styles, size=SIZE, executor="dask",
                        scheduler=cluster.scheduler_address, chunk_size=1)
    assert pool.rendered == dask.rendered == 12
    from distributed import Client
    with Client(cluster, set_as_default=False) as client:
        cluster_pids = set(client.run(os.getpid).values())
    # both cluster workers rendered (and not a pool behind Dask's back)
    assert {int(w.rsplit(":", 1)[1]) for w in dask.peak_rss_kb} == cluster_pids and len(cluster_pids) == 2
    expected, got = images(tmp_path / "pool"), images(tmp_path / "dask")
    assert sorted(got) == sorted(expected) and len(got) == 12
    for name in expected:
        assert np.array_equal(got[name], expected[name]), name


def test_the_command_sends_work_to_a_scheduler_address(tmp_path, cluster, capsys):
    # --scheduler alone means --executor dask; --workers is the cluster's business then
    library = write_library(tmp_path / "lib.sdf", 2)
    out = tmp_path / "out"
    code = main(["batch", str(library), "-o", str(out), *SMALL, "--scheduler", cluster.scheduler_address,
                 "--workers", "7"])
    err = capsys.readouterr().err
    assert code == 0, err
    assert "2 molecules: 2 images rendered" in err
    assert len(list((out / "default").glob("*.png"))) == 2
    assert len(cluster.scheduler_info["workers"]) == 2


def test_the_command_starts_and_stops_its_own_local_cluster(tmp_path, capsys):
    library = write_library(tmp_path / "lib.sdf", 3)
    out = tmp_path / "out"
    code = main(["batch", str(library), "-o", str(out), *SMALL, "--executor", "dask", "--workers", "2", "--quiet"])
    assert code == 0, capsys.readouterr().err
    assert len(list((out / "default").glob("*.png"))) == 3
    # the autouse fixture checks that the nannies and workers are gone


def test_an_unreachable_scheduler_is_one_error_line(tmp_path, capsys):
    library = write_library(tmp_path / "lib.sdf", 1)
    code = main(["batch", str(library), "-o", str(tmp_path / "out"), "--scheduler", "tcp://127.0.0.1:9", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("molview: error: --scheduler tcp://127.0.0.1:9: cannot reach") \
        and err.count("\n") == 1


def test_a_worker_renders_every_chunk_in_one_context(tmp_path, monkeypatch):
    import molstyle.render.context as context
    made = []
    real = context._create
    monkeypatch.setattr(context, "_shared", None)
    monkeypatch.setattr(context, "_create", lambda: made.append(1) or real())
    library = write_library(tmp_path / "lib.sdf", 3, broken_at=1)
    texts = library.read_text().split("$$$$\n")[:3]
    job = make_job(["default", "scientific"], size=SIZE)
    tasks = [Task(k, str(library), k + 1, 1, text, (0, 1)) for k, text in enumerate(texts)]
    first = render_chunk(job, tasks[:2])
    second = render_chunk(job, tasks[2:])
    assert len(made) == 1
    assert [(r.index, r.style, r.png is not None) for r in first.results + second.results] == [
        (0, 0, True), (0, 1, True), (1, 0, False), (1, 1, False), (2, 0, True), (2, 1, True)]
    assert "expected the counts line" in first.results[2].error
    assert first.worker == second.worker and second.peak_rss_kb > 0


def _rows(path):
    try:
        with open(path, newline="") as handle:
            return list(csv.DictReader(handle))
    except FileNotFoundError:
        return []


def test_a_killed_run_resumes_and_completes(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 40)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "molstyle.cli.main", "batch", str(library), "-o", str(out), *SMALL,
               "--workers", "1", "--chunk", "2", "--quiet"]
    run = subprocess.Popen(command, cwd=REPO, start_new_session=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while len(_rows(out / "manifest.csv.part")) < 4 and run.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert run.poll() is None, f"the run ended before it could be killed: {run.stderr.read().decode()[-2000:]}"
    os.killpg(run.pid, signal.SIGKILL)           # the driver and its pool worker, mid-run
    run.wait(timeout=30)
    assert run.returncode == -signal.SIGKILL, run.stderr.read().decode()[-2000:]
    made_before = len(list((out / "default").glob("*.png")))
    assert 4 <= made_before < 40 and not (out / "manifest.csv").exists()

    resumed = render_batch([library], out, size=SIZE, workers=1, resume=True)
    assert resumed.ok and resumed.skipped >= 4 and resumed.rendered == 40 - resumed.skipped
    assert resumed.rendered < 40
    rows = _rows(out / "manifest.csv")
    assert [r["name"] for r in rows] == [f"mol-{k}" for k in range(1, 41)]
    assert {r["status"] for r in rows} <= {"ok", "skipped"}
    for row in rows:
        assert pixels(out / row["output"]).shape == (SIZE[1], SIZE[0], 3)
    assert not (out / ".tmp").exists()


def _exit_now(status):
    os._exit(status)   # a worker dying as a GL driver crash would kill it


def test_a_dead_pool_worker_is_replaced():
    from concurrent.futures.process import BrokenProcessPool
    from molstyle.batch.executors import ProcessExecutor
    pool = ProcessExecutor(1)
    try:
        pool.submit(_exit_now, 3)
        assert isinstance(pool.next_done().exception(), BrokenProcessPool)
        pool.submit(pow, 2, 5)
        assert pool.next_done().result() == 32
    finally:
        pool.close()


def test_a_lost_chunk_becomes_error_rows_and_the_run_goes_on(tmp_path):
    from concurrent.futures import Future
    from molstyle.batch import run as batch_run
    from molstyle.batch.inputs import count_molecules, expand, iter_entries
    from molstyle.batch.manifest import Journal, read_rows

    class LosingPool:
        """Loses the first chunk (as a dead worker would), renders the rest here."""
        workers, pending, futures = 1, 0, []

        def submit(self, fn, *args):
            future = Future()
            if not self.futures:
                future.set_exception(RuntimeError("lost"))
            else:
                future.set_result(fn(*args))
            self.futures.append(future)
            self.pending += 1
            return future

        def next_done(self):
            self.pending -= 1
            return self.futures[len(self.futures) - self.pending - 1]

    library = write_library(tmp_path / "lib.sdf", 4)
    files = expand([str(library)])
    out = tmp_path / "out"
    out.mkdir()
    job = make_job(["default"], size=SIZE)
    bar = batch_run._progress(4, quiet=True)
    state = batch_run._Run(job, out, batch_run.temp_dir(out), Journal(out), set(), bar)
    state.work(LosingPool(), batch_run._chunks(state.plan(iter_entries(files, count_molecules(files))), 2), 2)
    state.journal.close()
    rows = list(read_rows(out / "manifest.csv.part"))
    assert [r["status"] for r in rows] == ["error", "error", "ok", "ok"]
    assert rows[0]["error"] == "worker failed: RuntimeError: lost"
    assert sorted(p.name for p in (out / "default").glob("*.png")) == ["mol-3.png", "mol-4.png"]
