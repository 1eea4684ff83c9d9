"""The paper's claim checklist on made-up summaries that satisfy and violate each claim."""

from __future__ import annotations

import dataclasses

import pytest

from pig_exudyn.analysis.case_analysis import com_position
from pig_exudyn.analysis.claims import (
    FAILS,
    HOLDS,
    NOT_APPLICABLE,
    ClaimRecord,
    ClaimThresholds,
    evaluate_claims,
    vary_groups,
)
from pig_exudyn.results.summary import CaseMetrics, CaseSummary

BASE = {"weld.height": 0.002, "solver.step": 5e-5, "solver.end_time": 1.0}


def record(
    name,
    velocity=1.5,
    com=0.0,
    status="ok",
    axial=10.0,
    vertical=5.0,
    pitch=7e4,
    axial_front=None,
    vertical_front=None,
    front_vertical=6.0,
    rear_vertical=4.0,
    share=0.9,
    **params,
) -> ClaimRecord:
    peaks = {
        "peak_axial_acc_com_g": axial,
        "peak_vertical_acc_com_g": vertical,
        "peak_pitch_acc_com_deg_s2": pitch,
        "peak_axial_acc_front_g": axial if axial_front is None else axial_front,
        "peak_vertical_acc_front_g": vertical if vertical_front is None else vertical_front,
    }
    entry = CaseSummary(
        name,
        status,
        parameters={**BASE, "drive.velocity": velocity, "body.com_offset": com, **params},
        metrics=CaseMetrics(peaks),
    )
    return ClaimRecord(
        entry,
        {"vertical_com": {"front disc": front_vertical, "rear disc": rear_vertical}},
        {
            f"{kind}/{q}/{f}": share
            for kind, f in (("amplitude", "200"), ("psd", "150"))
            for q in ("axial_com", "vertical_com", "pitch_com")
        },
    )


def by_id(records, thresholds=None):
    return {c.id: c for c in evaluate_claims(records, thresholds)}


def velocity_study(axial=(9.09, 19.63, 20.06), pitch=(7.7e4, 5e4, 3e4), vertical=(6.0, 4.0, 3.0)):
    return [
        record(f"v{v}", velocity=v, axial=a, pitch=p, vertical=z)
        for v, a, p, z in zip((1.5, 2.5, 3.5), axial, pitch, vertical)
    ]


def com_study(axial=(10.0, 10.2, 10.4), pitch=(2.5e4, 7e4, 4e4), vertical_front=(6.9, 8.0, 12.0)):
    return [
        record(name, com=c, axial=a, pitch=p, vertical_front=z)
        for name, c, a, p, z in zip(("front", "middle", "rear"), (0.04, 0.0, -0.04), axial, pitch, vertical_front)
    ]


# ---------------------------------------------------------------- velocity trends


def test_velocity_claims_hold_on_the_papers_trend():
    claims = by_id(velocity_study())
    for cid in ("axial_grows_with_velocity", "pitch_falls_with_velocity", "vertical_falls_with_velocity"):
        assert claims[cid].status == HOLDS, claims[cid]
    assert "1.5 m/s: 9.09 g" in claims["axial_grows_with_velocity"].evidence


@pytest.mark.parametrize(
    "cid, kwargs",
    [
        ("axial_grows_with_velocity", {"axial": (9.0, 19.0, 18.0)}),  # falls at the last step
        ("axial_grows_with_velocity", {"axial": (9.0, 9.1, 20.0)}),  # +1 % is not "grows" (2 % tolerance)
        ("pitch_falls_with_velocity", {"pitch": (5e4, 6e4, 3e4)}),
        ("vertical_falls_with_velocity", {"vertical": (3.0, 4.0, 5.0)}),
    ],
)
def test_velocity_claims_fail_when_violated(cid, kwargs):
    assert by_id(velocity_study(**kwargs))[cid].status == FAILS


def test_velocity_claims_not_applicable_with_one_velocity():
    claims = by_id(com_study())
    claim = claims["axial_grows_with_velocity"]
    assert claim.status == NOT_APPLICABLE and "1.5 m/s" in claim.evidence


def test_cases_differing_in_another_parameter_are_not_compared():
    records = velocity_study()
    records[1].parameters["weld.height"] = 0.003
    records[2].parameters["weld.height"] = 0.004
    assert by_id(records)["axial_grows_with_velocity"].status == NOT_APPLICABLE


def test_trend_tolerance_is_a_threshold():
    records = velocity_study(axial=(9.0, 9.1, 9.2))
    assert by_id(records)["axial_grows_with_velocity"].status == FAILS
    assert by_id(records, ClaimThresholds(trend_tolerance=0.001))["axial_grows_with_velocity"].status == HOLDS


# ---------------------------------------------------------------- centre-of-mass position


