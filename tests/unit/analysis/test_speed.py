"""Speed through the weld passages (dip, overshoot, stall, recovery) and the pressure across the PIG.

Every trace is piecewise linear with its corners on the sample grid, so the interpolated crossings and
the trapezoidal travel are exact and the expected numbers follow in closed form.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pig_exudyn.analysis import speed
from pig_exudyn.analysis.case_analysis import case_speed
from pig_exudyn.analysis.metrics import SPEED_METRIC_BY_KEY, case_speed_metrics, with_speed_metrics
from pig_exudyn.results.records import CaseResult
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, read_study_summary, write_study_summary
from pig_exudyn.results.timeseries import COLUMNS, FLOW_COLUMNS, TimeSeries

STEP = 1e-4  # [s]
END = 0.3  # [s]
V_STEADY = 2.0  # [m/s]


def grid() -> np.ndarray:
    return np.arange(round(END / STEP) + 1) * STEP


def trapezoid_travel(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Position [m] of a velocity trace; exact for a piecewise-linear trace with corners on the samples."""
    return 0.5 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])


def contact(t: np.ndarray, start: float, end: float) -> np.ndarray:
    """A bead force [N] that is positive from ``start`` to ``end`` [s] (by sample index, free of round-off)."""
    k = np.arange(t.size)
    return np.where((k >= round(start / STEP)) & (k <= round(end / STEP)), 100.0, 0.0)


def series_of(times, speeds, contacts=((0.1, 0.105), (0.2, 0.204)), **extra) -> TimeSeries:
    t = grid()
    v = np.interp(t, times, speeds)
    columns = {"time_s": t, "axial_position_m": trapezoid_travel(t, v), "axial_velocity_m_s": v}
    for disc, window in zip(("front", "rear"), contacts):
        columns[f"weld_force_{disc}_disc_n"] = contact(t, *window) if window else np.zeros_like(t)
    columns.update({name: np.interp(t, *points) for name, points in extra.items()})
    return TimeSeries(columns)


# front contact at 0.1 s: down to 0.6 m/s at 0.104 s, over to 2.4 m/s at 0.114 s, back to 2.0 m/s at 0.134 s;
# rear contact at 0.2 s: down to 1.5 m/s at 0.203 s, back at 0.206 s
DIP = ([0.0, 0.1, 0.104, 0.114, 0.134, 0.2, 0.203, 0.206, END], [2.0, 2.0, 0.6, 2.4, 2.0, 2.0, 1.5, 2.0, 2.0])
# the front dip's recovery: from its minimum (0.104 s) until the speed enters 2.0 +- 0.1 m/s for good, on
# the decay from 2.4 m/s at -20 m/s^2: 2.1 m/s at 0.114 + 0.3 / 20 = 0.129 s
FRONT_RECOVERY_M = 0.5 * (0.6 + 2.4) * 0.010 + 0.5 * (2.4 + 2.1) * 0.015
# the rear dip rises at 500 / 3 m/s^2 from 1.5 m/s: 1.9 m/s at 0.203 + 0.4 * 3 / 500 = 0.2054 s
REAR_RECOVERY_M = 0.5 * (1.5 + 1.9) * 0.0024


def test_a_dip_with_overshoot_reads_its_ratio_extremes_time_below_half_and_recovery_per_passage():
    found = speed.speed_metrics(series_of(*DIP), V_STEADY)
    assert found["front_disc_speed_excursion_ratio"] == pytest.approx(1.2, rel=1e-12)
    assert found["front_disc_min_speed_m_s"] == pytest.approx(0.6, rel=1e-12)
    assert found["front_disc_max_speed_m_s"] == pytest.approx(2.4, rel=1e-12)
    # below 1.0 m/s: 0.4 m/s of the fall at 350 m/s^2 and 0.4 m/s of the rise at 180 m/s^2
    assert found["front_disc_time_below_half_speed_s"] == pytest.approx(0.4 / 350 + 0.4 / 180, rel=1e-9)
    assert found["front_disc_recovery_distance_m"] == pytest.approx(FRONT_RECOVERY_M, rel=1e-9)
    assert found["rear_disc_speed_excursion_ratio"] == pytest.approx(1.0, rel=1e-12)  # no overshoot after it
    assert found["rear_disc_min_speed_m_s"] == pytest.approx(1.5, rel=1e-12)
    assert found["rear_disc_time_below_half_speed_s"] == 0.0
    assert found["rear_disc_recovery_distance_m"] == pytest.approx(REAR_RECOVERY_M, rel=1e-9)
    assert not found["stalled"] and not found["front_disc_stalled"] and not found["rear_disc_stalled"]
    assert found["time_held_s"] == 0.0 and found["stall_time_s"] is None and found["restart_time_s"] is None


