"""The chart data of report.html within its point budget: windows whole when they fit, thinned if not; no peak lost."""

from __future__ import annotations

import json
import shutil
import subprocess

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
    keep = keep_mask(t, CONTACTS, 0.003)  # 2 x 481 samples of 1 500 points
    out_t, out_v = thinned_indices(t, values, keep, case_points(1))
    inside = np.isin(t[keep], out_t)
    assert inside.all()
    assert np.array_equal(out_v[0][np.isin(out_t, t[keep])], values[0][keep])


def test_windows_that_do_not_fit_are_thinned_finer_than_the_rest():
    t, values = record()
    keep = keep_mask(t, CONTACTS, 0.02)  # 2 x 3 201 samples
    points = case_points(36)  # 41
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


def test_packed_values_come_back_within_half_a_step():
    values = np.array([0.0, 3.777, -3.656, np.nan, 1e-4, 2.5])
    exponent = interactive.signal_exponent(values)
    assert exponent == -3  # the peak 3.777 keeps its 4 significant digits
    packed = interactive.pack(values, exponent)
    assert packed["d"][3] is None and all(isinstance(d, int) for i, d in enumerate(packed["d"]) if i != 3)
    back = interactive.unpack(packed)
    assert np.isnan(back[3]) and np.allclose(back[[0, 1, 2, 4, 5]], values[[0, 1, 2, 4, 5]], rtol=0, atol=0.5e-3)
    assert back[1] == 3.777 and back[2] == -3.656  # a step of a power of ten: the decimal comes back exactly
    t = np.array([0.25, 0.2500125, 0.250025, 0.4])  # 80 kHz samples
    assert interactive.time_exponent(t) == -6
    assert np.allclose(interactive.unpack(interactive.pack(t, -6)), t, rtol=0, atol=0.5e-6)


def _old_text(t, values) -> int:
    """Size [characters] of the same points as the unpacked text written before (t at 7, values at 3 digits)."""
    rounded = {
        "t": [float(f"{x:.7g}") for x in t],
        **{f"s{i}": [float(f"{x:.3g}") for x in v] for i, v in enumerate(values)},
    }
    return len(json.dumps(rounded, separators=(",", ":")))


def test_packing_takes_under_half_the_text_of_the_same_points():
    t, values = record()
    keep = keep_mask(t, CONTACTS, 0.015)
    out_t, out_v = thinned_indices(t, values, keep, case_points(3))
    packed = {"t": interactive.pack(out_t, interactive.time_exponent(out_t))}
    packed.update({f"s{i}": interactive.pack(v, interactive.signal_exponent(v)) for i, v in enumerate(out_v)})
    assert len(json.dumps(packed, separators=(",", ":"))) < 0.5 * _old_text(out_t, out_v)
    for i, v in enumerate(out_v):  # every kept point within a thousandth of the signal's peak
        assert np.max(np.abs(interactive.unpack(packed[f"s{i}"]) - v)) <= 1e-3 * np.max(np.abs(v))


@pytest.mark.skipif(shutil.which("node") is None, reason="no node to run the page's script")
def test_the_pages_script_unpacks_what_python_unpacks(tmp_path):
    t = np.array([0.0, 0.0125, 0.02, 0.5])
    signal = np.array([1.5, np.nan, -72.25, 3e-3])
    case = {"t": interactive.pack(t, -4), "contacts_s": [0.25], "k": interactive.pack(signal, -2), "gone": None}
    interactive.write_chart_data(tmp_path, {"charts": [], "cases": ["c"], "packed": True, "data": {"c": case}})
    script = (tmp_path / interactive.DATA_FILE).read_text()
    run = "var window = {};\n" + script + "\nconsole.log(JSON.stringify(window.PIG_TIMESERIES.data.c));"
    done = subprocess.run(["node", "-e", run], capture_output=True, text=True, check=True, timeout=30)
    unpacked = json.loads(done.stdout)
    assert unpacked["t"] == interactive.unpack(case["t"]).tolist() and unpacked["contacts_s"] == [0.25]
    assert unpacked["k"] == [1.5, None, -72.25, 0.0] and unpacked["gone"] is None


def test_a_file_written_before_packing_reads_back(tmp_path):
    data = {"charts": [{"key": "k", "title": "T", "unit": "g"}], "cases": ["a"], "data": {"a": {"t": [0.1]}}}
    (tmp_path / interactive.DATA_FILE).write_text(interactive.DATA_PREFIX + json.dumps(data) + ";\n")
    assert read_chart_data(tmp_path) == data
