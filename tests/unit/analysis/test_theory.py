"""The paper's analytic models (pig_exudyn.analysis.theory): Eqs. 10-16 by hand, bead and rod geometry, reduced ODEs.

No Exudyn here; the Exudyn counterparts of these systems are in tests/integration/test_modes.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.analysis import theory as th
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.model.contact import weld_contact_half_width

CFG = resolve_config(load_parameter_set("paper"))
# Table 1 in SI (k3 = 20 N mm/deg, c3 read as 0.01 N mm s/deg, see the paper parameter set)
K1, C1, K2, C2 = 50e3, 10.0, 50e3, 10.0
K3, C3 = 20e-3 * 180 / math.pi, 0.01e-3 * 180 / math.pi


def two_segments(**overrides):
    """The paper's worked case n = 2 with unequal masses, so that indexing errors show."""
    values = dict(
        block_mass=(0.004, 0.006),
        rod_mass=(0.005, 0.007),
        rod_length=0.02,
        theta=math.pi,
        k_radial=K1,
        c_radial=C1,
        k_circumferential=K2,
        c_circumferential=C2,
        k_axial=K3,
        c_axial=C3,
    )
    values.update(overrides)
    return th.DiscTheory(**values)


# ----------------------------------------------------------------------------- Eqs. 10-16, n = 2


def test_mass_matrix_by_hand_for_two_segments():
    # Eq. 10: M_i + m_i; Eq. 11: M_i l^2 / 3 (l = 20 mm)
    expected = np.diag([0.009, 0.013, 0.005 * 4e-4 / 3, 0.007 * 4e-4 / 3])
    np.testing.assert_allclose(th.mass_matrix(two_segments()), expected, rtol=1e-14, atol=0)


def test_stiffness_and_damping_matrices_by_hand_for_two_segments():
    # Eq. 14-15: k1 + k2 theta^2 = 50e3 (1 + pi^2) = 543 480.2 N/m, k3 = 1.145916 N m/rad
    p = two_segments()
    np.testing.assert_allclose(
        th.stiffness_matrix(p), np.diag([543480.22010, 543480.22010, 1.1459156, 1.1459156]), rtol=1e-7
    )
    # Eq. 12-13: c1 + c2 theta^2 = 10 (1 + pi^2) = 108.696 N s/m, c3 = 5.729578e-4 N m s/rad
    np.testing.assert_allclose(
        th.damping_matrix(p), np.diag([108.696044, 108.696044, 5.729578e-4, 5.729578e-4]), rtol=1e-7
    )
    mass, damping, stiffness = th.disc_matrices(p)
    assert mass.shape == damping.shape == stiffness.shape == (4, 4)


def test_natural_frequencies_of_the_diagonal_system():
    p = two_segments()
    mass, damping, stiffness = th.disc_matrices(p)
    expected = sorted(math.sqrt(stiffness[i, i] / mass[i, i]) / (2 * math.pi) for i in range(4))
    np.testing.assert_allclose(th.natural_frequencies_hz(mass, stiffness), expected, rtol=1e-12)
    # rod 1 about its hinge: sqrt(1.145916 / (0.005 * 4e-4 / 3)) / 2 pi = 208.66 Hz
    assert expected[0] == pytest.approx(208.661, rel=1e-5) or expected[1] == pytest.approx(208.661, rel=1e-5)


def test_damped_frequencies_are_omega_sqrt_one_minus_zeta_squared():
    p = two_segments()
    mass, damping, stiffness = th.disc_matrices(p)
    frequencies, ratios = th.damped_modes(mass, damping, stiffness)
    expected = []
    for i in range(4):
        omega = math.sqrt(stiffness[i, i] / mass[i, i])
        zeta = damping[i, i] / (2 * math.sqrt(stiffness[i, i] * mass[i, i]))
        expected.append((omega * math.sqrt(1 - zeta**2) / (2 * math.pi), zeta))
    expected.sort()
    np.testing.assert_allclose(frequencies, [e[0] for e in expected], rtol=1e-10)
    np.testing.assert_allclose(ratios, [e[1] for e in expected], rtol=1e-10)