def test_the_whole_case_recovers_only_once_the_last_passage_has_settled():
    found = speed.speed_metrics(series_of(*DIP), V_STEADY)
    assert found["speed_excursion_ratio"] == pytest.approx(1.2, rel=1e-12)
    assert (found["min_speed_m_s"], found["max_speed_m_s"]) == pytest.approx((0.6, 2.4), rel=1e-12)
    # from the lowest speed (front, 0.104 s) to 0.2054 s, after the rear dip: the travel between them
    between = 0.5 * (2.1 + 2.0) * 0.005 + 2.0 * 0.066 + 0.5 * (2.0 + 1.5) * 0.003
    assert found["recovery_distance_m"] == pytest.approx(FRONT_RECOVERY_M + between + REAR_RECOVERY_M, rel=1e-9)


def test_the_passages_are_the_event_windows_from_each_disc_s_first_bead_force():
    windows = speed.passage_windows(series_of(*DIP))
    assert windows["front disc"] == pytest.approx((0.1, 0.2), abs=1e-12)
    assert windows["rear disc"] == pytest.approx((0.2, END), abs=1e-12)
    assert speed.passage_windows(series_of(*DIP, contacts=((0.1, 0.105), None))) == {
        "front disc": pytest.approx((0.1, END), abs=1e-12)
    }
    no_contact = speed.speed_metrics(series_of(*DIP, contacts=(None, None)), V_STEADY)
    assert "speed_excursion_ratio" in no_contact and not any(k.startswith(("front_", "rear_")) for k in no_contact)


# stall at the front contact: from 1.5 m/s down to rest at 0.102 s, held until 0.150 s, back at 150 m/s^2
STALL = ([0.0, 0.1, 0.102, 0.150, 0.160, END], [1.5, 1.5, 0.0, 0.0, 1.5, 1.5])


def test_a_stall_has_its_start_restart_time_held_and_recovery_from_the_restart():
    found = speed.speed_metrics(series_of(*STALL), 1.5)
    stall_speed = speed.STALL_SPEED_FRACTION * 1.5  # 0.015 m/s
    start, restart = 0.1 + (1.5 - stall_speed) / 750.0, 0.150 + stall_speed / 150.0  # 0.10198 s, 0.1501 s
    for prefix in ("", "front_disc_"):
        assert found[f"{prefix}stalled"] is True
        assert found[f"{prefix}stall_time_s"] == pytest.approx(start, rel=1e-9)
        assert found[f"{prefix}restart_time_s"] == pytest.approx(restart, rel=1e-9)
        assert found[f"{prefix}time_held_s"] == pytest.approx(restart - start, rel=1e-9)
        # within 5 %: 1.425 m/s at 0.1595 s; the travel 75 m/s^2 * (t - 0.15)^2 between restart and then
        assert found[f"{prefix}recovery_distance_m"] == pytest.approx(75.0 * (0.0095**2 - 0.0001**2), rel=1e-9)
        assert found[f"{prefix}min_speed_m_s"] == 0.0
    assert found["rear_disc_stalled"] is False  # the stall began in the front passage


def test_a_pig_that_never_restarts_is_held_to_the_record_end_and_has_no_recovery():
    found = speed.speed_metrics(series_of([0.0, 0.1, 0.102, END], [1.5, 1.5, 0.0, 0.0]), 1.5)
    assert found["stalled"] and found["restart_time_s"] is None
    assert found["time_held_s"] == pytest.approx(END - (0.1 + 1.485 / 750.0), rel=1e-9)
    assert found["recovery_distance_m"] is None and found["front_disc_recovery_distance_m"] is None


def test_a_contact_dip_to_rest_shorter_than_the_stall_time_is_no_stall():
    # a bead contact lasts no longer than a tip takes to cross the 10 mm bead at the paper's slowest speed
    assert speed.STALL_TIME_S > 0.010 / 1.5
    brief = ([0.0, 0.1, 0.101, 0.104, 0.105, END], [1.5, 1.5, 0.0, 0.0, 1.5, 1.5])  # ~3 ms at rest
    found = speed.speed_metrics(series_of(*brief), 1.5)
    assert found["min_speed_m_s"] == 0.0 and not found["stalled"] and not found["front_disc_stalled"]
    assert found["time_held_s"] == 0.0
    assert speed.speed_metrics(series_of(*brief), 1.5, stall_time_s=0.002)["stalled"]  # held 3 ms > 2 ms


