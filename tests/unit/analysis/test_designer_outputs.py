"""What a designer reads beside the accelerations: lift-off of the tips, per-disc event peaks, motion peaks."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pig_exudyn.analysis import metrics
from pig_exudyn.analysis.events import lift_off
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, read_study_summary, write_study_summary
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries, tip_column, tip_columns

STEP = 1e-4  # [s]


def test_lift_off_intervals_at_step_resolution():
    t = np.arange(0.0, 0.1, STEP)
    force = np.full_like(t, 5.0)
    force[(t >= 0.02) & (t < 0.025)] = 0.0  # 5 ms off the wall
    force[(t >= 0.06) & (t < 0.0612)] = 0.0  # 1.2 ms
    found = lift_off(t, force)
    assert len(found.intervals) == 2
    assert found.first_s == pytest.approx(0.02, abs=1e-12)
    assert found.longest_s == pytest.approx(0.005, abs=1.01 * STEP)
    assert lift_off(t, np.ones_like(t)).intervals == () and lift_off(t, np.ones_like(t)).first_s is None
    assert lift_off(t, np.zeros_like(t)).longest_s == pytest.approx(t[-1])  # never touching: off throughout


def series_with_tips() -> TimeSeries:
    t = np.arange(0.0, 0.5, STEP)
    columns = {name: np.zeros_like(t) for name in COLUMNS}
    columns["time_s"] = t
    columns["vertical_acc_com_m_s2"] = 30.0 * np.exp(-0.5 * ((t - 0.2) / 1e-3) ** 2) + 10.0 * np.exp(
        -0.5 * ((t - 0.35) / 1e-3) ** 2
    )
    columns["pitch_angle_rad"] = np.radians(0.1) * np.sin(2 * np.pi * 5 * t)
    columns["vertical_displacement_m"] = -2e-4 * np.exp(-(((t - 0.2) / 0.01) ** 2))
    for disc in ("front", "rear"):
        for i in range(4):
            force = np.full_like(t, 9.0)
            if i == 0:  # the top tip jumps over the bead
                hit = 0.2 if disc == "front" else 0.35
                force[(t >= hit + 0.001) & (t < hit + 0.001 + 0.003 * (2 if disc == "front" else 1))] = 0.0
            columns[tip_column(disc, i)] = force
    return TimeSeries(columns)


def test_tip_columns_round_trip_through_the_csv(tmp_path):
    series = series_with_tips()
    series.to_csv(tmp_path / "ts.csv")
    back = TimeSeries.from_csv(tmp_path / "ts.csv")
    assert list(back.columns)[: len(COLUMNS)] == list(COLUMNS)
    assert tip_columns(back.columns, "front") == [tip_column("front", i) for i in range(4)]
    np.testing.assert_allclose(back[tip_column("rear", 0)], series[tip_column("rear", 0)])


def test_disc_lift_off_summary_fields():
    series = series_with_tips()
    front, rear = metrics.disc_lift_off(series, "front"), metrics.disc_lift_off(series, "rear")
    assert front["front_disc_lift_off_s"] == pytest.approx(0.201, abs=STEP)
    assert front["front_disc_lift_off_duration_s"] == pytest.approx(0.006, abs=1.5 * STEP)
    assert front["front_disc_lift_off_tips"] == 1
    assert rear["rear_disc_lift_off_duration_s"] == pytest.approx(0.003, abs=1.5 * STEP)
    assert metrics.disc_lift_off(TimeSeries({"time_s": series.time}), "front") == {}


def test_event_peaks_raw_and_filtered_per_disc():
    series = series_with_tips()
    windows = {"front disc": (0.195, 0.345), "rear disc": (0.345, 0.5)}
    record = metrics.event_peaks(series, windows, "CFC60")
    front, rear = record["front disc"], record["rear disc"]
    assert front["window_s"] == [0.195, 0.345]
    g = metrics.STANDARD_GRAVITY
    assert front["raw"]["peak_vertical_acc_com_g"] == pytest.approx(30.0 / g, rel=1e-6)
    assert front["raw"]["peak_vertical_acc_com_g_time_s"] == pytest.approx(0.2, abs=STEP)
    assert rear["raw"]["peak_vertical_acc_com_g"] == pytest.approx(10.0 / g, rel=1e-6)
    assert front["CFC60"]["peak_vertical_acc_com_g"] < 0.6 * front["raw"]["peak_vertical_acc_com_g"]  # 2 ms pulse
    assert front["raw"]["peak_vertical_displacement_mm"] == pytest.approx(0.2, rel=1e-3)
    assert metrics.motion_peaks(series)["peak_pitch_angle_deg"] == pytest.approx(0.1, rel=1e-3)


def test_new_summary_fields_round_trip_and_stay_out_while_unknown(tmp_path):
    series = series_with_tips()
    windows = {"front disc": (0.195, 0.345), "rear disc": (0.345, 0.5)}
    full = CaseMetrics(
        {"peak_axial_acc_com_g": 1.0, **metrics.motion_peaks(series)},
        front_disc_bead_peak_force_time_s=0.2,
        **metrics.disc_lift_off(series, "front"),
        **metrics.disc_lift_off(series, "rear"),
        event_peaks=metrics.event_peaks(series, windows),
    )
    summary = StudySummary("s", (CaseSummary("a", metrics=full), CaseSummary("b", metrics=CaseMetrics({}))))
    write_study_summary(tmp_path, summary)
    assert read_study_summary(tmp_path) == summary
    cases = json.loads((tmp_path / "summary.json").read_text())["cases"]
    assert cases[0]["front_disc_lift_off_tips"] == 1 and "event_peaks" in cases[0]
    assert not any("lift_off" in k or k == "event_peaks" for k in cases[1])
    assert full.lift_off("rear")[2] == 1 and CaseMetrics({}).lift_off("front") == (None, None, None)
