"""Physics invariants of the full PIG model (paper Sec. 4: body + 2 discs x 8 segments, weld contact).

The runs are shortened by placing the weld 0.2 m ahead (front disc at ~0.09 s, rear at ~0.2 s at
1.5 m/s) so that both discs pass it in a 0.25 s run.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import solve

from pig_exudyn.model.contact import weld_contact_half_width

SHORT = {"weld.position": "0.2 m", "solver.end_time": "0.25 s", "drive.velocity": "1.5 m/s"}


@pytest.fixture(scope="module")
def shipped():
    """The shipped solver setting (generalized-alpha, rho 0.8, fine step 1.25e-5 s, weld-window schedule)."""
    return solve(SHORT)


@pytest.fixture(scope="module")
def half_step():
    return solve(SHORT, **{"solver.step": "6.25e-6 s"})  # half the shipped fine step


@pytest.fixture(scope="module")
def trapezoidal():
    return solve(SHORT, **{"solver.type": "trapezoidal"})


def test_steady_drive_force_equals_dynamic_friction_of_the_normal_forces(shipped):
    result, m = shipped
    # Coulomb: before the weld the drive balances mu_d x total normal force (Sec. 4.2: force = friction)
    assert m["steady_drive_force_n"] == pytest.approx(m["steady_mu_dynamic_normal_force_n"], rel=0.02)
    assert m["steady_drive_force_n"] > 0.0


def test_start_is_steady_sliding_without_transient(shipped):
    result, _ = shipped
    s = result.series
    before = s.time < result.steady.pulse_windows_s[0][0] - 0.005
    # preloaded steady state: the body neither accelerates nor changes speed before the weld
    assert np.max(np.abs(s["axial_acc_com_m_s2"][before])) < 0.05
    assert np.max(np.abs(s["vertical_acc_com_m_s2"][before])) < 0.05
    assert np.max(np.abs(s["axial_velocity_m_s"][before] - 1.5)) < 1e-4


def test_weld_pulses_occur_where_the_geometry_puts_them(shipped):
    result, m = shipped
    s, cfg = result.series, result.config
    for disc, key in (("front", "front_disc_weld_time_s"), ("rear", "rear_disc_weld_time_s")):
        tip0 = getattr(result.steady, f"tip_axial_position_{disc}_m")
        # the tips are over the bead crest when the body has moved weld.position - tip position
        travel = s["axial_position_m"] - s["axial_position_m"][0]
        crest_time = np.interp(cfg.weld.position - tip0, travel, s.time)
        window = weld_contact_half_width(cfg) / cfg.drive.velocity
        # the bead force peaks inside the contact window; it may trail the crest by up to one
        # more half-width because the bead's axial push leans the rods back (tips lag the hinges)
        assert crest_time - window < m[key] < crest_time + 2 * window, (disc, m[key], crest_time)
    assert m["rear_disc_weld_time_s"] > m["front_disc_weld_time_s"]


def test_constant_velocity_drive_spaces_the_pulses_by_disc_spacing_over_velocity():
    result, m = solve(SHORT, **{"drive.mode": "velocity"})
    cfg = result.config
    spacing = cfg.disc.front_position - cfg.disc.rear_position
    assert m["rear_disc_weld_time_s"] - m["front_disc_weld_time_s"] == pytest.approx(spacing / 1.5, rel=0.02)
    s = result.series
    # the PI drive holds the speed on average: integral action on the position error
    mean_speed = (s["axial_position_m"][-1] - s["axial_position_m"][0]) / (s.time[-1] - s.time[0])
    assert mean_speed == pytest.approx(1.5, rel=0.01)


def test_energy_balance_closes(shipped):
    _, m = shipped
    assert m["energy_balance_residual"] < 0.01


def test_energy_terms_are_physical(shipped):
    result, _ = shipped
    s = result.series
    assert np.all(np.diff(s["dissipated_energy_j"]) >= -1e-12)  # dissipation never returns energy
    # kinetic energy of 3.14 kg + 16 x 10 g sliding at 1.5 m/s before the weld
    mass = result.config.body.mass + 16 * (result.config.disc.block_mass + result.config.disc.rod_mass)
    assert s["kinetic_energy_j"][0] == pytest.approx(0.5 * mass * 1.5**2, rel=1e-3)


def test_weld_excites_the_body(shipped):
    _, m = shipped
    assert m["peak_axial_acc_com_g"] > 1.0
    assert m["peak_vertical_acc_com_g"] > 1.0


def test_generalized_alpha_and_trapezoidal_agree_on_the_axial_peak(shipped, trapezoidal):
    assert trapezoidal[1]["peak_axial_acc_com_g"] == pytest.approx(shipped[1]["peak_axial_acc_com_g"], rel=0.05)


def test_halving_the_step_changes_the_axial_peak_by_less_than_3_percent(shipped, half_step):
    assert half_step[1]["peak_axial_acc_com_g"] == pytest.approx(shipped[1]["peak_axial_acc_com_g"], rel=0.03)


def test_no_nan_is_written(shipped, trapezoidal, half_step):
    for result, _ in (shipped, trapezoidal, half_step):
        for name, values in result.series.columns.items():
            assert np.all(np.isfinite(values)), name


def test_symmetric_pig_without_gravity_does_not_pitch():
    # no gravity and a centred mass: the disc ring is symmetric about the axis, so the weld ring
    # excites no pitch and no vertical motion (up to round-off)
    result, m = solve(SHORT, **{"environment.gravity": "0 m/s^2", "solver.end_time": "0.12 s"})
    assert m["peak_axial_acc_com_g"] > 1.0
    assert m["peak_vertical_acc_com_g"] < 1e-3 * m["peak_axial_acc_com_g"]
    assert m["peak_pitch_acc_com_deg_s2"] < 1e-2
