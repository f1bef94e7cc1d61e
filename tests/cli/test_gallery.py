"""`molview gallery`: PNGs and a contact sheet that a real browser opens with every image."""
import contextlib
import io
import json
import re
from html.parser import HTMLParser

import numpy as np
import pytest
from PIL import Image

from molstyle.cli.main import main
from molstyle.gallery import default_molecule_files, image_names, load_columns, load_rows
from molstyle.style.sources import builtin_names
from tests.browser import browser_report

STYLES = ["default", "education"]
MOLECULES = ["caffeine.xyz", "water.xyz"]
SIZE = (96, 72)

@pytest.fixture(scope="module")
def gallery(tmp_path_factory):
    """The gallery made once by the command, with what it printed."""
    out = tmp_path_factory.mktemp("gallery") / "out"
    err, std = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(std):
        code = main(["gallery", "--styles", *STYLES, "--molecules", *MOLECULES, "-o", str(out),
                     "--size", f"{SIZE[0]}x{SIZE[1]}"])
    assert code == 0, err.getvalue()
    return out, std.getvalue(), err.getvalue()


class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.headers, self.pre, self._in_pre = [], 0, [], False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append(attrs["src"])
        elif tag == "th":
            self.headers += 1
        elif tag == "pre":
            self._in_pre = True
            self.pre.append("")

    def handle_endtag(self, tag):
        if tag == "pre":
            self._in_pre = False

    def handle_data(self, data):
        if self._in_pre:
            self.pre[-1] += data


def test_every_style_on_every_molecule_is_a_png(gallery):
    out, printed, _ = gallery
    assert printed.strip() == str(out / "index.html")
    pngs = sorted(out.glob("*.png"))
    assert len(pngs) == len(STYLES) * len(MOLECULES)
    for png in pngs:
        image = np.asarray(Image.open(png).convert("RGB"))
        assert image.shape == (SIZE[1], SIZE[0], 3)
        assert np.any(image != 255, axis=2).sum() > 50, f"{png.name} is blank"


def test_the_page_shows_the_stylesheet_under_each_column(gallery):
    out, _, _ = gallery
    page = Page()
    page.feed((out / "index.html").read_text(encoding="utf-8"))
    assert len(page.images) == 4 and all("/" not in src for src in page.images)   # relative paths
    assert len(page.pre) == len(STYLES)
    for name, text in zip(STYLES, page.pre):
        assert json.loads(text)["description"] == load_columns([name])[0].style.description
    assert "<details>" in (out / "index.html").read_text()


def test_progress_goes_to_stderr(gallery):
    _, _, err = gallery
    assert re.search(r"\[#+\] 4/4 done", err), err
    assert "caffeine.xyz / education" in err


def test_the_page_opens_in_chromium_with_every_image_loaded(gallery, tmp_path):
    out, _, _ = gallery
    report = browser_report(out / "index.html", tmp_path / "profile")["images"]
    assert len(report) == 4
    for image in report:
        assert image["loaded"], f"{image['src']} did not load"
        assert (image["width"], image["height"]) == SIZE


def test_the_browser_check_sees_a_missing_image(gallery, tmp_path):
    # the same check on a page with one broken image must say so, or it proves nothing
    out, _, _ = gallery
    report = browser_report(out / "index.html", tmp_path / "profile", suffix="-broken",
                            extra_html='<img src="no-such-image.png" alt="missing">')["images"]
    assert [image["loaded"] for image in report] == [True] * 4 + [False]


def test_the_defaults_are_the_built_in_styles_and_the_bundled_molecules():
    assert [c.name for c in load_columns()] == builtin_names()
    names = [p.name for p in default_molecule_files()]
    assert "4hhb.pdb" in names and "caffeine.xyz" in names
    assert not any(n.endswith((".md", ".py")) for n in names)


def test_image_names_are_unique_per_file_and_style():
    rows = load_rows(["anthracene.sdf", "anthracene.xyz"])
    columns = load_columns(["default"])
    assert len(set(image_names(rows, columns).values())) == 2


def test_a_misspelt_style_stops_before_rendering(tmp_path, capsys):
    out = tmp_path / "g"
    assert main(["gallery", "--styles", "eduction", "--molecules", "water.xyz", "-o", str(out)]) == 2
    assert 'did you mean "education"' in capsys.readouterr().err
    assert not out.exists()


def test_the_whole_gallery_renders_in_one_gl_context(tmp_path, monkeypatch):
    import molstyle.render.context as context
    from molstyle.gallery import render_gallery
    made = []
    real = context.headless_context
    monkeypatch.setattr(context, "headless_context", lambda: made.append(1) or real())
    render_gallery(load_columns(["default", "scientific"]), load_rows(MOLECULES), tmp_path, size=(32, 24))
    assert len(made) == 1 and len(list(tmp_path.glob("*.png"))) == 4
