"""Headless Chromium for the reports: a screenshot of a page's first screen.

The browser is found as ``$PIG_EXUDYN_CHROMIUM``, else ``chromium``, ``chromium-browser`` or
``google-chrome`` on the PATH (Debian: ``apt-get install chromium``). It runs with a fresh profile
in a temporary folder and without any network service of its own (no sync, no component updates,
no background networking), so a report page is rendered exactly as a user opening the file sees it.
"""

from __future__ import annotations

import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

log = logging.getLogger("pig_exudyn")

SCREEN = (1280, 900)  #: [px] width and height of "the first screen"
BROWSERS = ("chromium", "chromium-browser", "google-chrome")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--mute-audio",
    "--disable-extensions",
)


def find_chromium() -> str | None:
    """Path of a Chromium executable, or None if there is none."""
    given = os.environ.get("PIG_EXUDYN_CHROMIUM")
    if given:
        return given if Path(given).is_file() else shutil.which(given)
    return next((path for path in map(shutil.which, BROWSERS) if path), None)


def chromium_flags(profile: Path) -> list[str]:
    """The command-line flags of a headless run with the fresh profile folder ``profile``."""
    return [*FLAGS, f"--user-data-dir={profile}"]


def screenshot(page: Path, png: Path, size: tuple[int, int] = SCREEN, timeout_s: float = 60.0) -> Path | None:
    """Write a PNG of the top ``size`` pixels of ``page`` (an HTML file); None if no Chromium is installed.

    Raises
    ------
    RuntimeError
        Chromium ran but wrote no picture (its last error line is in the message).
    """
    browser = find_chromium()
    if browser is None:
        return None
    png = Path(png).resolve()
    png.parent.mkdir(parents=True, exist_ok=True)
    png.unlink(missing_ok=True)
    with tempfile.TemporaryDirectory(prefix="pig-chromium-") as profile:
        command = [
            browser,
            *chromium_flags(Path(profile)),
            f"--window-size={size[0]},{size[1]}",
            "--virtual-time-budget=4000",
            f"--screenshot={png}",
            Path(page).resolve().as_uri(),
        ]
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s, check=False)
    if not png.is_file():
        lines = (done.stderr or "").strip().splitlines()
        raise RuntimeError(f"Chromium wrote no screenshot ({lines[-1] if lines else f'exit {done.returncode}'})")
    from PIL import Image

    from pig_exudyn.report.plots import compact_png  # a palette PNG: 0.32 -> 0.09 MB, text unchanged to the eye

    with Image.open(png) as shot:
        compact = compact_png(shot)
    compact.save(png, format="PNG", optimize=True)
    return png


#: The page probe: after every image has loaded (lazy loading off), open the appendix and measure.
PROBE_SCRIPT = """
<script>
window.addEventListener("load", function () {
  var out = {}, f = document.getElementById("findings"), a = document.getElementById("appendix");
  out.findings_before_appendix = !!(f && a && (f.compareDocumentPosition(a) & Node.DOCUMENT_POSITION_FOLLOWING));
  out.findings_top = f ? f.getBoundingClientRect().top + window.scrollY : null;
  out.viewport_width = window.innerWidth;
  document.querySelectorAll("details").forEach(function (d) { d.open = true; });
  var tables = Array.prototype.slice.call(document.querySelectorAll("table"));
  out.tables = tables.length;
  out.wide_tables = tables.filter(function (t) {
    var r = t.getBoundingClientRect();
    return r.width > 0 && (r.right > window.innerWidth + 0.5 || t.scrollWidth > t.parentElement.clientWidth + 0.5);
  }).map(function (t) { var h = t.closest("div").previousElementSibling; return h ? h.textContent : "table"; });
  out.page_width = document.documentElement.scrollWidth;
  var images = Array.prototype.slice.call(document.images);
  out.images = images.length;
  out.broken_images = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                            .map(function (i) { return i.getAttribute("src"); });
  out.charts = document.querySelectorAll("#chart-root .chart canvas").length;
  out.toc_links = Array.prototype.slice.call(document.querySelectorAll("nav.toc a"))
                       .map(function (l) { return l.getAttribute("href"); });
  out.missing_anchors = out.toc_links.filter(function (h) { return !document.getElementById(h.slice(1)); });
  var pre = document.createElement("pre");
  pre.id = "pig-probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>
"""


def probe_page(page: Path, size: tuple[int, int] = SCREEN, timeout_s: float = 90.0) -> dict | None:
    """Open ``page`` in headless Chromium at ``size`` and measure it from the DOM (see :data:`PROBE_SCRIPT`).

    Returns
    -------
    dict or None
        ``findings_before_appendix``, ``findings_top`` [px], ``tables``, ``wide_tables`` (titles of
        tables wider than the page or their box), ``page_width`` [px], ``images``, ``broken_images``,
        ``charts`` (drawn canvases), ``toc_links``, ``missing_anchors``; None without Chromium.
    """
    import json
    import re

    browser = find_chromium()
    if browser is None:
        return None
    page = Path(page).resolve()
    text = page.read_text(encoding="utf-8").replace('loading="lazy"', 'loading="eager"')
    probe = page.with_name(f".probe-{page.name}")  # beside the page: its relative links hold
    probe.write_text(text.replace("</body>", PROBE_SCRIPT + "</body>"), encoding="utf-8")
    try:
        with tempfile.TemporaryDirectory(prefix="pig-chromium-") as profile:
            command = [
                browser,
                *chromium_flags(Path(profile)),
                f"--window-size={size[0]},{size[1]}",
                "--virtual-time-budget=10000",
                "--dump-dom",
                probe.as_uri(),
            ]
            done = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s, check=False)
    finally:
        probe.unlink(missing_ok=True)
    found = re.search(r'<pre id="pig-probe">(.*?)</pre>', done.stdout, re.S)
    if found is None:
        lines = (done.stderr or "").strip().splitlines()
        raise RuntimeError(f"the page probe gave no answer ({lines[-1] if lines else f'exit {done.returncode}'})")
    import html as html_lib

    return json.loads(html_lib.unescape(found.group(1)))
