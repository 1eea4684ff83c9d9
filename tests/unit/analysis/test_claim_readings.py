"""Claims judged at each reading (raw, the report's CFC filter, the paper's 250 Hz output), on synthetic cases.

The sweep imitates ``results/paper_velocity`` (issue 20): the raw axial peak rises with the speed
(3.78 -> 4.5 -> 5.16 g) while the weld pulse narrows (1 ms -> 0.25 ms standard deviation), so a
100 Hz low-pass (CFC 60) and a 250 Hz point sampling read it falling. No Exudyn run.
"""

from __future__ import annotations

import numpy as np
import pytest

from pig_exudyn.analysis.case_analysis import ReportOptions, analyse_case
from pig_exudyn.analysis.claims import (
    FAILS,
    HOLDS,
    NOT_APPLICABLE,
    ClaimRecord,
    ClaimResult,
    ReadingVerdict,
    claim_record,
    evaluate_claims,
)
from pig_exudyn.analysis.metrics import STANDARD_GRAVITY
from pig_exudyn.results.summary import CaseMetrics, CaseSummary
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries

STEP, END, HIT = 5e-5, 0.4, 0.25  # [s]: 20 kHz, so every CFC class can be applied
#: (speed [m/s], raw axial peak [g], pulse standard deviation [s])
SWEEP = ((1.5, 3.78, 1.0e-3), (2.5, 4.5, 0.5e-3), (3.5, 5.16, 0.25e-3))
AXIAL = "axial_grows_with_velocity"


def pulse_case(velocity: float, peak_g: float, width_s: float, flt: str = "CFC60"):
    """A case whose only signal is a Gaussian axial pulse of ``peak_g`` at the weld, analysed."""
    t = np.arange(0.0, END + 0.5 * STEP, STEP)
    columns = {name: np.zeros_like(t) for name in COLUMNS}
    columns["time_s"] = t
    columns["axial_position_m"] = velocity * t
    columns["axial_velocity_m_s"] = np.full_like(t, velocity)
    columns["axial_acc_com_m_s2"] = peak_g * STANDARD_GRAVITY * np.exp(-0.5 * ((t - HIT) / width_s) ** 2)
    entry = CaseSummary(
        f"v{velocity}",
        "ok",
        parameters={"drive.velocity": velocity, "weld.height": 0.002},
        metrics=CaseMetrics({"peak_axial_acc_com_g": peak_g}),
    )
    return analyse_case(entry, TimeSeries(columns), ReportOptions(filter=flt))


@pytest.fixture(scope="module")
def sweep() -> list[ClaimRecord]:
    return [claim_record(pulse_case(*case)) for case in SWEEP]


def by_id(records) -> dict[str, ClaimResult]:
    return {c.id: c for c in evaluate_claims(records)}


def test_the_synthetic_sweep_rises_raw_and_falls_through_cfc60(sweep):
    raw = [r.peak("peak_axial_acc_com_g") for r in sweep]
    cfc = [r.at("filtered").peak("peak_axial_acc_com_g") for r in sweep]
    assert raw == [3.78, 4.5, 5.16]  # the summary's own peaks
    assert cfc[0] > cfc[1] > cfc[2] and cfc[0] < raw[0]


def test_a_claim_has_a_verdict_per_reading(sweep):
    claim = by_id(sweep)[AXIAL]
    assert [(r.reading, r.label) for r in claim.readings] == [
        ("raw", "raw"),
        ("filtered", "CFC 60"),
        ("paper_rate", "250 Hz"),
    ]
    assert [r.status for r in claim.readings] == [HOLDS, FAILS, FAILS]
    assert claim.at("filtered").status == FAILS and claim.at("nonsense") is None
    assert "1.5 m/s: 3.78 g" in claim.at("raw").evidence
    assert "1.5 m/s: 3.78 g" not in claim.at("filtered").evidence


def test_the_overall_status_stays_the_raw_verdict(sweep):
    """Readers of ``status`` (fidelity, tables) get what they got before readings were judged apart."""
    claim = by_id(sweep)[AXIAL]
    assert claim.status == claim.at("raw").status == HOLDS
    assert claim.evidence == claim.at("raw").evidence


def test_a_disagreement_line_names_the_readings_and_their_numbers(sweep):
    line = by_id(sweep)[AXIAL].disagreement
    assert line.startswith("holds raw, does not hold at CFC 60 and at 250 Hz: ")
    cfc = sweep[0].at("filtered").peak("peak_axial_acc_com_g")
    assert f"CFC 60: 1.5 m/s: {cfc:.4g} g" in line


def test_agreeing_readings_give_no_disagreement_line():
    """A pulse of one width (2 ms) growing with the speed grows at every reading."""
    records = [claim_record(pulse_case(v, peak, 2e-3)) for v, peak, _ in SWEEP]
    claim = by_id(records)[AXIAL]
    assert [r.status for r in claim.readings] == [HOLDS] * 3 and claim.disagreement == ""
    only_na = ClaimResult(
        "x",
        "x",
        "",
        "",
        HOLDS,
        "",
        (ReadingVerdict("raw", "raw", HOLDS, ""), ReadingVerdict("filtered", "CFC 60", NOT_APPLICABLE, "")),
    )
    assert only_na.disagreement == ""  # not applicable disagrees with nothing


def test_a_higher_class_keeps_more_of_the_spike():
    """Through CFC 1000 (-3 dB at 1650 Hz) the 0.25 ms pulse keeps far more of its peak than through CFC 60."""
    fast = [claim_record(pulse_case(*case, flt="CFC1000")) for case in SWEEP]
    slow = [claim_record(pulse_case(*case)) for case in SWEEP]
    keep = [r.at("filtered").peak("peak_axial_acc_com_g") / r.peak("peak_axial_acc_com_g") for r in fast]
    kept_60 = [r.at("filtered").peak("peak_axial_acc_com_g") / r.peak("peak_axial_acc_com_g") for r in slow]
    assert all(k > k60 for k, k60 in zip(keep, kept_60))
    assert by_id(fast)[AXIAL].at("filtered").label == "CFC 1000"


def test_no_filter_means_no_filtered_reading():
    records = [claim_record(pulse_case(*case, flt="none")) for case in SWEEP]
    assert [r.reading for r in by_id(records)[AXIAL].readings] == ["raw", "paper_rate"]


def test_summary_entries_are_judged_raw_only(sweep):
    """Plain summary entries (failed cases, the fidelity screening) carry the raw reading alone."""
    claim = by_id([r.entry for r in sweep])[AXIAL]
    assert [r.reading for r in claim.readings] == ["raw"] and claim.status == HOLDS


def test_a_case_without_a_reading_is_not_judged_there_on_its_raw_peaks(sweep):
    """A record lacking the filtered reading has no peaks there (not its summary's)."""
    bare = ClaimRecord(sweep[2].entry)  # the 3.5 m/s case, raw only
    assert bare.at("filtered").peak("peak_axial_acc_com_g") is None
    claim = by_id([*sweep[:2], bare])[AXIAL]
    assert claim.status == HOLDS and claim.at("filtered").status == NOT_APPLICABLE
