"""Headless Chromium for the gallery page and the batch contact sheet: what a real
browser loaded, as JSON."""
import json
import re
import shutil
import subprocess

import pytest

# Injected before </body>: once the page has loaded, write what it shows into the DOM.
REPORT = """<script>
window.addEventListener("load", function () {
  var images = Array.prototype.map.call(document.images, function (img) {
    return {src: img.getAttribute("src"), loaded: img.complete && img.naturalWidth > 0,
            width: img.naturalWidth, height: img.naturalHeight};
  });
  var report = document.createElement("pre");
  report.id = "report";
  report.textContent = JSON.stringify({title: document.title, images: images,
                                       figures: document.querySelectorAll("figure").length,
                                       errors: document.querySelectorAll(".error").length});
  document.body.appendChild(report);
  EXTRA
});
</script>"""


def chromium() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        pytest.fail("chromium is not installed (apt-get install -y chromium); the gallery and contact sheet need a browser test")
    return path


def with_report(page, extra_js="", extra_html="", suffix="-checked"):
    """A copy of `page` beside it (same relative links) that reports what loaded;
    `extra_html` is added to the page first (a broken image, to test the test)."""
    target = page.with_name(page.stem + suffix + ".html")
    script = REPORT.replace("EXTRA", extra_js)
    target.write_text(page.read_text(encoding="utf-8").replace("</body>", extra_html + script + "\n</body>"),
                      encoding="utf-8")
    return target


def browser_report(page, profile, extra_js="", extra_html="", suffix="-checked"):
    command = [chromium(), "--headless", "--no-sandbox", "--disable-gpu",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--no-first-run", f"--user-data-dir={profile}", "--virtual-time-budget=10000",
               "--dump-dom", with_report(page, extra_js, extra_html, suffix).as_uri()]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    match = re.search(r'<pre id="report">(.*?)</pre>', done.stdout, re.S)
    assert match, f"no report in the dumped page (exit {done.returncode}): {done.stderr[-2000:]}"
    return json.loads(match.group(1).replace("&quot;", '"').replace("&amp;", "&")
                      .replace("&lt;", "<").replace("&gt;", ">"))
