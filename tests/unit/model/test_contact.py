"""The tip contact law: sphere-line geometry of the weld bead (paper Eq. 17), wall penalty, friction."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.model.contact import ContactLaw, weld_contact_half_width

CFG = resolve_config(load_parameter_set("paper"))
LAW = ContactLaw(CFG)
R = CFG.pipe.radius  # 75 mm (Table 1: 150 mm bore)
RT = CFG.contact.tip_radius  # 3 mm
XW = CFG.weld.position


def at(x, rho, v=(0.0, 0.0, 0.0)):
    """Evaluate the law for a tip at axial x and radius rho on the top (+z) of the pipe."""
    return LAW.evaluate(x, 0.0, rho, *v)


def test_bead_radius_is_the_arc_through_height_and_length():
    # Eq. 17's equivalent radius for a 2 mm x 10 mm bead: (L^2/4 + h^2) / (2h) = 7.25 mm
    assert CFG.weld.equivalent_radius == pytest.approx(7.25e-3, rel=1e-12)


def test_bead_crest_stands_h_proud_of_the_wall():
    # a tip over the crest touches when its surface reaches R - h
    free = at(XW, R - CFG.weld.height - RT - 1e-6)
    touching = at(XW, R - CFG.weld.height - RT + 1e-6)
    assert free.normal_force == 0.0
    assert touching.weld_normal_force == pytest.approx(CFG.contact.stiffness * 1e-6, rel=1e-6)


def test_bead_meets_the_wall_over_its_length():
    # the arc's circle crosses the wall radius at x_w +- L/2: a point there is on both surfaces
    circle_rho = R + CFG.weld.equivalent_radius - CFG.weld.height
    dist = math.hypot(CFG.weld.length / 2, circle_rho - R)
    assert dist == pytest.approx(CFG.weld.equivalent_radius, rel=1e-12)


def test_wall_penalty_pushes_inward_with_k_times_penetration():
    state = at(XW - 0.05, R - RT + 2e-4)
    assert state.weld_normal_force == 0.0
    assert state.force[2] == pytest.approx(-CFG.contact.stiffness * 2e-4, rel=1e-9)
    assert state.potential_energy == pytest.approx(0.5 * CFG.contact.stiffness * 4e-8, rel=1e-9)


def test_bead_slope_gives_a_backward_push_before_the_crest_and_forward_after():
    depth = R - RT - 1e-3  # tip centre 1 mm inside the wall line, so only the bead is touched
    before, after = at(XW - 3e-3, depth), at(XW + 3e-3, depth)
    assert before.weld_normal_force > 0 and after.weld_normal_force > 0
    assert before.force[0] < 0 < after.force[0]
    assert before.force[0] == pytest.approx(-after.force[0], rel=1e-9)  # symmetric bead


def test_contact_window_half_width_matches_first_touch():
    half = weld_contact_half_width(CFG)
    rho = R - RT  # sliding on the wall
    assert at(XW - half - 1e-6, rho - 1e-9).weld_normal_force == 0.0
    assert at(XW - half + 1e-5, rho - 1e-9).weld_normal_force > 0.0


def test_friction_opposes_sliding_with_the_dynamic_coefficient():
    state = at(XW - 0.05, R - RT + 1e-4, v=(1.5, 0.0, 0.0))
    normal = CFG.contact.stiffness * 1e-4
    # far above the Stribeck velocity the coefficient is mu_d (Sec. 4.1: 0.25)
    assert state.force[0] == pytest.approx(-CFG.contact.mu_dynamic * normal, rel=1e-6)


def test_friction_near_rest_reaches_the_static_coefficient():
    v = 10 * CFG.contact.regularization_velocity  # tanh ~ 1, still well below the Stribeck velocity
    state = at(XW - 0.05, R - RT + 1e-4, v=(v, 0.0, 0.0))
    mu = -state.force[0] / (CFG.contact.stiffness * 1e-4)
    assert CFG.contact.mu_dynamic < mu <= CFG.contact.mu_static


@settings(max_examples=300, deadline=None)
@given(
    x=st.floats(-0.012, 0.012),
    drho=st.floats(-4e-3, 1e-3),
    angle=st.floats(0, 2 * math.pi),
    v=st.tuples(*[st.floats(-3.0, 3.0)] * 3),
)
def test_contact_never_pulls_and_never_creates_energy(x, drho, angle, v):
    rho = R - RT + drho
    y, z = rho * math.sin(angle), rho * math.cos(angle)
    state = LAW.evaluate(XW + x, y, z, *v)
    assert state.normal_force >= 0.0
    assert state.dissipation_power >= -1e-12
    assert state.potential_energy >= 0.0


def test_exudyn_user_function_returns_minus_the_force_on_the_tip():
    # ObjectConnectorCartesianSpringDamper applies -f to marker 1 (verified on Exudyn 1.13.6)
    p, v = [XW - 0.05, 0.0, R - RT + 1e-4], [1.5, 0.0, 0.0]
    f = LAW.exudyn_force(None, 0.0, 0, p, v, None, None, None)
    assert np.allclose(f, [-c for c in LAW.evaluate(*p, *v).force])
