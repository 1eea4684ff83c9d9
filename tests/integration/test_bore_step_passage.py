"""A PIG through a bore step (``pipe.step``): past it the discs slide as in the narrower bore.

The invariant: once both discs are past a narrowing of 0.5 mm and have rung down, each disc's normal
force and the drive's force (the friction it holds, velocity drive) equal the preload of the same PIG
with its interference 0.5 mm larger and no step - the static solve of the other bore. References for
the contact paths: the per-tip user function (the reference law) for the vectorised kernel, to the 1e-6
the dynamics leave of round-off, and the redundant form for the tree (as tests/integration/
test_clock_wall_solves.py); the energy balance of the case record.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import solve

from pig_exudyn.analysis.metrics import PEAK_KEYS
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.simulate.preload import preloaded_system

#: the step 0.2 m ahead of the body centre at 2.5 m/s: the rear disc is past it by 0.12 s, rung down by 0.25 s
SHORT = {
    "pipe.step": "-0.5 mm",
    "pipe.step_position": "0.2 m",
    "weld.height": "0 mm",
    "drive.mode": "velocity",
    "drive.velocity": "2.5 m/s",
    "solver.end_time": "0.25 s",
}
SETTLED = 0.03  #: [s] the record's last stretch, averaged (several periods of the discs' 50-190 Hz modes)


@pytest.fixture(scope="module")
def passed():
    return solve(SHORT)


def test_past_a_narrowing_the_discs_press_and_hold_as_the_preload_of_the_narrower_bore(passed):
    result, metrics = passed
    s = result.series
    settled = s.time >= s.time[-1] - SETTLED
    narrower = resolve_config(
        load_parameter_set("paper"), {k: v for k, v in SHORT.items() if k != "pipe.step"}, {"disc.interference": "1 mm"}
    )
    _, steady = preloaded_system(narrower)
    assert np.mean(s["normal_force_front_disc_n"][settled]) == pytest.approx(steady.normal_force_front_n, rel=5e-3)
    assert np.mean(s["normal_force_rear_disc_n"][settled]) == pytest.approx(steady.normal_force_rear_n, rel=5e-3)
    # the drive still pulls the PIG back onto its clock (it lagged on the taper): the friction is what is
    # left of the drive's force after the whole PIG's acceleration (Newton's second law, axially)
    d = result.config.disc
    mass = result.config.body.mass + 2 * d.segments * (d.block_mass + d.rod_mass)  # the body and both discs
    friction = np.mean(s["drive_force_n"][settled]) - mass * np.mean(s["axial_acc_com_m_s2"][settled])
    assert friction == pytest.approx(steady.friction_force_n, rel=5e-3)
    assert steady.friction_force_n > 1.3 * result.steady.friction_force_n  # the step matters: +60 % friction
    # the taper is the feature: touched by each disc in its window, by neither once past it
    for disc in ("front", "rear"):
        taper = s[f"weld_force_{disc}_disc_n"]
        assert taper.max() > 50.0 and np.all(taper[settled] == 0.0)
    assert metrics.energy_balance_residual < 0.01


@pytest.mark.slow
def test_every_contact_path_gives_the_same_peaks_through_a_bore_step(passed):
    _, tree = passed
    _, reference = solve(SHORT, **{"model.coordinates": "redundant", "contact.evaluation": "per_tip"})
    _, vectorised = solve(SHORT, **{"model.coordinates": "redundant", "contact.evaluation": "vectorised"})
    for key in PEAK_KEYS:
        assert vectorised.peaks[key] == pytest.approx(reference.peaks[key], rel=1e-6), key
        assert tree.peaks[key] == pytest.approx(reference.peaks[key], rel=1e-4), key
    assert reference.energy_balance_residual < 0.01 and vectorised.energy_balance_residual < 0.01


@pytest.mark.slow
def test_past_a_2_mm_narrowing_the_discs_lean_back_as_the_preload_of_the_narrower_bore_does():
    """2 mm more interference loads the paper's rods past their upright column limit (F l > k3): the
    passage leans them back 25-28 degrees, and the preload reaches the same state by its interference
    ramp - the same normal forces per disc within 0.5 % once the passage has rung down."""
    short = {**SHORT, "pipe.step": "-2 mm", "drive.velocity": "1.5 m/s", "solver.end_time": "0.4 s"}
    result, _ = solve(short)
    s = result.series
    settled = s.time >= s.time[-1] - SETTLED
    narrower = resolve_config(
        load_parameter_set("paper"),
        {k: v for k, v in short.items() if k != "pipe.step"},
        {"disc.interference": "2.5 mm"},
    )
    _, steady = preloaded_system(narrower)
    assert np.mean(s["normal_force_front_disc_n"][settled]) == pytest.approx(steady.normal_force_front_n, rel=5e-3)
    assert np.mean(s["normal_force_rear_disc_n"][settled]) == pytest.approx(steady.normal_force_rear_n, rel=5e-3)
    lean = np.degrees(s["rod_lean_max_front_disc_rad"][settled])
    assert 15.0 < np.mean(lean) < 45.0  # leaning back, far from folded (60 degrees)


@pytest.mark.slow
def test_an_ancf_ring_disc_through_a_narrowing_presses_as_its_preload_of_the_narrower_bore():
    """The ring's contact points meet the stepped wall through the same compiled law: past 0.5 mm they
    press as the ring's own preload at 0.5 mm more interference does (measured: within 0.2 %)."""
    ring = {"disc.model": "ancf_ring", "model.coordinates": "redundant"}
    result, _ = solve(SHORT, **ring)
    s = result.series
    settled = s.time >= s.time[-1] - SETTLED
    narrower = resolve_config(
        load_parameter_set("paper"),
        {k: v for k, v in SHORT.items() if k != "pipe.step"},
        {"disc.interference": "1 mm", **ring},
    )
    _, steady = preloaded_system(narrower)
    assert np.mean(s["normal_force_front_disc_n"][settled]) == pytest.approx(steady.normal_force_front_n, rel=5e-3)
    assert np.mean(s["normal_force_rear_disc_n"][settled]) == pytest.approx(steady.normal_force_rear_n, rel=5e-3)
    assert s["weld_force_front_disc_n"].max() > 50.0 and np.all(s["weld_force_front_disc_n"][settled] == 0.0)
