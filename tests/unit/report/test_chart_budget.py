"""The chart data of report.html within its point budget: windows whole when they fit, thinned if not; no peak lost."""

from __future__ import annotations

import numpy as np
import pytest

from pig_exudyn.report import interactive
from pig_exudyn.report.interactive import (
    MIN_CASE_POINTS,
    POINT_BUDGET,
    case_points,
    keep_mask,
    read_chart_data,
    thinned_indices,
    write_chart_data,
)

STEP = 1.25e-5  # [s] the paper set's fine step
CONTACTS = (0.25, 0.36)  # [s]


def record(seed: int = 0):
    t = np.arange(0.0, 1.0 + 0.5 * STEP, STEP)
    rng = np.random.default_rng(seed)
    a = rng.normal(scale=0.1, size=t.size)
    b = np.sin(40 * t)
    spikes = [int(0.1 / STEP), int(0.2501 / STEP), int(0.7 / STEP)]  # one outside, one inside a window
    a[spikes[0]], a[spikes[1]], b[spikes[2]] = 50.0, -80.0, -3.0
    return t, [a, b]


@pytest.mark.parametrize("cases", [1, 3, 36, 234])
def test_each_signal_stays_within_the_budget_and_keeps_every_extreme(cases):
    t, values = record()
    keep = keep_mask(t, CONTACTS, 0.02)
    points = case_points(cases)
    out_t, out_v = thinned_indices(t, values, keep, points)
    assert out_t.size <= points and all(v.size == out_t.size for v in out_v)
    assert cases * out_t.size <= max(POINT_BUDGET, cases * MIN_CASE_POINTS)
    assert np.all(np.diff(out_t) >= 0) and out_t[0] >= t[0] and out_t[-1] <= t[-1]
    for raw, thin in zip(values, out_v):
        assert thin.max() == raw.max() and thin.min() == raw.min()


def test_windows_that_fit_are_kept_at_step_resolution():
    t, values = record()
    keep = keep_mask(t, CONTACTS, 0.005)  # 2 x 801 samples of 2 500 points
    out_t, out_v = thinned_indices(t, values, keep, case_points(1))
    inside = np.isin(t[keep], out_t)
    assert inside.all()
    assert np.array_equal(out_v[0][np.isin(out_t, t[keep])], values[0][keep])


def test_windows_that_do_not_fit_are_thinned_finer_than_the_rest():
    t, values = record()
    keep = keep_mask(t, CONTACTS, 0.02)  # 2 x 3 201 samples
    points = case_points(36)  # 166
    out_t, _ = thinned_indices(t, values, keep, points)
    in_window = keep_mask(out_t, CONTACTS, 0.02)
    window_spacing = 0.08 / max(1, in_window.sum())
    rest_spacing = 0.92 / max(1, (~in_window).sum())
    assert in_window.sum() > 0.5 * out_t.size and window_spacing < 0.2 * rest_spacing


def test_the_written_data_read_back(tmp_path):
    data = {"charts": [{"key": "k", "title": "T", "unit": "g"}], "cases": ["a"], "window_s": 0.02, "data": {}}
    size = write_chart_data(tmp_path, data)
    assert size == (tmp_path / interactive.DATA_FILE).stat().st_size
    assert read_chart_data(tmp_path) == data
    (tmp_path / interactive.DATA_FILE).write_text("window.PIG_TIMESERIES = {broken;")
    assert read_chart_data(tmp_path) is None and read_chart_data(tmp_path / "missing") is None
