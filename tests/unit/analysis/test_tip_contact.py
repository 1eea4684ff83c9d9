"""Per tip and per disc at the bead: which tips lift off and where, first touch, peak and last touch.

Synthetic series with known answers; no Exudyn run.
"""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest

from pig_exudyn.analysis import metrics
from pig_exudyn.analysis.events import bead_contact
from pig_exudyn.errors import ConfigError
from pig_exudyn.report.findings import lift_off_table
from pig_exudyn.report.tables import run_table, tips_off_text
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, read_study_summary, write_study_summary
from pig_exudyn.results.timeseries import TimeSeries, tip_angle_deg, tip_column

STEP = 1e-4  # [s]
TIPS = 8  # the paper's disc.segments


def bead_force(t: np.ndarray, touch: float, peak: float, leave: float, height: float = 90.0) -> np.ndarray:
    """A bead normal force [N]: zero before ``touch``, rising to ``height`` at ``peak``, zero again at ``leave``."""
    rise = np.clip((t - touch) / (peak - touch), 0.0, None)
    fall = np.clip((leave - t) / (leave - peak), 0.0, None)
    return height * np.where(t <= peak, rise, fall) * ((t > touch) & (t < leave))


def synthetic_series() -> TimeSeries:
    """Front disc: tips 3 and 5 leave the wall; the bead touched at 0.2000 s, peaking 8 ms later (the
    gap the issue reports), left at 0.2150 s. The rear disc never reaches the bead; its tip 0 lifts once."""
    t = np.arange(0.0, 0.3, STEP)
    columns = {"time_s": t}
    columns["weld_force_front_disc_n"] = bead_force(t, 0.2, 0.208, 0.215)
    columns["weld_force_rear_disc_n"] = np.zeros_like(t)
    for disc in ("front", "rear"):
        for i in range(TIPS):
            force = np.full_like(t, 18.0)
            if disc == "front" and i == 3:
                force[(t >= 0.2050) & (t < 0.2070)] = 0.0  # 2 ms off
                force[(t >= 0.2100) & (t < 0.2105)] = 0.0  # and 0.5 ms later
            if disc == "front" and i == 5:
                force[(t >= 0.2080) & (t < 0.2090)] = 0.0  # 1 ms off
            if disc == "rear" and i == 0:
                force[(t >= 0.25) & (t < 0.2503)] = 0.0
            columns[tip_column(disc, i)] = force
    return TimeSeries(columns)


def test_tip_numbering_counts_from_the_top_towards_plus_y():
    # the builder's segment angle 2 pi i / n, from +z towards +y (model.builder, simulate.extract)
    assert [tip_angle_deg(i, TIPS) for i in (0, 2, 4, 6)] == [0.0, 90.0, 180.0, 270.0]
    assert tip_angle_deg(1, 12) == pytest.approx(30.0)


def test_bead_contact_first_touch_peak_and_last_touch():
    t = np.arange(0.0, 0.3, STEP)
    contact = bead_contact(t, bead_force(t, 0.2, 0.208, 0.215))
    assert contact.first_touch_s == pytest.approx(0.2, abs=1.01 * STEP)
    assert contact.peak_force_time_s == pytest.approx(0.208, abs=1e-9)
    assert contact.peak_force_n == pytest.approx(90.0, rel=1e-9)
    assert contact.last_touch_s == pytest.approx(0.215, abs=1.01 * STEP)
    assert contact.peak_force_time_s - contact.first_touch_s == pytest.approx(0.008, abs=1.01 * STEP)
    assert bead_contact(t, np.zeros_like(t)) is None


def test_disc_lift_off_names_each_tip_with_its_angle():
    series = synthetic_series()
    front = metrics.disc_lift_off(series, "front")["front_disc_lift_off_by_tip"]
    assert [(r["tip"], r["angle_deg"]) for r in front] == [(3, 135.0), (5, 225.0)]
    tip3, tip5 = front
    assert tip3["first_s"] == pytest.approx(0.205, abs=1e-9)
    assert tip3["longest_s"] == pytest.approx(0.002, abs=1.01 * STEP)
    assert tip3["total_s"] == pytest.approx(0.0025, abs=2.01 * STEP)
    assert tip5["longest_s"] == pytest.approx(0.001, abs=1.01 * STEP)
    rear = metrics.disc_lift_off(series, "rear")
    assert [r["tip"] for r in rear["rear_disc_lift_off_by_tip"]] == [0] and rear["rear_disc_lift_off_tips"] == 1


