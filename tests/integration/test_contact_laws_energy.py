"""Each contact law in the full model: the preload solves and the energy balance closes through the weld.

0.35 s at 1.5 m/s takes the front disc over the bead (predicted window ~0.28 s, paper.yaml weld.position).
"""

from __future__ import annotations

import pytest
from helpers import solve

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.specs import CONTACT_LAWS
from pig_exudyn.simulate.preload import preloaded_system

SHORT = {"solver.end_time": "0.35 s", "drive.velocity": "1.5 m/s"}
RESIDUAL = 1e-3  # [-] energy-balance residual relative to the larger energy flow (issue 9)


@pytest.mark.parametrize("law", CONTACT_LAWS)
def test_energy_balance_closes_for_each_law(law):
    result, metrics = solve(SHORT, "paper", **{"contact.law": law})
    assert metrics.front_disc_weld_time_s is not None  # the front disc crossed the bead
    assert metrics.energy_balance_residual < RESIDUAL


def test_steady_state_depends_on_the_elastic_part_only():
    # at rest every law is k d^e: the three laws share the paper set's preload to solver tolerance
    steady = [
        preloaded_system(resolve_config(load_parameter_set("paper"), SHORT, {"contact.law": law}))[1]
        for law in CONTACT_LAWS
    ]
    for other in steady[1:]:
        assert other.friction_force_n == pytest.approx(steady[0].friction_force_n, rel=1e-6)
        assert other.normal_force_front_n == pytest.approx(steady[0].normal_force_front_n, rel=1e-6)


def test_adams_defaults_preload_solves_in_both_coordinate_forms():
    # k = 3.98e11 N/m^2.2: the tips take ~6 % of the interference; a linear-share initial guess fails here.
    # The tree's Newton cycled at 25 % friction on the shipped ramp until a failed stage was halved.
    adams = resolve_config(load_parameter_set("adams_defaults"), SHORT)
    assert adams.model.coordinates == "minimal"  # the shipped default, inherited from paper
    _, steady = preloaded_system(adams)
    assert steady.friction_force_n > 0.0
    assert steady.normal_force_front_n > 0.0 and steady.normal_force_rear_n > 0.0
    _, joints = preloaded_system(adams.replace(**{"model.coordinates": "redundant"}))
    assert steady.friction_force_n == pytest.approx(joints.friction_force_n, rel=1e-7)
    assert steady.normal_force_front_n == pytest.approx(joints.normal_force_front_n, rel=1e-6)


@pytest.mark.slow
def test_energy_balance_closes_at_adams_defaults():
    # the stiff IMPACT law needs a finer step for the balance (5e-5 s gives 1.5e-3; measured 5.0e-4 at 1e-5 s)
    _, metrics = solve(SHORT, "adams_defaults", **{"solver.step": "1e-5 s"})
    assert metrics.front_disc_weld_time_s is not None
    assert metrics.energy_balance_residual < RESIDUAL
