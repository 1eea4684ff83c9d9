"""Richardson extrapolation, observed order and GCI (analysis/convergence.py) on manufactured ladders."""

from __future__ import annotations

import math

import pytest

from pig_exudyn.analysis.convergence import NOISE_FLOOR_FRACTION, SAFETY_FACTOR, grid_convergence
from pig_exudyn.errors import AnalysisError


def ladder(order: float, f0: float = 10.0, c: float = 400.0, steps=(1e-4, 5e-5, 2.5e-5, 1.25e-5)):
    return list(steps), [f0 + c * h**order for h in steps]


@pytest.mark.parametrize("order", [1.0, 2.0])
def test_exact_power_law_gives_its_order_and_limit(order):
    c = 1e3 if order == 1.0 else 1e7
    steps, values = ladder(order, c=c)
    result = grid_convergence(steps, values, noise_floor=0.0)
    assert result.order == pytest.approx(order, rel=1e-8)
    assert result.extrapolated == pytest.approx(10.0, rel=1e-10)
    assert result.asymptotic_ratio == pytest.approx(1.0, rel=1e-6)


def test_gci_is_roache_formula():
    steps, values = ladder(2.0, c=1e7)
    result = grid_convergence(steps, values, noise_floor=0.0)
    f1, f2 = values[-1], values[-2]  # finest two
    expected = SAFETY_FACTOR * abs((f2 - f1) / f1) / (2.0**2 - 1.0)
    assert result.gci_fine == pytest.approx(expected, rel=1e-10)


def test_non_uniform_ratios_recover_the_order():
    steps = [1e-4, 4e-5, 1e-5]
    values = [3.0 - 2e3 * h for h in steps]
    result = grid_convergence(steps, values)
    assert result.order == pytest.approx(1.0, rel=1e-6)
    assert result.extrapolated == pytest.approx(3.0, rel=1e-10)


def test_recommendation_is_the_coarsest_step_in_tolerance_and_never_the_extrapolate():
    steps, values = ladder(1.0, c=1e3)  # errors 1 %, 0.5 %, 0.25 %, 0.125 % of 10
    result = grid_convergence(steps, values, tolerance=0.006)
    assert result.recommended_step == 5e-5
    assert result.recommended_step in steps
    assert result.verdict.startswith("converged to 0.5 % at h = 5e-05 s")


def test_the_previous_circular_verdict_is_not_converged():
    # the solver-comparison report "recommended" its finest step while the pitch peak still moved
    # 4.5 % between 5e-5 and 2.5e-5 s with an observed order of -1.1 (issue text): values diverge
    steps = [1e-4, 5e-5, 2.5e-5]
    values = [1.00, 1.021, 1.067]
    result = grid_convergence(steps, values)
    assert not result.converged and result.order is None
    assert result.verdict.startswith("not converged: refine (diverging")


def test_oscillating_values_are_not_converged():
    result = grid_convergence([1e-4, 5e-5, 2.5e-5], [4.5, 4.7, 4.6])
    assert not result.converged and "oscillating" in result.reason


def test_three_steps_observe_the_order_but_do_not_claim_the_asymptotic_range():
    steps, values = ladder(1.0, c=1e3, steps=(1e-4, 5e-5, 2.5e-5))
    result = grid_convergence(steps, values)
    assert result.order == pytest.approx(1.0) and result.asymptotic_ratio is None
    assert "not checked" in result.reason


def test_round_off_agreement_is_converged_at_the_coarsest_step():
    result = grid_convergence([1e-4, 5e-5, 2.5e-5], [4.5, 4.5, 4.5])
    assert result.converged and result.recommended_step == 1e-4


def test_two_steps_are_refused():
    with pytest.raises(AnalysisError, match="three distinct steps"):
        grid_convergence([1e-4, 5e-5], [1.0, 1.1])


def test_outside_the_asymptotic_range_is_not_converged():
    # first two steps follow order 2, the third breaks the pattern
    steps = [1.25e-5, 2.5e-5, 5e-5, 1e-4]
    values = [10.0 + 1e7 * h**2 for h in steps[:3]] + [10.0 + 1e7 * (5e-5) ** 2 * 1.1]  # coarsest step off the law
    result = grid_convergence(steps, values, noise_floor=0.0)
    assert not result.converged
    assert math.isfinite(result.asymptotic_ratio) and abs(result.asymptotic_ratio - 1.0) > 0.25
    assert "asymptotic" in result.reason


def test_a_contact_peak_that_stops_moving_is_converged_at_the_noise_floor():
    # results/step_convergence, impact law, 3.5 m/s, axial CoM peak [g] at 3.125e-6 ... 5e-5 s:
    # within 0.14 % from 1.25e-5 s on (oscillating, no order), 2.5 % low at 2.5e-5 s - no clean power law
    steps = [3.125e-6, 6.25e-6, 1.25e-5, 2.5e-5, 5e-5]
    values = [5.1647, 5.1575, 5.1586, 5.0378, 4.9540]
    result = grid_convergence(steps, values, tolerance=0.02)
    assert result.order is None and "noise floor" in result.reason
    assert result.recommended_step == 1.25e-5  # not the finest step: coarser ones agree within the tolerance
    assert result.verdict == "converged to 0.12 % at h = 1.25e-05 s"


def test_the_kelvin_ladder_above_the_floor_is_not_converged():
    # results/step_convergence, kelvin law, 3.5 m/s, pitch CoM peak [deg/s^2]: 2.7 % between the finest two
    result = grid_convergence([3.125e-6, 6.25e-6, 1.25e-5, 2.5e-5, 5e-5], [31117.0, 30719.0, 29912.0, 27484.0, 27224.0])
    assert NOISE_FLOOR_FRACTION * 0.02 < abs(31117.0 - 30719.0) / 31117.0
    assert not result.converged
