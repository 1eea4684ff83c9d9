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

SCREEN = (1280, 900)     #: [px] width and height of "the first screen"
BROWSERS = ("chromium", "chromium-browser", "google-chrome")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--hide-scrollbars",
         "--mute-audio", "--disable-extensions")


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
        command = [browser, *chromium_flags(Path(profile)), f"--window-size={size[0]},{size[1]}",
                   "--virtual-time-budget=4000", f"--screenshot={png}", Path(page).resolve().as_uri()]
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s, check=False)
    if not png.is_file():
        lines = (done.stderr or "").strip().splitlines()
        raise RuntimeError(f"Chromium wrote no screenshot ({lines[-1] if lines else f'exit {done.returncode}'})")
    return png