def test_disc_bead_contact_keys_carry_their_units():
    series = synthetic_series()
    front = metrics.disc_bead_contact(series, "front")
    assert set(front) == {
        "front_disc_bead_first_touch_s",
        "front_disc_bead_last_touch_s",
        "front_disc_bead_peak_force_n",
    }
    assert front["front_disc_bead_first_touch_s"] == pytest.approx(0.2, abs=1.01 * STEP)
    assert metrics.disc_bead_contact(series, "rear") == {}  # never touched: nothing to say
    assert metrics.bead_peak_force_time(series.time, series["weld_force_front_disc_n"]) == pytest.approx(0.208)


def full_metrics() -> CaseMetrics:
    series = synthetic_series()
    return CaseMetrics(
        {"peak_axial_acc_com_g": 1.0},
        front_disc_bead_peak_force_time_s=0.208,
        **metrics.disc_lift_off(series, "front"),
        **metrics.disc_lift_off(series, "rear"),
        **metrics.disc_bead_contact(series, "front"),
    )


def test_summary_holds_the_contact_keys_and_reads_them_back(tmp_path):
    summary = StudySummary("s", (CaseSummary("a", metrics=full_metrics()),))
    write_study_summary(tmp_path, summary)
    assert read_study_summary(tmp_path) == summary
    entry = json.loads((tmp_path / "summary.json").read_text())["cases"][0]
    assert entry["front_disc_bead_peak_force_time_s"] == 0.208 and "front_disc_weld_time_s" not in entry
    assert entry["front_disc_lift_off_by_tip"][0] == {
        "tip": 3,
        "angle_deg": 135.0,
        "first_s": pytest.approx(0.205),
        "longest_s": pytest.approx(0.002, abs=1.01 * STEP),
        "total_s": pytest.approx(0.0025, abs=2.01 * STEP),
    }
    assert "rear_disc_bead_first_touch_s" not in entry  # the rear disc never touched: left out, read as None


def test_a_summary_with_the_old_weld_time_key_reads_as_the_peak_force_time():
    old = CaseSummary.from_dict({"name": "a", "front_disc_weld_time_s": 0.3, "rear_disc_weld_time_s": None})
    assert old.metrics.front_disc_bead_peak_force_time_s == 0.3 and old.metrics.weld_time_s("front") == 0.3
    assert old.extra == {} and "front_disc_weld_time_s" not in old.to_dict()  # written under the new name
    assert old.metrics.front_disc_weld_time_s == 0.3 and old.metrics["rear_disc_weld_time_s"] is None  # old names
    with pytest.raises(ConfigError, match="front_disc_lift_off_by_tip"):
        CaseSummary.from_dict({"name": "a", "front_disc_lift_off_by_tip": [{"tip": 1}]})


def test_report_tables_say_which_tips_at_which_angle():
    case = SimpleNamespace(name="a", entry=CaseSummary("a", metrics=full_metrics()))
    table = lift_off_table([case])
    row = dict(zip(table.columns, table.rows[0]))
    assert row["front disc: which: tip (angle)"] == "3 (135°), 5 (225°)"
    assert row["rear disc: which: tip (angle)"] == "0 (0°)"
    assert "counter-clockwise" in table.note
    rows = {r[0]: r[1] for r in run_table(case.entry).rows}
    assert rows["front_disc_bead_first_touch_s"] == pytest.approx(0.2, abs=1.01 * STEP)
    assert rows["front_disc_bead_peak_force_time_s"] == 0.208 and rows["front_disc_bead_last_touch_s"] > 0.214
    assert rows["front_disc_lift_off_by_tip"] == "3 (135°), 5 (225°)"
    assert tips_off_text([]) == "none" and tips_off_text(None) is None
