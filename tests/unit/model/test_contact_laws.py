"""The contact-law family of `pig_exudyn.model.contact`: normal laws, friction laws, energy terms, preload share."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.specs import CONTACT_LAWS
from pig_exudyn.config.specs import FRICTION_LAWS as FRICTION_NAMES
from pig_exudyn.errors import ConfigError
from pig_exudyn.model.contact import (
    FRICTION_COEFFICIENTS,
    NORMAL_FORCES,
    ContactLaw,
    elastic_force,
    elastic_potential,
    friction_coefficient,
    impact_damping,
    normal_dissipation_power,
    normal_force,
    step,
    support_compression,
)

PAPER = resolve_config(load_parameter_set("paper"))
ADAMS = resolve_config(load_parameter_set("adams_defaults"))
APPROACH_SPEED = 3.5  # [m/s] the paper's highest motion velocity (Sec. 4.2), as a penetration rate

#: (law, contact parameters): each law at the paper set, and IMPACT at the ADAMS View defaults
CASES = {
    "kelvin": PAPER.contact,
    "hunt_crossley": PAPER.replace(**{"contact.law": "hunt_crossley"}).contact,
    "impact": PAPER.replace(**{"contact.law": "impact"}).contact,
    "impact_adams": ADAMS.contact,
    "hunt_crossley_e2.2": ADAMS.replace(**{"contact.law": "hunt_crossley"}).contact,
}
SMOOTH = [name for name in CASES if not name.startswith("kelvin")]


def test_registries_hold_the_laws_the_config_offers():
    assert tuple(NORMAL_FORCES) == CONTACT_LAWS
    assert tuple(FRICTION_COEFFICIENTS) == FRICTION_NAMES


@pytest.mark.parametrize(
    ("call", "key", "names"),
    [
        (lambda: normal_force("penalty", 1e-4, 0.0, PAPER.contact), "contact.law", CONTACT_LAWS),
        (lambda: friction_coefficient("coulomb", 1.0, PAPER.contact), "contact.friction", FRICTION_NAMES),
    ],
)
def test_unknown_law_is_rejected_with_the_valid_names(call, key, names):
    with pytest.raises(ConfigError) as info:
        call()
    assert info.value.key == key
    assert all(name in str(info.value) for name in names)


# ----------------------------------------------------------------- touch-down


@pytest.mark.parametrize("name", SMOOTH)
def test_smooth_laws_are_continuous_at_touch_down(name):
    p = CASES[name]
    before = normal_force(p.law, -1e-12, APPROACH_SPEED, p)
    after = [normal_force(p.law, d, APPROACH_SPEED, p) for d in (1e-6, 1e-9, 1e-12)]
    assert before == 0.0
    assert after[0] > after[1] > after[2] >= 0.0  # F(0+) -> F(0-) = 0
    assert after[2] < 1e-4  # [N], against ~20 N of preload per tip


def test_kelvin_jumps_by_its_damping_force_at_touch_down():
    # the documented reason for the other laws: c d_dot acts at full strength from d = 0
    p = CASES["kelvin"]
    jump = normal_force("kelvin", 1e-12, APPROACH_SPEED, p) - normal_force("kelvin", -1e-12, APPROACH_SPEED, p)
    assert jump == pytest.approx(p.damping * APPROACH_SPEED, rel=1e-6)  # 30 N s/m x 3.5 m/s = 105 N


@pytest.mark.parametrize("name", SMOOTH)
def test_touch_down_through_the_tip_law(name):
    # a tip on top of the pipe (far from the weld) moving outward at 3.5 m/s just touching the wall
    law = ContactLaw(PAPER.replace(**{f"contact.{k}": v for k, v in vars(CASES[name]).items()}))
    rho = PAPER.pipe.radius - PAPER.contact.tip_radius
    state = law.evaluate(PAPER.weld.position - 0.05, 0.0, rho + 1e-12, 0.0, 0.0, APPROACH_SPEED)
    assert state.normal_force < 1e-4


# ----------------------------------------------------------------- never pulling, energy

D_GRID = np.concatenate([-np.logspace(-8, -3, 12), [0.0], np.logspace(-9, -3, 25)])  # [m]
RATE_GRID = np.concatenate([-np.logspace(-4, 1, 15), [0.0], np.logspace(-4, 1, 15)])  # [m/s]


@pytest.mark.parametrize("name", CASES)
def test_normal_force_never_pulls_and_vanishes_off_contact(name):
    p = CASES[name]
    d, rate = np.meshgrid(D_GRID, RATE_GRID)
    force = normal_force(p.law, d, rate, p)
    assert np.all(force >= 0.0)
    assert np.all(force[d <= 0.0] == 0.0)


@pytest.mark.parametrize("name", CASES)
def test_array_and_float_evaluations_agree(name):
    # the laws take floats (Exudyn user function) and arrays (post-processing, all tips at once)
    p = CASES[name]
    d, rate = np.meshgrid(D_GRID, RATE_GRID)
    force = normal_force(p.law, d, rate, p)
    floats = np.array(
        [[normal_force(p.law, float(a), float(b), p) for a, b in zip(row_d, row_r)] for row_d, row_r in zip(d, rate)]
    )
    # one formula; numpy's pow and exp may differ from libm's in the last bit
    np.testing.assert_allclose(force, floats, rtol=1e-14, atol=0.0)
    slip = np.linspace(0.0, 3.0, 301)
    for kind in FRICTION_COEFFICIENTS:
        mu = friction_coefficient(kind, slip, p)
        np.testing.assert_allclose(mu, [friction_coefficient(kind, float(v), p) for v in slip], rtol=1e-14, atol=0.0)


@pytest.mark.parametrize("name", CASES)
def test_potential_is_the_integral_of_the_elastic_force(name):
    p = CASES[name]
    for d in np.logspace(-7, -3.3, 9):
        h = 1e-6 * d
        derivative = (elastic_potential(d + h, p) - elastic_potential(d - h, p)) / (2 * h)
        assert derivative == pytest.approx(elastic_force(d, p), rel=1e-7)
    assert elastic_potential(0.0, p) == 0.0 and elastic_potential(-1e-4, p) == 0.0


@pytest.mark.parametrize("name", CASES)
def test_normal_force_at_rest_is_the_elastic_force(name):
    p = CASES[name]
    d = np.logspace(-8, -3, 11)
    assert np.allclose(normal_force(p.law, d, 0.0, p), p.stiffness * d**p.exponent, rtol=1e-14, atol=0.0)


@pytest.mark.parametrize("name", CASES)
def test_normal_dissipation_is_never_negative(name):
    p = CASES[name]
    d, rate = np.meshgrid(D_GRID, RATE_GRID)
    assert np.all(normal_dissipation_power(p.law, d, rate, p) >= 0.0)


def test_impact_damping_is_the_adams_step():
    # ADAMS IMPACT: c(d) = STEP(d; 0, 0, d_max, c_max), cubic, c_max from d_max on (EXUDYN_NOTES)
    p = ADAMS.contact
    c_max, d_max = p.damping, p.damping_depth
    assert impact_damping(0.0, p) == 0.0
    assert impact_damping(0.5 * d_max, p) == pytest.approx(0.5 * c_max, rel=1e-12)
    assert impact_damping(0.25 * d_max, p) == pytest.approx(c_max * 0.25**2 * 2.5, rel=1e-12)
    assert impact_damping(d_max, p) == pytest.approx(c_max, rel=1e-12)
    assert impact_damping(3 * d_max, p) == pytest.approx(c_max, rel=1e-12)
    assert step(-1.0, 0.0, 2.0, 1.0, 5.0) == 2.0


# ----------------------------------------------------------------- friction


def test_adams_friction_is_exudyn_regularized_friction():
    physics = pytest.importorskip("exudyn.physics")
    p = ADAMS.contact
    v_st, v_tr = p.stiction_velocity, p.friction_transition_velocity
    slip = np.unique(np.concatenate([np.linspace(0.0, 3.0, 3001), [v_st, v_tr, 0.5 * v_st, 1e-9]]))
    ours = friction_coefficient("adams", slip, p)
    theirs = [physics.RegularizedFriction(v, p.mu_dynamic, p.mu_static - p.mu_dynamic, v_st, v_tr) for v in slip]
    assert np.allclose(ours, theirs, rtol=1e-12, atol=1e-15)
    assert friction_coefficient("adams", v_st, p) == pytest.approx(p.mu_static, rel=1e-12)  # ADAMS: mu_s at v_st
    assert friction_coefficient("adams", v_tr, p) == pytest.approx(p.mu_dynamic, rel=1e-12)  # mu_d from v_tr on


def test_stribeck_friction_is_the_regularised_stribeck_curve():
    p = PAPER.contact
    for v in (1e-4, 1e-3, 0.01, 0.1, 1.5):
        expected = (
            p.mu_dynamic + (p.mu_static - p.mu_dynamic) * math.exp(-((v / p.stribeck_velocity) ** 2))
        ) * math.tanh(v / p.regularization_velocity)
        assert friction_coefficient("stribeck", v, p) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("kind", FRICTION_COEFFICIENTS)
def test_friction_vanishes_at_rest_and_is_never_negative(kind):
    p = ADAMS.contact
    slip = np.linspace(0.0, 5.0, 5001)
    mu = friction_coefficient(kind, slip, p)
    assert mu[0] == 0.0
    assert np.all(mu >= 0.0) and np.all(mu <= p.mu_static + 1e-15)


# ----------------------------------------------------------------- one tip: energy terms from the force


def tip_law(name: str) -> ContactLaw:
    return ContactLaw(PAPER.replace(**{f"contact.{k}": v for k, v in vars(CASES[name]).items()}))


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize(("dx", "drho"), [(-0.05, 2e-5), (-3e-3, -1e-3), (2.5e-3, -1.2e-3), (-4.2e-3, 1e-5)])
def test_tip_force_is_minus_the_gradient_of_the_potential(name, dx, drho):
    # at rest there is no damping or friction: F = -grad V, wall and bead alike
    law = tip_law(name)
    x, z = PAPER.weld.position + dx, PAPER.pipe.radius - PAPER.contact.tip_radius + drho
    angle = 0.3
    point = np.array([x, z * math.sin(angle), z * math.cos(angle)])
    force = np.array(law.evaluate(*point, 0.0, 0.0, 0.0).force)
    assert np.linalg.norm(force) > 0.0
    gradient = np.zeros(3)
    for i in range(3):
        h = np.zeros(3)
        h[i] = 1e-9
        gradient[i] = (
            law.evaluate(*(point + h), 0, 0, 0).potential_energy - law.evaluate(*(point - h), 0, 0, 0).potential_energy
        ) / 2e-9
    assert np.allclose(-gradient, force, rtol=1e-5, atol=1e-6 * np.linalg.norm(force))


@pytest.mark.parametrize("name", CASES)
def test_tip_dissipation_is_normal_plus_friction_power(name):
    law = tip_law(name)
    p = CASES[name]
    rho = PAPER.pipe.radius - PAPER.contact.tip_radius
    d, rate, axial = 5e-5, 0.7, 1.3  # [m], [m/s] outward (penetrating), [m/s] sliding
    state = law.evaluate(PAPER.weld.position - 0.05, 0.0, rho + d, axial, 0.0, rate)
    fn = normal_force(p.law, d, rate, p)
    assert state.normal_force == pytest.approx(fn, rel=1e-12)
    friction_power = friction_coefficient(p.friction, axial, p) * fn * axial
    assert state.dissipation_power == pytest.approx(
        normal_dissipation_power(p.law, d, rate, p) + friction_power, rel=1e-9
    )
    assert state.potential_energy == pytest.approx(elastic_potential(d, p), rel=1e-12)


# ----------------------------------------------------------------- preload share


@pytest.mark.parametrize("name", CASES)
def test_support_compression_balances_the_contact(name):
    p, k_support, interference = CASES[name], 79289.3, 5e-4  # a disc segment's k1 + 4 k2 sin^2(pi/8) [N/m]
    s = support_compression(interference, k_support, p)
    assert 0.0 < s < interference
    assert k_support * s == pytest.approx(elastic_force(interference - s, p), rel=1e-10)


def test_support_compression_linear_is_the_series_spring_share():
    p = PAPER.contact
    assert support_compression(5e-4, 8e4, p) == 5e-4 * p.stiffness / (p.stiffness + 8e4)
    assert support_compression(0.0, 8e4, p) == 0.0
