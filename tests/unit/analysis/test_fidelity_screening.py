"""The screening read point by point: growth ratio, Morris ranking, claim regions (synthetic responses)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pig_exudyn.analysis import fidelity
from pig_exudyn.analysis.claims import FAILS, HOLDS, NOT_APPLICABLE, ClaimResult
from pig_exudyn.analysis.fidelity import GROWTH, PaperRow, design_point, relative_error, screen, within
from pig_exudyn.analysis.paper_values import load_paper_values
from pig_exudyn.config.design import Design, DesignConditions, DesignRange

VALUES = {v.id: v for v in load_paper_values()}
VELOCITIES = (1.5, 2.5, 3.5)


def design() -> Design:
    ranges = (
        DesignRange("drive.pulse_amplitude", 0.0, 600.0, "N"),
        DesignRange("disc.rod_length", 0.012, 0.022, "m"),
        DesignRange("contact.stiffness", 3e4, 1e6, "N/m", "log"),
    )
    return Design(
        "morris",
        5,
        ranges,
        trajectories=6,
        at=DesignConditions("drive.velocity", VELOCITIES, "m/s", tuple(f"{v} m/s" for v in VELOCITIES)),
    )


def synthetic_cases(d: Design):
    """Cases whose axial peak is 3 g + pulse / 31 N/g, times (v / 1.5)^(rod share): a known response."""
    unit = d.unit_points()
    cases = []
    for i, (pulse, rod, _) in enumerate(unit):
        for j, v in enumerate(VELOCITIES):
            axial = (3.0 + 600.0 * pulse / 31.0) * (v / 1.5) ** rod
            cases.append(SimpleNamespace(name=f"morris-{i:03d}-a{j}", velocity=v, axial=axial))
    return cases


def rows_of(cases):
    """Each case's paper row: its axial peak at step resolution and 0.8 x that read at 250 Hz."""
    rows = {}
    for case in cases:
        pv = VALUES[f"axial_peak_v{case.velocity:g}"]
        rows[case.name] = [PaperRow(pv, "peak |x|, record", "g", pv.value, case.axial, 0.8 * case.axial)]
    return rows


def fake_claims(records):
    axial = [r.axial for r in records]
    rising = all(b > 1.05 * a for a, b in zip(axial, axial[1:]))
    return [
        ClaimResult("axial_grows_with_velocity", "axial grows", "Sec. 5.1", "", HOLDS if rising else FAILS, ""),
        ClaimResult("com_axial_little", "com", "Sec. 5.2", "", NOT_APPLICABLE, ""),
    ]


@pytest.fixture()
def screened(monkeypatch):
    monkeypatch.setattr(fidelity, "evaluate_claims", fake_claims)
    d = design()
    cases = synthetic_cases(d)
    return d, screen(d, cases, rows_of(cases), values=list(VALUES.values()))


def test_growth_ratio_per_point_and_reading(screened):
    d, result = screened
    growth = result.output(f"{GROWTH}|step")
    rod = d.unit_points()[:, 1]
    np.testing.assert_allclose(growth.values, (3.5 / 1.5) ** rod)
    assert growth.paper == pytest.approx(20.06 / 9.09)  # Sec. 5.1 (1): 9.09 g and 20.06 g
    sampled = result.output(f"{GROWTH}|paper_rate")
    np.testing.assert_allclose(sampled.values, growth.values)  # both peaks read 0.8x: the ratio is the same


def test_morris_ranks_the_key_that_drives_each_response(screened):
    _, result = screened
    slow = result.output("axial_peak_v1.5|peak |x|, record|step")
    assert fidelity.ranking(slow)[0][0] == "drive.pulse_amplitude"  # at 1.5 m/s only the pulse matters
    assert slow.indices.indices["disc.rod_length"]["mu_star"] < 1e-9
    assert fidelity.ranking(result.output(f"{GROWTH}|step"))[0][0] == "disc.rod_length"
    assert result.output(f"{GROWTH}|step").indices.indices["contact.stiffness"]["mu_star"] < 1e-9


def test_claim_regions_say_where_a_claim_holds(screened):
    d, result = screened
    regions = {r.id: r for r in result.claims}
    assert "com_axial_little" not in regions  # not decidable on a velocity chain: left out, not counted as failing
    grows = regions["axial_grows_with_velocity"]
    rod = d.unit_points()[:, 1]
    expected = (3.5 / 2.5) ** rod > 1.05  # the smaller step of the chain decides
    np.testing.assert_array_equal(grows.holds, expected)
    key, low, high = grows.strongest(1)[0]
    assert key == "disc.rod_length" and high > low
    value = regions["axial_peak_v1.5|peak |x|, record"]
    assert value.count == sum(within(3.0 + 600.0 * p / 31.0, 9.09) for p in d.unit_points()[:, 0])


def test_case_names_and_magnitude_comparison():
    assert design_point("morris-012-a1") == (12, 1) and design_point("lhs-003") == (3, 0)
    assert design_point("velocity-1.5m_s") is None
    assert within(-6.0e4, -7.01e4) and not within(-4.0e4, -7.01e4)  # magnitudes: Sec. 5.1 (2) prints no sign
    assert relative_error(-6.0e4, -7.01e4) == pytest.approx(6.0 / 7.01 - 1.0)
    assert math.isnan(relative_error(math.nan, 1.0)) and not within(1.0, 0.0)


def test_kept_screening_values_round_trip():
    import json

    from pig_exudyn.report.fidelity_readings import rows_from_record, rows_json, rows_record

    pv = VALUES["pitch_min_front_v1.5"]
    step = -65432.10987654321  # every digit kept
    rows = {"morris-000-a0": [PaperRow(pv, "minimum, front disc", "deg/s²", pv.value, step, math.nan, -6.0e4)]}
    text = rows_json(rows_record(rows))
    assert len(text.splitlines()) == 8  # a row a line, not a field a line
    again = rows_from_record(json.loads(text))
    (row,) = again["morris-000-a0"]
    assert row.value == pv and row.step == step and math.isnan(row.paper_rate) and row.filtered == -6.0e4
    older = {"cases": {"m": [{"id": pv.id, "what": "w", "unit": "u", "paper": 1, "step": 2, "paper_rate": 3}]}}
    assert rows_from_record(older)["m"][0].step == 2.0  # a file written a field a line reads the same
    assert rows_from_record(
        {"cases": {"x": [{"id": "no_such_value", "what": "", "unit": "", "paper": 1, "step": 1, "paper_rate": 1}]}}
    ) == {"x": []}
