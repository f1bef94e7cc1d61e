"""Every image README.md and docs/*.md show is remade by examples/regenerate_docs_images.py
(issue 13), or is a benchmark plot; and each one is there."""
import importlib.util
import re
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
IMAGE = re.compile(r"!\[[^\]]*\]\(((?:docs/)?images/[^)\s]+)\)")


def _script():
    spec = importlib.util.spec_from_file_location("regenerate_docs_images",
                                                  REPO / "examples" / "regenerate_docs_images.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def shown_images():
    found = set()
    for page in [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]:
        found.update(Path(link).name for link in IMAGE.findall(page.read_text(encoding="utf-8")))
    return found


def test_the_docs_show_images():
    # the pattern must find the README's own pictures, or the checks below prove nothing
    assert {"outlines.png", "gallery.png", "window.png", "editor.png"} <= shown_images()


def test_every_shown_image_is_regenerated_or_a_benchmark_plot():
    script = _script()
    made = {name for files in script.PRODUCES.values() for name in files}
    assert set(script.PRODUCES) == set(script.STEPS)
    missing = shown_images() - made - set(script.BENCHMARK_PLOTS)
    assert not missing, f"shown in the docs, remade by no step: {sorted(missing)}"


def test_every_shown_image_exists():
    missing = [name for name in shown_images() if not (REPO / "docs" / "images" / name).is_file()]
    assert not missing, missing


def test_the_gallery_crop_keeps_the_page_and_drops_the_blank_below():
    from PIL import Image, ImageDraw
    page = Image.new("RGB", (100, 400), "white")
    ImageDraw.Draw(page).rectangle((10, 10, 60, 150), fill=(0, 0, 0))
    cropped = _script().crop_to_content(page, margin=20)
    assert cropped.size == (100, 171)
