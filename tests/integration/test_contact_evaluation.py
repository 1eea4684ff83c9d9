"""Per-tip and vectorised contact give the same solved case; output.energy false still reports peaks.

Short runs: the weld is placed 0.2 m ahead so that at 2.5 m/s both discs pass it within 0.13 s
(front disc ~0.05 s, rear ~0.11 s).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import solve

from pig_exudyn.analysis.metrics import PEAK_KEYS
from pig_exudyn.simulate.extract import ENERGY_COLUMNS

# per_tip is the redundant form's reference law (the tree has the compiled kernel only)
SHORT = {
    "weld.position": "0.2 m",
    "solver.end_time": "0.13 s",
    "drive.velocity": "2.5 m/s",
    "model.coordinates": "redundant",
}


@pytest.fixture(scope="module")
def per_tip():
    return solve(SHORT, **{"contact.evaluation": "per_tip"})


@pytest.fixture(scope="module")
def vectorised():
    return solve(SHORT, **{"contact.evaluation": "vectorised"})


def test_both_discs_pass_the_weld_in_the_short_run(per_tip):
    _, m = per_tip
    assert m.front_disc_weld_time_s is not None and m.rear_disc_weld_time_s is not None


def test_vectorised_contact_gives_the_per_tip_peaks(per_tip, vectorised):
    (r0, m0), (r1, m1) = per_tip, vectorised
    # the same law to round-off (unit tests); the dynamics amplify round-off to ~1e-8 at most
    for key in PEAK_KEYS:
        assert m1.peaks[key] == pytest.approx(m0.peaks[key], rel=1e-6), key
    assert r1.steady.friction_force_n == pytest.approx(r0.steady.friction_force_n, rel=1e-9)
    for column in ("normal_force_front_disc_n", "normal_force_rear_disc_n", "weld_force_rear_disc_n"):
        scale = np.max(np.abs(r0.series[column]))
        np.testing.assert_allclose(r1.series[column], r0.series[column], rtol=0, atol=1e-6 * scale)


def test_vectorised_contact_keeps_newton_at_the_per_tip_count(per_tip, vectorised):
    s0, s1 = per_tip[0].statistics, vectorised[0].statistics
    assert s1.steps == s0.steps
    assert s1.newton_iterations <= s0.newton_iterations
    assert s1.jacobian_updates <= s0.jacobian_updates


def test_vectorised_contact_closes_the_energy_balance(vectorised):
    _, m = vectorised
    assert m.energy_balance_residual < 0.01


def test_energy_off_reports_the_same_peaks_and_no_energy(vectorised):
    result, m = solve(SHORT, **{"contact.evaluation": "vectorised", "output.energy": False})
    for key in PEAK_KEYS:
        assert m.peaks[key] == pytest.approx(vectorised[1].peaks[key], rel=1e-12), key
    assert m.energy_balance_residual is None
    assert m.rear_disc_weld_time_s == vectorised[1].rear_disc_weld_time_s
    for column in ENERGY_COLUMNS:
        assert np.all(np.isnan(result.series[column]))
    assert math.isfinite(m.steady_drive_force_n)
