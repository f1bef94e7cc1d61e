"""The contact sheet: small pages whatever the library's size, checked in headless Chromium."""
import math
import re

import pytest

from molstyle.batch import render_batch
from molstyle.batch.files import temp_dir
from molstyle.batch.sheet import PAGE, page_name, write_sheet
from tests.browser import browser_report, with_report
from tests.batch.conftest import SIZE, write_library

MANY = 100_050     # 10^5 and a part page


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """Six molecules in two styles, the third broken, rendered for real."""
    folder = tmp_path_factory.mktemp("sheet")
    library = write_library(folder / "lib.sdf", 6, broken_at=2)
    result = render_batch([library], folder / "out", styles=["default", "education"], size=SIZE, workers=1)
    return result


@pytest.fixture(scope="module")
def huge(tmp_path_factory, rendered):
    """A sheet of 10^5 molecules whose images are the six real ones, over and over."""
    out = tmp_path_factory.mktemp("huge")
    real = sorted(rendered.out_dir.glob("default/*.png"))
    for png in real:
        (out / "default").mkdir(exist_ok=True)
        (out / "default" / png.name).write_bytes(png.read_bytes())
    rows = ({"index": str(k), "name": f"m{k}", "style": "default", "input": "lib.sdf", "record": str(k + 1),
             "output": f"default/{real[k % len(real)].name}", "status": "error" if k % 1000 == 7 else "ok",
             "error": "lib.sdf: line 9: bad" if k % 1000 == 7 else "", "ms": "1.0", "hash": "0" * 20}
            for k in range(MANY))
    write_sheet(out, rows, MANY, ["default"], SIZE, temp_dir(out))
    return out


def test_a_real_run_opens_in_chromium_with_every_image(rendered, tmp_path):
    report = browser_report(rendered.index, tmp_path / "profile")
    assert report["title"] == "molstyle batch, page 1 of 1"
    assert report["figures"] == 6 and report["errors"] == 2         # the broken record, in both styles
    assert len(report["images"]) == 10
    assert all(i["loaded"] and (i["width"], i["height"]) == SIZE for i in report["images"]), report


def test_ten_to_the_fifth_molecules_make_small_pages(huge):
    pages = math.ceil(MANY / PAGE)
    written = sorted(p.name for p in (huge / "pages").glob("*.html"))
    assert written == [f"{n:04d}.html" for n in range(2, pages + 1)]
    for number in (1, 2, pages // 2, pages):
        text = (huge / page_name(number)).read_text()
        assert text.count("<figure") == (PAGE if number < pages else MANY % PAGE)
        assert len(text.encode()) < 60_000                          # about the same size at any scale
        assert f"page {number} of {pages}" in text


def test_every_page_link_leads_to_a_page(huge):
    pages = math.ceil(MANY / PAGE)
    for number in (1, 2, 500, pages - 1, pages):
        page = huge / page_name(number)
        links = re.findall(r'<a href="([^"]+\.html)"', page.read_text())
        targets = {(page.parent / link).resolve() for link in links}
        assert targets and all(t.is_file() for t in targets), (number, links)
        expected = {1, number - 1, number + 1, pages} - {number, 0, pages + 1}
        assert targets == {(huge / page_name(n)).resolve() for n in expected}


def test_chromium_shows_a_page_of_the_huge_sheet_with_every_image(huge, tmp_path):
    pages = math.ceil(MANY / PAGE)
    for number in (1, pages):
        report = browser_report(huge / page_name(number), tmp_path / "profile")
        shown = PAGE if number == 1 else MANY % PAGE
        assert report["title"] == f"molstyle batch, page {number} of {pages}"
        assert report["figures"] == shown and len(report["images"]) + report["errors"] == shown
        assert report["errors"] == 1                                # k % 1000 == 7 on each
        assert all(i["loaded"] for i in report["images"]), number


def test_the_jump_box_goes_to_any_page(huge, tmp_path):
    # the box's own function: page 734 from page 1; the report then comes from page 734
    script = 'if (!/page 734/.test(document.title)) jump({page: {value: "734"}});'
    target = huge / page_name(734)
    target.write_text(with_report(target, script).read_text())   # the page jumped to reports too
    report = browser_report(huge / page_name(1), tmp_path / "profile", extra_js=script)
    assert report["title"] == f"molstyle batch, page 734 of {math.ceil(MANY / PAGE)}"


def test_a_smaller_run_into_the_same_folder_leaves_no_stale_pages(tmp_path):
    def rows(count):
        return ({"index": str(k), "name": f"m{k}", "style": "default", "input": "lib.sdf", "record": "",
                 "output": f"default/m{k}.png", "status": "ok", "error": "", "ms": "1", "hash": "0" * 20}
                for k in range(count))
    write_sheet(tmp_path, rows(5 * PAGE), 5 * PAGE, ["default"], SIZE, temp_dir(tmp_path))
    assert len(list((tmp_path / "pages").glob("*.html"))) == 4
    write_sheet(tmp_path, rows(2 * PAGE - 1), 2 * PAGE - 1, ["default"], SIZE, temp_dir(tmp_path))
    assert sorted(p.name for p in (tmp_path / "pages").glob("*.html")) == ["0002.html"]
    assert "page 1 of 2" in (tmp_path / "index.html").read_text()
