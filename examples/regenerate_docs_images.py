"""Regenerate every image README.md and docs/*.md show from docs/images/ (issue 13).

Not the benchmark plots (bench_*.png, scaling*.png): those come from benchmark runs
(docs/benchmark.md). The rest, in one go:

  outlines.png, outlines_steps.png   examples/outlines.py
  dof_before_after.png               examples/dof_before_after.py
  shaders.png                        examples/shaders.py
  peers_*.png                        bench/peers_gallery.py (the `peers` and `pymol` extras)
  gallery.png                        `molview gallery` in headless Chromium, no scrollbars
  window.png, editor.png             the real window under Xvfb, grabbed from the X screen

    .venv/bin/python examples/regenerate_docs_images.py [--out docs/images] [--only NAME ...]

Needs chromium, Xvfb and xdotool (apt-get install -y chromium xvfb xdotool).
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from PIL import Image, ImageGrab

REPO = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
# the README's contact sheet: one column per kind of look (the three education
# outlines are compared in outlines.png; the full sheet is `molview gallery` itself)
GALLERY_STYLES = ("default", "education", "scientific", "advertisement", "ligand-spotlight",
                  "illustrative", "technical", "print")
GALLERY_MOLECULES = ("caffeine.xyz", "c60.xyz", "4hhb.pdb")
GALLERY_SIZE = "200x150"
WINDOW_SIZE = (640, 480)
EDITOR_SIZE = (1280, 760)


def run(*command, **options):
    print("+", " ".join(str(part) for part in command), flush=True)
    subprocess.run([str(part) for part in command], check=True, cwd=REPO, **options)


def examples(out: Path) -> None:
    for script in ("examples/outlines.py", "examples/dof_before_after.py", "examples/shaders.py"):
        run(sys.executable, script, "--out", out)


def peers(out: Path) -> None:
    run(sys.executable, "bench/peers_gallery.py", "--out", out)


def gallery(out: Path) -> None:
    with tempfile.TemporaryDirectory() as scratch:
        sheet = Path(scratch) / "gallery"
        run(BIN / "molview", "gallery", "-q", "--size", GALLERY_SIZE, "-o", sheet,
            "--styles", *GALLERY_STYLES, "--molecules", *GALLERY_MOLECULES)
        shot = Path(scratch) / "shot.png"
        chromium = shutil.which("chromium") or shutil.which("chromium-browser")
        # a tall window, then cropped to the page: the sheet's height is not known beforehand
        run(chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--no-first-run", f"--user-data-dir={Path(scratch) / 'profile'}",
            "--virtual-time-budget=10000", f"--screenshot={shot}", f"--window-size={page_width()},1600",
            (sheet / "index.html").as_uri(), stderr=subprocess.DEVNULL)
        crop_to_content(Image.open(shot)).save(out / "gallery.png", optimize=True)


def page_width() -> int:
    width = int(GALLERY_SIZE.split("x")[0])
    return 110 + (width + 14) * len(GALLERY_STYLES) + 40


def crop_to_content(image: Image.Image, margin: int = 20) -> Image.Image:
    """The page down to its last non-white row, plus a margin."""
    rgb = image.convert("RGB")
    grey = rgb.convert("L").point(lambda v: 255 if v < 250 else 0)
    box = grey.getbbox()
    bottom = min(rgb.height, box[3] + margin) if box else rgb.height
    return rgb.crop((0, 0, rgb.width, bottom))


class Xvfb:
    """A private X server of one screen size (-displayfd: no display-number collisions)."""

    def __init__(self, size):
        read, write = os.pipe()
        self.process = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0",
                                         f"{size[0]}x{size[1]}x24", "-nolisten", "tcp"], pass_fds=(write,))
        os.close(write)
        with os.fdopen(read) as pipe:
            self.display = ":" + pipe.readline().strip()

    def close(self):
        self.process.terminate()
        self.process.wait(timeout=10)


def window_shot(target: Path, size, command, actions, settle: float, cwd: Path = REPO) -> None:
    """Open `command` (a molview window) alone on an X screen of its size, run the
    xdotool `actions` on it, wait `settle` seconds for the picture to converge, grab the screen."""
    server = Xvfb(size)
    env = {**os.environ, "DISPLAY": server.display}
    try:
        print("+", " ".join(command), flush=True)
        window = subprocess.Popen([str(BIN / "molview"), *command, "--size", f"{size[0]}x{size[1]}"],
                                  cwd=cwd, env=env, stdout=subprocess.DEVNULL)
        try:
            found = wait_for_window(window.pid, env)
            subprocess.run(["xdotool", "windowfocus", "--sync", found], env=env, check=True)
            for action in actions:
                subprocess.run(["xdotool", *map(str, action)], env=env, check=True)
                time.sleep(0.5)
            time.sleep(settle)
            ImageGrab.grab(xdisplay=server.display).convert("RGB").save(target, optimize=True)
        finally:
            window.terminate()
            window.wait(timeout=20)
    finally:
        server.close()


def wait_for_window(pid: int, env, timeout: float = 60.0) -> str:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--pid", str(pid)],
                               env=env, capture_output=True, text=True)
        if found.stdout.strip():
            time.sleep(3.0)   # the first frames
            return found.stdout.split()[0]
        time.sleep(0.5)
    raise SystemExit(f"molview (pid {pid}) opened no window in {timeout:.0f} s")


def window(out: Path) -> None:
    # the FPS meter on (F), as docs/window.md's caption says
    window_shot(out / "window.png", WINDOW_SIZE, ["--style", "education", "caffeine.xyz"],
                [("key", "f")], settle=8.0)


def editor(out: Path) -> None:
    """The panel over a copy of the education style being edited (the title shows a
    relative name, no path from this machine); the molecule zoomed out and panned
    (right drag) beside the panel, the pointer parked on the background."""
    with tempfile.TemporaryDirectory() as scratch:
        shutil.copy(REPO / "stylesheets" / "education.json", Path(scratch) / "my-education.json")
        left = EDITOR_SIZE[0] * 0.35
        middle = EDITOR_SIZE[1] / 2
        actions = [("mousemove", left, middle)] + [("click", 5)] * 3 + [
            ("mousedown", 3), ("mousemove", left - 60, middle), ("mousemove", left - 130, middle),
            ("mouseup", 3), ("mousemove", 10, EDITOR_SIZE[1] - 10)]
        window_shot(out / "editor.png", EDITOR_SIZE, ["edit", "my-education.json", "caffeine.xyz"],
                    actions, settle=8.0, cwd=Path(scratch))


STEPS = {"examples": examples, "peers": peers, "gallery": gallery, "window": window, "editor": editor}
# what each step writes (tests/test_docs_images.py checks every image the docs show is here
# or a benchmark plot); a step that leaves one of its files unwritten is an error
PRODUCES = {"examples": ("outlines.png", "outlines_steps.png", "dof_before_after.png", "shaders.png"),
            "peers": ("peers_caffeine.png", "peers_c60.png", "peers_4hhb.png"),
            "gallery": ("gallery.png",), "window": ("window.png",), "editor": ("editor.png",)}
# from benchmark runs (docs/benchmark.md), not remade here
BENCHMARK_PLOTS = ("bench_fps.png", "bench_peers.png", "scaling.png", "scaling-geometry.png")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "images")
    parser.add_argument("--only", nargs="+", choices=sorted(STEPS), default=list(STEPS))
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.only:
        started = time.time()
        STEPS[name](args.out.resolve())
        stale = [file for file in PRODUCES[name]
                 if not (args.out / file).exists() or (args.out / file).stat().st_mtime < started - 1]
        if stale:
            raise SystemExit(f"{name}: did not write {', '.join(stale)} in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
