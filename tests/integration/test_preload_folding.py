"""A disc whose rods fold under their preload: the failed preload says why (measured in the screening); one
past its rods' upright column limit preloads leaning back, as a passage leans them."""

from __future__ import annotations

import math

import pytest

from pig_exudyn.errors import SimulationError
from pig_exudyn.model.builder import build_pig_system
from pig_exudyn.simulate import preload
from pig_exudyn.simulate.preload import folding_hint, preloaded_system

#: morris-008 of the first screening draft: interference 1.5 mm, 30 mm rods, stiff tips -> preload failed
FOLDING = {"disc.interference": 0.0015, "disc.rod_length": 0.03, "contact.stiffness": 310723.0}


def test_the_paper_set_stands_upright(paper_config):
    assert folding_hint(paper_config) == ""  # ~15 N x 20 mm = 0.3 N*m against k3 = 1.15 N*m/rad


def test_rods_past_their_column_limit_preload_leaning_back_by_the_interference_ramp(paper_config):
    """Upright, the rods have no equilibrium (F l > k3: the hint says so) and the friction ramp fails; the
    interference ramp reaches the sliding disc's, its rods leaning back as a passage leans them."""
    config = paper_config.replace(**FOLDING)
    hint = folding_hint(config)
    assert "fold back" in hint and "disc.k_axial 1.15 N*m/rad" in hint
    with pytest.raises(SimulationError, match="failed at"):  # the first path alone fails ...
        system = build_pig_system(config)
        preload._precompress_discs(system)
        preload._solve_preload(system)
    _, steady = preloaded_system(config)  # ... the second reaches it
    lean = math.degrees(math.asin((config.disc.front_position - steady.tip_axial_position_front_m) / 0.03))
    print(f"leaning back {lean:.1f} deg, friction {steady.friction_force_n:.1f} N")
    assert 5.0 < lean < preload.FOLDED_LEAN_DEG
    assert steady.friction_force_n > 0.0 and steady.normal_force_front_n > 0.0


#: morris-008-a0 of the screening (seed 14): stiff tips, heavy long rods near fold-back (F l ~ 0.9 k3). The
#: tree's Newton cycled at 25 % friction on the shipped ramp; the redundant form's converged.
NEAR_FOLDING = {
    "contact.stiffness": 310723.25,
    "contact.damping": 300.0,
    "contact.damping_depth": 5.848e-5,
    "contact.tip_radius": 0.0026667,
    "disc.rod_length": 0.022,
    "disc.block_mass": 0.001,
    "disc.rod_mass": 0.02,
    "disc.interference": 0.0006,
    "disc.front_position": 0.06,
    "disc.rear_position": -0.099,
}


@pytest.mark.slow
def test_a_stage_that_cycles_is_halved_and_both_forms_reach_the_same_equilibrium(paper_config):
    minimal = paper_config.replace(**NEAR_FOLDING, **{"model.coordinates": "minimal"})
    redundant = paper_config.replace(**NEAR_FOLDING, **{"model.coordinates": "redundant"})
    _, tree = preloaded_system(minimal)
    _, joints = preloaded_system(redundant)
    # the same mechanism in other coordinates: the steady friction agrees to the static tolerance (1e-8)
    assert tree.friction_force_n == pytest.approx(joints.friction_force_n, rel=1e-7)
    assert tree.normal_force_front_n == pytest.approx(joints.normal_force_front_n, rel=1e-6)


@pytest.mark.slow
def test_an_equilibrium_with_the_rods_folded_forward_is_refused(paper_config):
    # 9 mm interference on 20 mm rods against a 1e9 N/m lip: the halved friction stages reach an equilibrium
    # whose rods lean ~19 degrees forward, against their own friction - no steady sliding disc
    config = paper_config.replace(**{"contact.stiffness": 1e9, "disc.interference": 0.009})
    with pytest.raises(SimulationError) as info:
        preloaded_system(config)
    message = str(info.value)
    assert "the rods fold" in message and "forward" in message and "\n" not in message
