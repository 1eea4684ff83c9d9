"""What a passage takes (analysis.passage_take): the wall's impulse and work beyond steady friction by balance."""

from __future__ import annotations

import numpy as np
import pytest

from pig_exudyn.analysis.passage_take import passage_take
from pig_exudyn.results.timeseries import TimeSeries

MASS, F0, V0 = 3.3, 70.0, 2.0  # [kg], [N], [m/s]


def _series(pulses, t_end=0.5, dt=1e-5, flow_push=0.0):
    """A rigid PIG at F0 with a medium force F0 + flow_push and wall pulses (start [s], length [s], force [N]).

    Integrated here in closed form per sample (forward sums are exact for the piecewise-constant force).
    """
    t = np.arange(0.0, t_end, dt)
    wall = np.zeros_like(t)
    for start, length, force in pulses:
        wall[(t >= start) & (t < start + length)] += force
    flow = np.full_like(t, F0 + flow_push)
    acc = (flow - F0 - wall) / MASS
    v = V0 + np.concatenate(([0.0], np.cumsum(0.5 * (acc[1:] + acc[:-1]) * dt)))
    kinetic = 0.5 * MASS * v**2
    return (
        TimeSeries(
            {
                "time_s": t,
                "axial_velocity_m_s": v,
                "flow_force_n": flow,
                "kinetic_energy_j": kinetic,
                "potential_energy_j": np.zeros_like(t),
            }
        ),
        wall,
        v,
        t,
    )


def test_the_impulse_and_work_of_known_wall_pulses_are_recovered_and_split_at_the_rear_touch():
    series, wall, v, t = _series([(0.1, 0.005, 300.0), (0.3, 0.004, 200.0)])
    take = passage_take(series, MASS, F0, rear_first_touch=0.2)
    impulse = 300.0 * 0.005 + 200.0 * 0.004  # [N s] the pulses' own integral
    work = float(np.trapezoid(wall * v, t))
    front = float(np.trapezoid((wall * v)[t < 0.2], t[t < 0.2]))
    print(f"impulse {take.impulse_n_s:.6f} / {impulse:.6f} N s, work {take.work_j:.6f} / {work:.6f} J")
    assert take.impulse_n_s == pytest.approx(impulse, rel=2e-3)
    assert take.work_j == pytest.approx(work, rel=2e-3)
    assert take.front_work_j == pytest.approx(front, rel=2e-3)
    assert take.front_work_j + take.rear_work_j == pytest.approx(take.work_j)
    assert take.exit_speed_m_s == pytest.approx(V0 - impulse / MASS, rel=1e-6)
    assert take.least_speed_m_s <= take.exit_speed_m_s


def test_a_medium_that_pushes_harder_is_not_counted_as_the_walls():
    series, *_ = _series([], flow_push=5.0)  # the PIG accelerates under a medium 5 N above F0, no wall pulse
    take = passage_take(series, MASS, F0, rear_first_touch=None)
    assert abs(take.impulse_n_s) < 1e-9 and abs(take.work_j) < 1e-6
    assert take.rear_work_j == 0.0


def test_a_bore_steps_friction_switches_per_disc_where_its_contact_crosses_the_step():
    """A PIG whose discs press 150 and 160 N before a step, 250 and 270 N past it (kappa = F0 / 310 N):
    each disc switches where its contact point (0.08 and -0.08 m at t = 0) reaches the step's centre."""
    from pig_exudyn.analysis.passage_take import step_friction

    t = np.arange(0.0, 0.3, 1e-4)
    x = V0 * t  # the body's travel at 2 m/s
    centre, discs = 0.3, (0.08, -0.08)
    switch = [(centre - d) / V0 for d in discs]  # 0.11 s and 0.19 s
    front = np.where(t < switch[0], 150.0, 250.0)
    rear = np.where(t < switch[1], 160.0, 270.0)
    series = TimeSeries(
        {"time_s": t, "axial_position_m": x, "normal_force_front_disc_n": front, "normal_force_rear_disc_n": rear}
    )
    found = step_friction(series, F0, (150.0, 160.0), discs, centre)
    kappa = F0 / 310.0
    assert found.switch_s == pytest.approx(switch, abs=1e-6)
    assert found.before_n == pytest.approx((150.0 * kappa, 160.0 * kappa))
    assert found.change_n == pytest.approx((100.0 * kappa, 110.0 * kappa))
    assert found.at(np.array([0.05, 0.15, 0.25])) == pytest.approx([F0, F0 + 100.0 * kappa, F0 + 210.0 * kappa])
    # a PIG pushed by exactly that friction takes nothing beyond it: the work against F0(t) is zero
    flow = found.at(t)
    columns = {"time_s": t, "axial_velocity_m_s": np.full_like(t, V0), "flow_force_n": flow}
    steady = TimeSeries(
        {**columns, "kinetic_energy_j": np.full_like(t, 0.5 * MASS * V0**2), "potential_energy_j": 0.0 * t}
    )
    take = passage_take(steady, MASS, found.at(t), rear_first_touch=None)
    assert abs(take.work_j) < 1e-9 and abs(take.impulse_n_s) < 1e-9
    assert passage_take(steady, MASS, F0, rear_first_touch=None).work_j == pytest.approx(
        float(np.trapezoid((flow - F0) * V0, t))
    )  # against the constant F0 the higher friction past the step would count as the wall's work


def test_energy_the_discs_keep_is_taken_from_the_pigs_motion():
    """A PIG at a steady 2 m/s whose medium pushes 5 N beyond F0 for 0.05 s (0.5 J) while its discs store
    it all (their potential energy rises by 0.5 J, as past a bore step): the reduced line's rigid PIG must
    lose those 0.5 J, so the passage took them - the series' own energy would have said 0."""
    t = np.arange(0.0, 0.1, 1e-5)
    push = np.where(t < 0.05, 5.0, 0.0)
    stored = 0.5 * np.clip(t / 0.05, 0.0, 1.0)
    series = TimeSeries(
        {
            "time_s": t,
            "axial_velocity_m_s": np.full_like(t, V0),
            "flow_force_n": F0 + push,
            "kinetic_energy_j": np.full_like(t, 0.5 * MASS * V0**2),
            "potential_energy_j": stored,
        }
    )
    take = passage_take(series, MASS, F0, rear_first_touch=None)
    assert take.work_j == pytest.approx(0.5, rel=1e-3)
    assert take.impulse_n_s == pytest.approx(0.25, rel=1e-3)