def test_a_series_without_flow_columns_has_no_pressure_metrics_and_one_with_them_has_its_differences():
    plain = speed.speed_metrics(series_of(*DIP), V_STEADY)
    assert not any("pressure" in key for key in plain)
    # 10 MPa downstream; 20 kPa across in steady sliding, 70 kPa at the front dip, 30 kPa at the rear one
    upstream = ([0.0, 0.1, 0.104, 0.12, 0.2, 0.203, 0.21, END], 1e7 + np.array([2, 2, 7, 2, 2, 3, 2, 2]) * 1e4)
    flow = speed.speed_metrics(
        series_of(*DIP, pressure_upstream_pa=upstream, pressure_downstream_pa=([0.0, END], [1e7, 1e7])), V_STEADY
    )
    assert flow["steady_pressure_difference_pa"] == pytest.approx(2e4, rel=1e-9)
    assert flow["largest_pressure_difference_pa"] == pytest.approx(7e4, rel=1e-9)
    assert flow["front_disc_largest_pressure_difference_pa"] == pytest.approx(7e4, rel=1e-9)
    assert flow["rear_disc_largest_pressure_difference_pa"] == pytest.approx(3e4, rel=1e-9)
    assert "front_disc_steady_pressure_difference_pa" not in flow  # one steady value per case
    assert {k: v for k, v in flow.items() if "pressure" not in k} == plain  # the speed metrics are the drive's own
    unrecorded = series_of(*DIP, pressure_upstream_pa=([0.0, END], [math.nan] * 2), pressure_downstream_pa=upstream)
    assert speed.speed_metrics(unrecorded, V_STEADY) == plain  # a NaN column counts as absent


@pytest.mark.parametrize("trace", [DIP, STALL])
def test_every_value_is_a_finite_number_a_bool_or_none_and_every_key_is_registered(trace):
    upstream = ([0.0, END], [1.1e5, 1.1e5])
    series = series_of(*trace, pressure_upstream_pa=upstream, pressure_downstream_pa=([0.0, END], [1e5, 1e5]))
    found = speed.speed_metrics(series, 1.5)
    for key, value in found.items():
        assert value is None or isinstance(value, bool) or math.isfinite(value), key
        assert key.removeprefix("front_disc_").removeprefix("rear_disc_") in SPEED_METRIC_BY_KEY, key
    assert {m.key for m in speed.SPEED_METRICS} <= set(found)


def test_travel_falls_back_to_the_integral_of_the_velocity_and_bad_steady_speeds_are_refused():
    series = series_of(*DIP)
    without = TimeSeries({k: v for k, v in series.columns.items() if k != "axial_position_m"})
    np.testing.assert_allclose(speed.travel(without), series["axial_position_m"] - 0.5, atol=1e-12)
    integrated, given = speed.speed_metrics(without, V_STEADY), speed.speed_metrics(series, V_STEADY)
    assert integrated.keys() == given.keys()
    for key in integrated:
        assert integrated[key] == (pytest.approx(given[key], rel=1e-12) if "distance" in key else given[key]), key
    for bad in (0.0, -1.0, math.nan):
        with pytest.raises(ValueError, match="steady speed"):
            speed.speed_metrics(series, bad)


def test_below_intervals_and_settle_time_on_hand_made_samples():
    t = np.arange(6.0)
    assert speed.below_intervals(t, np.array([0.0, 2.0, 2.0, 0.0, 0.0, 2.0]), 1.0) == ((0.0, 0.5), (2.5, 4.5))
    assert speed.time_below(t, np.array([2.0, 0.0, 2.0, 2.0, 2.0, 0.0]), 1.0) == pytest.approx(1.0 + 0.5)
    v = np.array([0.0, 3.0, 1.0, 1.0, 1.0, 1.0])
    assert speed.settle_time(t, v, 1.0, 0.5, 0.0, 5.0) == pytest.approx(1.0 + 1.5 / 2.0)  # 1.5 at t = 1.75
    assert speed.settle_time(t, v, 1.0, 0.5, 2.0, 5.0) == 2.0  # inside the band from the start
    assert speed.settle_time(t, v, 1.0, 0.5, 0.0, 1.0) is None  # ends outside it


