"""Committed results/ stay within their budget: at most 30.5 MB in all, no file over 1.1 MB.

What a reader browses (report.md/html with figures, the first-screen PNG, the GIFs the README
shows) is committed; the full time series are not (.gitignore). ``python benchmarks/results_size.py``
lists the folders and the largest files.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _sizes() -> dict[str, int]:
    spec = importlib.util.spec_from_file_location("results_size", ROOT / "benchmarks" / "results_size.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    return module.committed_sizes(ROOT), module


def test_committed_results_total_within_the_budget():
    sizes, module = _sizes()
    total = sum(sizes.values())
    assert total <= module.TOTAL_BUDGET, f"results/ holds {total / 1e6:.1f} MB; see benchmarks/results_size.py"


def test_no_committed_result_file_is_over_1_mb():
    sizes, module = _sizes()
    over = {name: size for name, size in sizes.items() if size > module.FILE_BUDGET}
    largest = max(over, key=over.get) if over else None
    assert not over, f"{len(over)} file(s) over the file budget, largest: {largest} ({over.get(largest)} bytes)"


def test_full_time_series_are_never_committed():
    sizes, _ = _sizes()
    series = [n for n in sizes if n.endswith(("/timeseries.parquet", "/timeseries.csv", ".sol"))]
    assert not series, series[:5]
    ignore = (ROOT / ".gitignore").read_text()
    assert "results/**/timeseries.parquet" in ignore and "results/**/timeseries.csv" in ignore