def test_chord_ring_is_circulant_with_the_paper_breathing_mode():
    p = th.DiscTheory.from_config(CFG)  # n = 8
    n, theta = p.n, p.theta
    s2 = math.sin(theta / 2) ** 2
    stiffness = th.stiffness_matrix(p, ring="chord")[:n, :n]
    # a ring pattern r_i = cos(j phi_i) is an eigenvector with k1 + 4 k2 sin^2(theta/2) cos^2(j theta/2)
    for j in range(n // 2 + 1):
        pattern = np.cos(j * theta * np.arange(n))
        expected = K1 + 4 * K2 * s2 * math.cos(j * theta / 2) ** 2
        np.testing.assert_allclose(stiffness @ pattern, expected * pattern, rtol=1e-12, atol=1e-6)
    # breathing (j = 0): (2 sin(theta/2))^2 in place of the paper's theta^2 (Eq. 4)
    paper = th.stiffness_matrix(p)[0, 0]
    assert paper == pytest.approx(K1 + K2 * theta**2, rel=1e-12)
    assert (K1 + 4 * K2 * s2) / paper == pytest.approx(0.98079, abs=1e-5)


def test_chord_ring_needs_three_segments():
    with pytest.raises(ValueError, match="n >= 3"):
        th.stiffness_matrix(two_segments(), ring="chord")


# ----------------------------------------------------------------------------- bead (Eq. 17 corrected)


def test_bead_profile_has_the_weld_height_and_length():
    bead = th.BeadProfile(0.002, 0.010, 0.5)
    assert bead.equivalent_radius == pytest.approx(7.25e-3, rel=1e-12)
    assert bead.depth(0.5) == pytest.approx(0.002, rel=1e-12)  # crest: h, not R_w
    assert bead.half_width == pytest.approx(0.005, rel=1e-12)  # meets the wall at +-L/2
    assert bead.depth(0.5 + 0.005) == 0.0 and bead.depth(0.5 - 0.0051) == 0.0
    # finite entry slope (L/2)/(R_w - h) = 5/5.25, where the printed Eq. 17 has an infinite one
    assert bead.slope(0.5 - 0.005 + 1e-12) == pytest.approx(5 / 5.25, rel=1e-6)
    assert th.paper_depth_eq17(7.25e-3, 7.25e-3) == pytest.approx(7.25e-3)  # printed form: as tall as R_w


def test_tip_centre_path_meets_the_wall_where_the_contact_law_says():
    bead = th.BeadProfile.from_config(CFG)
    assert bead.half_width == pytest.approx(weld_contact_half_width(CFG), rel=1e-12)
    assert bead.depth(CFG.weld.position) == pytest.approx(CFG.weld.height, rel=1e-12)


@pytest.mark.parametrize("s", np.linspace(-0.0069, 0.0069, 23))
def test_bead_slope_is_the_derivative_of_the_depth(s):
    bead = th.BeadProfile.from_config(CFG)
    x, h = CFG.weld.position + s, 1e-7
    if abs(abs(s) - bead.half_width) < 2 * h:
        pytest.skip("kink at the bead edge")
    assert bead.slope(x) == pytest.approx((bead.depth(x + h) - bead.depth(x - h)) / (2 * h), rel=1e-5, abs=1e-8)


# ----------------------------------------------------------------------------- rod angle (Eq. 26 corrected)

GEOMETRY = th.RodBeadGeometry(th.BeadProfile.from_config(CFG), CFG.disc.rod_length)
L = CFG.disc.rod_length


@pytest.mark.parametrize("s", np.linspace(GEOMETRY.s_start + 1e-7, GEOMETRY.s_release - 1e-7, 31))
def test_rod_tip_lies_on_the_bead_path(s):
    beta, slope = GEOMETRY.angle_and_slope(s)
    tip = s - L * math.sin(beta)
    assert L * (1 - math.cos(beta)) == pytest.approx(GEOMETRY.bead.depth_of_crest_offset(tip), abs=1e-10)  # 0.1 nm
    h = 1e-8
    numeric = (GEOMETRY.angle(s + h) - GEOMETRY.angle(s - h)) / (2 * h)
    assert slope == pytest.approx(numeric, rel=1e-4, abs=1e-3)


def test_rod_angle_limits():
    assert GEOMETRY.angle(GEOMETRY.s_start - 1e-6) == 0.0
    assert GEOMETRY.angle_and_slope(GEOMETRY.s_start + 1e-9)[1] == pytest.approx(1 / L, rel=1e-3)  # pivots on the edge
    assert GEOMETRY.beta_crest == pytest.approx(math.acos(1 - CFG.weld.height / L), rel=1e-12)
    assert GEOMETRY.angle(GEOMETRY.s_crest) == pytest.approx(GEOMETRY.beta_crest, rel=1e-9)
    # released where |dbeta/ds| is back at 1/l, then beta = 0
    assert GEOMETRY.angle_and_slope(GEOMETRY.s_release - 1e-9)[1] == pytest.approx(-1 / L, rel=1e-3)
    assert GEOMETRY.angle(GEOMETRY.s_release + 1e-9) == 0.0


def test_printed_eq26_for_comparison():
    rw, rod = 7.25e-3, 0.02
    assert th.paper_rod_angle_eq26(0.0, rw, rod) == 0.0
    assert th.paper_rod_angle_eq26(rw, rw, rod) == pytest.approx(math.asin(rw / rod), rel=1e-12)
    # the last point before it jumps to 0
    assert th.paper_rod_angle_eq26(2 * rw - 1e-12, rw, rod) == pytest.approx(2 * math.atan(rw / rod), rel=1e-6)


# ----------------------------------------------------------------------------- reduced axial models


def short_passage(segments_per_disc: int = 1, **replace) -> th.PassageParameters:
    """One disc of the configured PIG about to meet the bead (its rear disc far behind)."""
    p = th.PassageParameters.from_config(CFG, segments_per_disc=segments_per_disc)
    fields = {**p.__dict__, **replace}
    return th.PassageParameters(**fields)


def start_before_bead(p: th.PassageParameters, gap: float = 1e-3) -> float:
    return p.bead.position - p.bead.half_width - max(p.offsets) - gap


def radial_energy(p: th.PassageParameters, r: th.PassageResponse) -> np.ndarray:
    """T + U of Eqs. 18-19 [J]."""
    e = r.imposed + r.segment_coordinates
    return (
        0.5 * p.body_mass * r.axial_velocity**2
        + 0.5 * p.segment_mass * np.sum(r.segment_rates**2, axis=0)
        + 0.5 * p.k_radial * np.sum(e**2, axis=0)
    )


def test_radial_model_without_damping_conserves_energy():
    p = short_passage(c_radial=0.0)
    r = th.simulate_radial_passage(p, 1.5, 0.02, x0=start_before_bead(p), rtol=1e-9)
    energy = radial_energy(p, r)
    assert np.max(np.abs(energy - energy[0])) / energy[0] < 1e-6
    assert np.max(np.abs(r.axial_acceleration)) > 1.0  # the bead did act (one segment on 3.3 kg)


def test_rod_model_without_damping_conserves_energy_with_inertial_coupling():
    p = short_passage(c_axial=0.0)
    r = th.simulate_rod_passage(p, 1.5, 0.02, x0=start_before_bead(p), rtol=1e-9)
    # T = 1/2 M x'^2 + sum (1/2 J a'^2 - b cos(a) x' a'); U = 1/2 k3 sum (a - beta)^2; beta jumps at the release
    b = 0.5 * p.rod_mass * p.rod_length
    a, ad = r.segment_coordinates, r.segment_rates
    rod_terms = 0.5 * p.rod_inertia * ad**2 - b * np.cos(a) * r.axial_velocity * ad
    energy = (
        0.5 * p.body_mass * r.axial_velocity**2
        + np.sum(rod_terms, axis=0)
        + 0.5 * p.k_axial * np.sum((a - r.imposed) ** 2, axis=0)
    )
    crest = p.bead.position + GEOMETRY.s_release - max(p.offsets)
    before_release = r.axial_position < crest - 1e-6
    assert np.max(np.abs(energy[before_release] - energy[0])) / energy[0] < 1e-6
    assert np.max(r.imposed) == pytest.approx(GEOMETRY.beta_crest, rel=1e-3)


@pytest.mark.parametrize("model", ["radial", "rod"])
def test_radau_and_bdf_agree(model):
    p = short_passage()
    run = th.simulate_radial_passage if model == "radial" else th.simulate_rod_passage
    x0 = start_before_bead(p)
    t_eval = np.linspace(0.0, 0.015, 301)
    radau = run(p, 1.5, 0.015, x0=x0, method="Radau", rtol=1e-8, t_eval=t_eval)
    bdf = run(p, 1.5, 0.015, x0=x0, method="BDF", rtol=1e-8, t_eval=t_eval)
    np.testing.assert_allclose(radau.axial_velocity, bdf.axial_velocity, rtol=0, atol=1e-5)
    peak = np.max(np.abs(radau.axial_acceleration))
    np.testing.assert_allclose(radau.axial_acceleration, bdf.axial_acceleration, rtol=0, atol=5e-3 * peak)


def test_only_implicit_integrators():
    with pytest.raises(ValueError, match="implicit"):
        th.simulate_radial_passage(short_passage(), 1.5, 0.01, method="RK45")


def test_off_the_bead_the_pig_coasts():
    p = short_passage()
    r = th.simulate_radial_passage(p, 2.0, 0.01, x0=0.0)  # the bead is 0.4 m ahead
    np.testing.assert_allclose(r.axial_velocity, 2.0, rtol=0, atol=1e-12)


def test_bead_slows_the_pig():
    p = short_passage()
    loss = []
    for c in (0.0, C1, 4 * C1):
        q = short_passage(c_radial=c)
        r = th.simulate_radial_passage(q, 1.5, 0.03, x0=start_before_bead(q))
        loss.append(1.5 - r.axial_velocity[-1])
    # without damping the lost kinetic energy stays in the segment's vibration; with damping it is dissipated
    assert all(value > 0.0 for value in loss), loss
    assert p.k_radial == K1


def test_passage_frequencies():
    p = short_passage(segments_per_disc=2)
    radial = th.passage_frequencies_hz(p, "radial")
    assert radial[0] == pytest.approx(0.0, abs=1e-6)  # free axial motion
    np.testing.assert_allclose(radial[1:], math.sqrt(K1 / p.segment_mass) / (2 * math.pi), rtol=1e-12)
    rod_paper = th.passage_frequencies_hz(p, "rod", inertial_coupling=False)
    np.testing.assert_allclose(rod_paper[1:], math.sqrt(K3 / p.rod_inertia) / (2 * math.pi), rtol=1e-12)
    rod = th.passage_frequencies_hz(p, "rod")
    assert rod[-1] > rod_paper[-1] and rod[-1] / rod_paper[-1] - 1 < 0.01  # coupling: a small shift up


# ----------------------------------------------------------------------------- analytic PIG estimate


def test_analytic_pig_modes():
    modes = {m.kind: m.frequency_hz for m in th.analytic_pig_modes(CFG)}
    assert modes["rigid axial"] == modes["rigid roll"] == 0.0
    k_support = 1 / (1 / K1 + 1 / CFG.contact.stiffness)
    total = CFG.body.mass + 16 * (CFG.disc.block_mass + CFG.disc.rod_mass)
    assert modes["heave"] == pytest.approx(math.sqrt(8 * k_support / total) / (2 * math.pi), rel=1e-12)
    assert modes["rod flapping"] == pytest.approx(208.661, rel=1e-5)
    assert modes["pitch"] > modes["heave"]
