"""The trust line's numbers (pig_exudyn.analysis.trust) on synthetic series with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from pig_exudyn.analysis.metrics import STANDARD_GRAVITY
from pig_exudyn.analysis.trust import (
    PASSAGE_TAIL_S,
    case_trust,
    drive_part_at_peak,
    drive_shares,
    measured_trust,
    passage_window,
    weld_event_energy,
)
from pig_exudyn.results.summary import CaseMetrics, CaseSummary
from pig_exudyn.results.timeseries import TimeSeries
from pig_exudyn.results.trust import CaseTrust

STEP = 1e-4  # [s]
FRONT, REAR = 0.2, 0.3  # [s] bead contacts
MASS, STEADY = 3.14, 72.0  # [kg], [N]


def _series() -> TimeSeries:
    """Sliding at 1.5 m/s; the passages take 0.81 J of kinetic energy, the balance drifts by 3.6 mJ at 0.35 s."""
    t = np.arange(0.0, 0.6 + STEP / 2, STEP)
    dip = 0.81 * np.clip((t - FRONT) / 0.01, 0.0, 1.0) * (t < 0.32)  # falls over 10 ms, back after 0.32 s
    kinetic = 0.5 * MASS * 1.5**2 - dip
    dissipated = 70.0 * t + dip  # what the bead takes is dissipated: the balance holds ...
    drift = 3.6e-3 * (t >= 0.35)  # ... until the step from which it is off by 3.6 mJ
    push = np.where(np.abs(t - FRONT) < 5e-4, 94.2, 0.0)  # [N] the drive's pulse: 30 m/s^2 on the body
    axial = push / MASS + np.where(np.abs(t - FRONT) < 5e-4, 10.0, 0.0)  # the discs add 10 m/s^2
    return TimeSeries(
        {
            "time_s": t,
            "kinetic_energy_j": kinetic,
            "potential_energy_j": np.zeros_like(t),
            "dissipated_energy_j": dissipated + drift,
            "drive_work_j": 70.0 * t,
            "drive_force_n": STEADY + push,
            "axial_acc_com_m_s2": axial,
            "axial_acc_front_m_s2": 2.0 * axial,
        }
    )


def _entry(**parameters) -> CaseSummary:
    metrics = CaseMetrics(
        {},
        front_disc_weld_time_s=FRONT,
        rear_disc_weld_time_s=REAR,
        predicted_front_weld_window_s=(FRONT - 0.004, FRONT + 0.004),
        predicted_rear_weld_window_s=(REAR - 0.004, REAR + 0.006),
        steady_drive_force_n=STEADY,
    )
    return CaseSummary("c", parameters={"body.mass": MASS, **parameters}, metrics=metrics)


def test_the_passage_window_holds_both_passages_and_the_rear_ring_down():
    start, end = passage_window(_entry().metrics, 0.6)
    assert start == pytest.approx(FRONT - 0.004 - 0.005)  # 5 ms before the predicted front window
    assert end == pytest.approx(REAR + 0.006 + PASSAGE_TAIL_S)  # the later of contact and predicted end


def test_the_energy_residual_is_the_drift_against_the_kinetic_energy_dip():
    found = weld_event_energy(_series(), (0.19, 0.4))
    assert found["weld_event_energy_j"] == pytest.approx(0.81)
    assert found["energy_drift_j"] == pytest.approx(3.6e-3)
    assert found["energy_residual_of_weld_event"] == pytest.approx(3.6e-3 / 0.81)
    before = weld_event_energy(_series(), (0.19, 0.34))  # the window closes before the drift
    assert before["energy_drift_j"] == pytest.approx(0.0, abs=1e-9)


def test_no_energy_sensors_give_no_energies():
    series = _series()
    series.columns["kinetic_energy_j"] = np.full_like(series.time, np.nan)
    assert set(weld_event_energy(series, (0.19, 0.4)).values()) == {None}


def test_the_drive_share_is_its_own_push_at_the_peak_over_the_peak():
    series = _series()
    at, peak, drive = drive_part_at_peak(series["axial_acc_com_m_s2"], series["drive_force_n"], STEADY, MASS)
    assert series.time[at] == pytest.approx(FRONT, abs=1e-3)
    assert (peak, drive) == pytest.approx((40.0, 30.0))
    shares = drive_shares(series, STEADY, MASS)
    assert shares == pytest.approx({"peak_axial_acc_com_g": 0.75, "peak_axial_acc_front_g": 0.375})
    assert drive_shares(series, None, MASS) == {}  # no steady drive force: no split


def test_case_trust_joins_coverage_energy_drive_and_warnings(paper_config):
    entry = _entry(**{"drive.mode": "paper"})
    measured = measured_trust(_series(), entry)
    soft = {**paper_config.flat(), "disc.k_radial": 25e3}
    trust = case_trust(entry, soft, ["w1", "w1", "w2"], measured)
    assert trust.converged is False
    assert trust.coverage_nearest == {"disc.k_radial": 50e3} and trust.coverage_distance_rel == {"disc.k_radial": 0.5}
    assert trust.energy_residual_of_weld_event == pytest.approx(3.6e-3 / 0.81)
    assert trust.drive_mode == "paper" and trust.warnings == ("w1", "w2")  # each warning once
    assert trust.drive_share_of_peak["peak_axial_acc_com_g"] == pytest.approx(0.75)
    # the record round-trips through the summary's JSON form
    assert CaseTrust.from_dict(trust.to_dict()) == trust


def test_the_fidelity_split_is_the_trust_lines(monkeypatch):
    from types import SimpleNamespace

    from pig_exudyn.analysis import fidelity

    monkeypatch.setattr(fidelity, "com_of", lambda case: "middle")
    share = fidelity.axial_share(SimpleNamespace(series=_series(), entry=_entry(**{"drive.velocity": 1.5})))
    assert share.peak_g == pytest.approx(40.0 / STANDARD_GRAVITY) and share.drive_g == pytest.approx(
        30.0 / STANDARD_GRAVITY
    )
