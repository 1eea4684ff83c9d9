"""The getting-started page's Python snippet runs, and prints the report's numbers (|peak| in g per reading)."""

from __future__ import annotations

import contextlib
import io
import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.slow


def snippet() -> str:
    """The page's first Python block, up to the study run (which writes a result folder)."""
    page = (ROOT / "docs" / "getting_started.rst").read_text()
    lines = []
    for line in page.split(".. code-block:: python", 1)[1].splitlines()[1:]:
        if line.strip() and not line.startswith("   "):
            break  # the block ends at the first unindented line
        if "run_study" in line:
            break
        lines.append(line[3:])
    return "\n".join(lines)


def test_the_snippet_prints_the_summary_peak_in_g_with_each_reading(monkeypatch):
    from pig_exudyn.analysis.metrics import case_metrics

    monkeypatch.chdir(ROOT)
    scope, out = {}, io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(snippet(), "getting_started.rst", "exec"), scope)  # noqa: S102 - the documented snippet
    printed = out.getvalue()
    raw, filtered, sampled = (float(x) for x in re.findall(r"(-?\d+\.\d+) g", printed))
    summary_peak = case_metrics(scope["result"]).peaks["peak_axial_acc_com_g"]  # summary.json's |peak| [g]
    assert raw == pytest.approx(summary_peak, abs=0.005)
    assert "CFC 60" in printed and "250 Hz" in printed
    assert 0.0 < filtered < raw and 0.0 < sampled <= raw  # a low-pass and a sampling cannot raise a peak
    assert os.path.isdir(ROOT / "studies")