def test_the_case_registration_uses_drive_velocity_and_the_summary_event_windows():
    series = series_of(*DIP, contacts=(None, None))  # bead forces unknown: the windows come from the metrics
    result = CaseResult("a", SimpleNamespace(drive=SimpleNamespace(velocity=V_STEADY)), None, None, series)
    metrics = CaseMetrics({}, front_disc_bead_peak_force_time_s=0.102, rear_disc_bead_peak_force_time_s=0.202)
    found = case_speed_metrics(result, metrics)
    assert found["front_disc_recovery_distance_m"] == pytest.approx(FRONT_RECOVERY_M, rel=1e-9)
    assert found["rear_disc_min_speed_m_s"] == pytest.approx(1.5, rel=1e-12)
    resting = CaseResult("b", SimpleNamespace(drive=SimpleNamespace(velocity=0.0)), None, None, series)
    assert case_speed_metrics(resting, metrics) == {}
    # the report's reading: drive.velocity from the entry's parameters, else the initial velocity
    windows = {"front disc": (0.097, 0.197), "rear disc": (0.197, END)}
    assert case_speed(CaseSummary("a"), series, windows) == speed.speed_metrics(series, V_STEADY, windows)
    faster = case_speed(CaseSummary("a", parameters={"drive.velocity": 2.4}), series, windows)
    assert faster["speed_excursion_ratio"] == pytest.approx(1.0, rel=1e-12)
    assert case_speed(CaseSummary("a"), TimeSeries({"time_s": series.time}), windows) == {}


def test_speed_keys_round_trip_through_the_summary_and_old_entries_stay_as_they_were(tmp_path):
    series = series_of(*STALL)
    result = CaseResult("a", SimpleNamespace(drive=SimpleNamespace(velocity=1.5)), None, None, series)
    metrics = CaseMetrics({"peak_axial_acc_com_g": 1.0}, front_disc_bead_peak_force_time_s=0.101)
    entry = with_speed_metrics(CaseSummary("a", metrics=metrics, extra={"warnings": ["w"]}), result)
    old = CaseSummary("b", metrics=CaseMetrics({"peak_axial_acc_com_g": 2.0}))
    assert with_speed_metrics(CaseSummary("c"), result) == CaseSummary("c")  # a failed case: nothing to add
    assert entry.extra["warnings"] == ["w"] and entry.extra["stalled"] is True
    summary = StudySummary("s", (entry, old))
    write_study_summary(tmp_path, summary)
    back = read_study_summary(tmp_path)
    assert back == summary and back.cases[0].value("front_disc_time_held_s") == entry.extra["front_disc_time_held_s"]
    assert back.cases[1].extra == {}


def test_the_flow_columns_are_optional_in_files(tmp_path):
    assert list(COLUMNS)[list(COLUMNS).index("drive_force_n") + 1 :][:4] == list(FLOW_COLUMNS)
    assert [COLUMNS[c] for c in FLOW_COLUMNS] == ["Pa", "Pa", "N", "kg/s"]
    old = series_of(*DIP)  # a series of another drive (or an older file): none of the flow columns
    for name in ("ts.parquet", "ts.csv"):
        (old.to_parquet if name.endswith("parquet") else old.to_csv)(tmp_path / name)
        back = TimeSeries.read(tmp_path / name)
        assert not any(back.has(c) for c in FLOW_COLUMNS)
        assert speed.speed_metrics(back, V_STEADY, speed.passage_windows(old))["stalled"] is False
    t = old.time
    flow = TimeSeries({**old.columns, **{c: np.full_like(t, 1e5) for c in FLOW_COLUMNS}})
    flow.to_parquet(tmp_path / "flow.parquet")
    back = TimeSeries.read(tmp_path / "flow.parquet")
    assert [c for c in back.columns if c in FLOW_COLUMNS] == list(FLOW_COLUMNS)
    np.testing.assert_allclose(back["pressure_upstream_pa"], 1e5, rtol=2**-24)


def test_a_hold_that_twitches_on_the_bead_is_one_stall():
    # 1 m/s, held from 0.2 to 0.6 s; at 0.3 and 0.45 s the discs ring: +-5 cm/s for 5 ms each, no net travel
    t = np.arange(0.0, 0.8, 1e-4)
    v = np.where((t >= 0.2) & (t < 0.6), 0.0, 1.0)
    for start in (0.3, 0.45):
        ring = (t >= start) & (t < start + 0.005)
        v[ring] = 0.05 * np.sin(2.0 * np.pi * (t[ring] - start) / 0.005)
    x = trapezoid_travel(t, v)
    raw = speed.find_stalls(t, v, 0.01)
    joined = speed.find_stalls(t, v, 0.01, position=x)
    assert len(raw) == 3  # the twitches split the hold when the travel is not looked at
    assert len(joined) == 1
    assert joined[0].start_s == pytest.approx(0.2, abs=2e-4)
    assert joined[0].restart_s == pytest.approx(0.6, abs=2e-4)
    assert joined[0].held_s == pytest.approx(0.4, abs=4e-4)
