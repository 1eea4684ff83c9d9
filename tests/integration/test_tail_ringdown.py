"""The tail's outer steps wait for the ring-down: no energy lost where the steps grow (issue: tail drift).

Measured on the 1.5 m/s paper case: switching to the 1 ms tail step about 1 ms after the rear disc's
fine stretch, while the disc still rang, took 2.7 mJ out of the energy balance (numerical damping of
generalized-alpha at the large step), with coarse steps throughout the tail 0.1 mJ. Short run here: the
weld 0.2 m ahead, both discs past it by 0.25 s, then 0.1 s of tail.
"""

from __future__ import annotations

import pytest

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.simulate.run import run_case

pytestmark = pytest.mark.slow


def tail_drift(level: float) -> float:
    """Change of the energy balance [J] after the rear disc's last bead contact plus the window margin."""
    cfg = resolve_config(
        load_parameter_set("paper"),
        {
            "weld.position": "0.2 m",
            "solver.end_time": "0.35 s",
            "drive.velocity": "1.5 m/s",
            "solver.ringdown_level": level,
        },
    )
    s = run_case(cfg).series
    balance = s["kinetic_energy_j"] + s["potential_energy_j"] + s["dissipated_energy_j"] - s["drive_work_j"]
    last_touch = s.time[s["weld_force_rear_disc_n"] > 0.0].max()
    tail = s.time >= last_touch + cfg.solver.window_margin
    assert tail.sum() > 10  # the run has a tail
    return float(balance[-1] - balance[tail][0])


def test_the_drift_at_the_tail_switch_vanishes_with_the_ringdown_wait():
    immediate, waiting = tail_drift(0.0), tail_drift(load_parameter_set("paper").values["solver.ringdown_level"])
    # the mechanism: energy lost where the steps grow while the disc rings (measured 0.80 mJ on this short run)
    assert abs(immediate) > 5e-4, immediate
    assert abs(waiting) < 0.05 * abs(immediate), (immediate, waiting)
