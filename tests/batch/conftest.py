"""Small SDF libraries made from the bundled molecules, and a guard against leaked processes."""
import numpy as np
import psutil
import pytest
from PIL import Image

from tests.conftest import BUNDLED_MOLECULES

SIZE = (64, 64)
SMALL = ["--size", f"{SIZE[0]}x{SIZE[1]}"]


def sample_records():
    """The bundled single-record SDF files' texts, without their '$$$$' lines."""
    texts = []
    for name in ("caffeine.sdf", "anthracene.sdf"):
        text = (BUNDLED_MOLECULES / name).read_text()
        texts.append(text.split("$$$$")[0].rstrip("\n") + "\n")
    return texts


def titled(text: str, title: str) -> str:
    return title + "\n" + text.split("\n", 1)[1]


def broken(text: str) -> str:
    """The same record with a counts line no reader accepts."""
    lines = text.split("\n")
    lines[3] = "xx yy  0  0  0  0  0  0  0  0999 V2000"
    return "\n".join(lines)


def write_library(path, count, broken_at=None, titles=None):
    """An SDF of `count` records named mol-1 ... (caffeine and anthracene taking turns)."""
    samples = sample_records()
    records = []
    for k in range(count):
        text = titled(samples[k % len(samples)], titles[k] if titles else f"mol-{k + 1}")
        records.append(broken(text) if k == broken_at else text)
    path.write_text("".join(r + "$$$$\n" for r in records))
    return path


def pixels(path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


def drawn(image: np.ndarray) -> int:
    """Pixels that are not the white background."""
    return int(np.any(image != 255, axis=2).sum())


def running_children(exclude=()):
    """This process's live descendants, less zombies and multiprocessing's resource tracker
    (one per interpreter, started with the first spawned process, by design for its lifetime)."""
    found = []
    for child in psutil.Process().children(recursive=True):
        try:
            if child.pid not in exclude and child.status() != psutil.STATUS_ZOMBIE \
                    and "multiprocessing.resource_tracker" not in " ".join(child.cmdline()):
                found.append(child)
        except psutil.NoSuchProcess:
            pass
    return found


def assert_no_processes_left(before=()):
    """Waits up to 5 s for the children started since `before` to end, then fails."""
    for _ in range(50):
        extra = running_children(before)
        if not extra:
            return
        psutil.wait_procs(extra, timeout=0.1)
    pytest.fail(f"processes left running: {[(p.pid, ' '.join(p.cmdline())[:200]) for p in extra]}")


@pytest.fixture(autouse=True)
def no_leaked_processes():
    """Every pool worker, Dask nanny and worker a test starts is gone when it ends."""
    before = {p.pid for p in running_children()}
    yield
    assert_no_processes_left(before)