def test_com_claims_hold_on_the_papers_pattern():
    claims = by_id(com_study())
    for cid in (
        "com_axial_little",
        "com_pitch_strong",
        "com_vertical_strong",
        "com_middle_pitch_largest",
        "com_rear_front_vertical_largest",
    ):
        assert claims[cid].status == HOLDS, claims[cid]
    assert "spread" in claims["com_axial_little"].evidence


@pytest.mark.parametrize(
    "cid, kwargs",
    [
        ("com_axial_little", {"axial": (8.0, 10.0, 12.0)}),  # 40 % spread
        ("com_pitch_strong", {"pitch": (7e4, 7.1e4, 7.2e4)}),  # 3 % spread
        ("com_vertical_strong", {"vertical_front": (8.0, 8.1, 8.2)}),
        ("com_middle_pitch_largest", {"pitch": (8e4, 7e4, 4e4)}),
        ("com_rear_front_vertical_largest", {"vertical_front": (12.0, 8.0, 6.9)}),
    ],
)
def test_com_claims_fail_when_violated(cid, kwargs):
    assert by_id(com_study(**kwargs))[cid].status == FAILS


def test_com_front_weakest_needs_all_three_quantities():
    weakest = com_study(axial=(9.9, 10.2, 10.4), pitch=(2.5e4, 7e4, 4e4), vertical_front=(6.9, 8.0, 12.0))
    assert by_id(weakest)["com_front_weakest"].status == HOLDS
    not_weakest = com_study(axial=(10.5, 10.2, 10.4))
    assert by_id(not_weakest)["com_front_weakest"].status == FAILS


def test_com_claims_not_applicable_on_a_velocity_study():
    claims = by_id(velocity_study())
    for cid in (
        "com_axial_little",
        "com_pitch_strong",
        "com_vertical_strong",
        "com_middle_pitch_largest",
        "com_rear_front_vertical_largest",
        "com_front_weakest",
    ):
        assert claims[cid].status == NOT_APPLICABLE and claims[cid].evidence


def test_middle_claim_not_applicable_without_a_middle_case():
    records = [r for r in com_study() if r.name != "middle"]
    assert by_id(records)["com_middle_pitch_largest"].status == NOT_APPLICABLE


def test_spread_thresholds_are_options():
    records = com_study(axial=(10.0, 10.5, 11.0))  # 9.5 % spread
    assert by_id(records)["com_axial_little"].status == HOLDS
    assert by_id(records, ClaimThresholds(little_spread=0.05))["com_axial_little"].status == FAILS


# ---------------------------------------------------------------- front vs rear disc, spectral content


def test_front_disc_vertical_claim():
    assert by_id([record("a"), record("b")])["front_disc_vertical_larger"].status == HOLDS
    violated = [record("a"), record("b", front_vertical=3.0, rear_vertical=4.0)]
    claim = by_id(violated)["front_disc_vertical_larger"]
    assert claim.status == FAILS and "b: front 3 g, rear 4 g" in claim.evidence


def test_front_disc_vertical_claim_not_applicable_without_rear_event():
    r = record("a")
    r.event_peaks["vertical_com"].pop("rear disc")
    assert by_id([r])["front_disc_vertical_larger"].status == NOT_APPLICABLE


@pytest.mark.parametrize("cid", ["amplitude_within_200hz", "psd_within_150hz"])
def test_spectral_content_claims(cid):
    assert by_id([record("a", share=0.95)])[cid].status == HOLDS
    assert by_id([record("a", share=0.95), record("b", share=0.5)])[cid].status == FAILS
    bare = dataclasses.replace(record("a"), spectral_share={})
    assert by_id([bare])[cid].status == NOT_APPLICABLE


def test_failed_cases_are_ignored():
    records = velocity_study()
    records.append(record("broken", velocity=4.5, axial=0.0, status="failed"))
    assert by_id(records)["axial_grows_with_velocity"].status == HOLDS


def test_every_claim_is_reported_with_source_and_threshold():
    claims = evaluate_claims(velocity_study())
    assert len(claims) == 12 and len({c.id for c in claims}) == 12
    for c in claims:
        assert c.status in (HOLDS, FAILS, NOT_APPLICABLE)
        assert c.source and c.threshold and c.evidence


def test_helpers():
    assert [com_position(x) for x in (0.04, 0.0, -0.04)] == ["front", "middle", "rear"]
    groups = vary_groups(com_study(), "body.com_offset")
    assert len(groups) == 1 and [g.name for g in groups[0]] == ["rear", "middle", "front"]


def test_summary_entries_without_analysis_are_records_too():
    """Failed cases reach the claims as plain summary entries; the peak trends need no spectra."""
    plain = [r.entry for r in velocity_study()] + [CaseSummary("broken", "failed", "no convergence")]
    claims = by_id(plain)
    assert claims["axial_grows_with_velocity"].status == HOLDS
    assert claims["amplitude_within_200hz"].status == NOT_APPLICABLE
