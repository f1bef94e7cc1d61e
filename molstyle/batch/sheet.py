"""The contact sheet: index.html and pages/NNNN.html, PAGE molecules a page.

Static HTML with relative links, so the folder opens from disk or any web
server. Each page is small whatever the library's size (10^5 molecules are
1,000 pages of 100), written one at a time from the manifest as a stream;
a jump box (a few lines of script) reaches any page without listing them all.
"""
import html
import math
from itertools import groupby
from pathlib import Path
from typing import Dict, Iterable, Iterator, List, Sequence, Tuple
from urllib.parse import quote

from molstyle.batch.files import replacing

INDEX, PAGES, PAGE = "index.html", "pages", 100

_CSS = """
body { font: 13px/1.35 system-ui, sans-serif; margin: 1em 1.5em; color: #222; }
nav { margin: .8em 0; display: flex; gap: .8em; align-items: center; flex-wrap: wrap; }
nav input { width: 6em; }
.sheet { display: flex; flex-wrap: wrap; gap: 8px; }
figure { margin: 0; border: 1px solid #ddd; padding: 4px; }
figure .images { display: flex; gap: 2px; }
figcaption { max-width: CAPTIONpx; overflow: hidden; text-overflow: ellipsis; white-space: nowrap; }
img { display: block; }
.error { width: WIDTHpx; height: HEIGHTpx; overflow: auto; box-sizing: border-box; padding: 4px;
         background: #fde8e8; color: #900; font-size: 11px; }
"""

_JUMP = """<script>
function jump(form) {
  var n = parseInt(form.page.value, 10), total = TOTAL;
  if (!(n >= 1 && n <= total)) return false;
  var name = n === 1 ? "index.html" : "pages/" + String(n).padStart(4, "0") + ".html";
  location.href = ROOT + name;
  return false;
}
</script>"""


def page_name(number: int) -> str:
    """The page's path from the output folder: index.html, then pages/0002.html, ..."""
    return INDEX if number == 1 else f"{PAGES}/{number:04d}.html"


def write_sheet(out_dir: Path, rows: Iterable[Dict], molecules: int, styles: Sequence[str],
                size: Tuple[int, int], tmp: Path, summary: str = "") -> Path:
    """Every page, from manifest rows in input order; returns index.html's path."""
    out_dir = Path(out_dir)
    total = max(1, math.ceil(molecules / PAGE))
    number = 0
    for number, cards in enumerate(_pages(rows), start=1):
        _write_page(out_dir, number, total, cards, styles, size, tmp, summary)
    if number == 0:
        _write_page(out_dir, 1, 1, [], styles, size, tmp, summary)
    _remove_stale(out_dir, max(number, 1))
    return out_dir / INDEX


def _pages(rows: Iterable[Dict]) -> Iterator[List[List[Dict]]]:
    """Rows grouped per molecule, molecules grouped per page."""
    page = []
    for _, group in groupby(rows, key=lambda row: row["index"]):
        page.append(list(group))
        if len(page) == PAGE:
            yield page
            page = []
    if page:
        yield page


def _write_page(out_dir, number, total, cards, styles, size, tmp, summary) -> None:
    root = "" if number == 1 else "../"
    caption = size[0] * len(styles) + 2 * (len(styles) - 1)
    css = _CSS.replace("CAPTION", str(caption)).replace("WIDTH", str(size[0])).replace("HEIGHT", str(size[1]))
    nav = _nav(number, total, root)
    body = "\n".join(_card(rows, root, size) for rows in cards)
    first = (number - 1) * PAGE + 1
    shown = f"molecules {first}&ndash;{first + len(cards) - 1}" if cards else "no molecules"
    text = (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>molstyle batch, page {number} of {total}</title>\n<style>{css}</style>\n"
            f"{_JUMP.replace('TOTAL', str(total)).replace('ROOT', repr(root))}\n</head>\n<body>\n"
            f"<h1>molstyle batch</h1>\n<p>{html.escape(summary)} Styles, left to right: "
            f"{html.escape(', '.join(styles))}. <a href=\"{root}manifest.csv\">manifest.csv</a>, "
            f"<a href=\"{root}manifest.json\">manifest.json</a>.</p>\n{nav}\n"
            f"<p>Page {number} of {total}: {shown}.</p>\n<main class=\"sheet\">\n{body}\n</main>\n"
            f"{nav}\n</body>\n</html>\n")
    with replacing(out_dir / page_name(number), tmp) as handle:
        handle.write(text)


def _nav(number: int, total: int, root: str) -> str:
    def link(target: int, label: str, rel: str = "") -> str:
        if target < 1 or target > total or target == number:
            return f"<span>{label}</span>"
        extra = f" rel=\"{rel}\"" if rel else ""
        return f"<a href=\"{root}{page_name(target)}\"{extra}>{label}</a>"
    return (f"<nav>{link(1, '&laquo; first')} {link(number - 1, '&lsaquo; previous', 'prev')} "
            f"<span class=\"where\">page {number} of {total}</span> "
            f"{link(number + 1, 'next &rsaquo;', 'next')} {link(total, 'last &raquo;')} "
            f"<form onsubmit=\"return jump(this)\"><input name=\"page\" type=\"number\" min=\"1\" "
            f"max=\"{total}\" placeholder=\"page\"> <button>go</button></form></nav>")


def _card(rows: List[Dict], root: str, size: Tuple[int, int]) -> str:
    e = html.escape
    name = rows[0]["name"]
    where = rows[0]["input"] + (f" record {rows[0]['record']}" if rows[0]["record"] else "")
    cells = "".join(_cell(row, root, size) for row in rows)
    return (f"<figure id=\"m{e(rows[0]['index'])}\"><div class=\"images\">{cells}</div>"
            f"<figcaption title=\"{e(where)}\">{e(name)}</figcaption></figure>")


def _cell(row: Dict, root: str, size: Tuple[int, int]) -> str:
    e = html.escape
    label = f"{row['name']} in {row['style']}"
    if row["status"] == "error":
        return f"<div class=\"error\" title=\"{e(label)}\">{e(row['style'])}: {e(row['error'])}</div>"
    return (f"<img src=\"{e(root + quote(row['output']))}\" width=\"{size[0]}\" height=\"{size[1]}\" "
            f"alt=\"{e(label)}\" title=\"{e(label)}\">")


def _remove_stale(out_dir: Path, pages: int) -> None:
    """Pages past the last one, left by an earlier, larger run into the same folder."""
    folder = out_dir / PAGES
    if folder.is_dir():
        for path in folder.glob("*.html"):
            if not path.stem.isdecimal() or int(path.stem) > pages:
                path.unlink()
