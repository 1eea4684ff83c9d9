"""A bore step (``pipe.step``) in the reference law, the compiled kernel and the configuration's rules.

References: :meth:`pig_exudyn.model.contact.ContactLaw.evaluate` (the reference law) for the compiled
kernel, to round-off; the elastic potential's finite-difference gradient for the force (a tip sphere's
penetration of each face is a distance, so the force derives from the potential); the rules of
:func:`pig_exudyn.config.checks.bore_step_problems`, each refused naming its key. No solve.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import BoreStep
from pig_exudyn.model.contact import ContactLaw, ContactPhase
from pig_exudyn.model.contact_vectorised import evaluate_tips

PARAMETERS = load_parameter_set("paper")
PAPER = resolve_config(PARAMETERS)
STEPS = {
    "narrowing": PAPER.replace(**{"pipe.step": -2e-3}),
    "widening": PAPER.replace(**{"pipe.step": 0.4e-3}),
    "narrowing/kelvin/adams": PAPER.replace(
        **{"pipe.step": -1e-3, "contact.law": "kelvin", "contact.friction": "adams"}
    ),
    "narrowing/hunt_crossley": PAPER.replace(
        **{"pipe.step": -1e-3, "contact.law": "hunt_crossley", "contact.exponent": 1.5, "contact.stiffness": 3e6}
    ),
}


def _states(cfg, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Tip centres round the circumference about the taper, near its wall, with random velocities."""
    rng = np.random.default_rng(seed)
    step = BoreStep.from_config(cfg)
    x = rng.uniform(step.start - 6e-3, step.end + 6e-3, n)
    theta = rng.uniform(0.0, 2.0 * math.pi, n)
    r = step.radius_at(x) - cfg.contact.tip_radius + rng.uniform(-2e-4, 5e-4, n)
    return np.stack([x, r * np.sin(theta), r * np.cos(theta)], axis=1), rng.normal(0.0, 1.5, (n, 3))


@pytest.mark.parametrize("name", STEPS)
def test_the_compiled_kernel_is_the_reference_law_on_a_stepped_wall(name):
    cfg = STEPS[name]
    law = ContactLaw(cfg)
    positions, velocities = _states(cfg, 1500, 11)
    compiled = evaluate_tips(law, positions, velocities)
    touched = 0
    for k in range(len(positions)):
        state = law.evaluate(*positions[k], *velocities[k])
        assert compiled.force[k] == pytest.approx(state.force, rel=1e-12, abs=1e-9)
        assert compiled.weld_normal_force[k] == pytest.approx(state.weld_normal_force, rel=1e-12, abs=1e-9)
        assert compiled.potential_energy[k] == pytest.approx(state.potential_energy, rel=1e-12, abs=1e-15)
        touched += state.weld_normal_force > 0.0
    assert touched > 100  # the states meet the taper and its corners, not only the two walls


@pytest.mark.parametrize("name", ["narrowing", "widening"])
def test_the_force_at_rest_without_friction_is_minus_the_gradient_of_the_elastic_potential(name):
    cfg = STEPS[name]
    law = ContactLaw(cfg, phase=ContactPhase(friction_scale=0.0))
    positions, _ = _states(cfg, 300, 3)
    h = 1e-9
    for p in positions:
        state = law.evaluate(*p, 0.0, 0.0, 0.0)
        if state.normal_force <= 1e-6:
            continue
        energy = [
            [law.evaluate(*(p + side * h * e), 0.0, 0.0, 0.0).potential_energy for side in (1.0, -1.0)]
            for e in np.eye(3)
        ]
        gradient = [(up - down) / (2.0 * h) for up, down in energy]  # central: exact for a quadratic potential
        assert state.force == pytest.approx([-g for g in gradient], rel=1e-5, abs=1e-5 * state.normal_force)


def test_the_taper_and_its_corners_are_the_feature_and_the_walls_beside_it_are_not():
    law = ContactLaw(STEPS["narrowing"])
    step = BoreStep.from_config(STEPS["narrowing"])
    tip = PAPER.contact.tip_radius
    before = law.evaluate(step.start - 2 * tip, 0.0, step.radius - tip + 1e-4, 0.0, 0.0, 0.0)
    after = law.evaluate(step.end + 2 * tip, 0.0, step.radius + step.step - tip + 1e-4, 0.0, 0.0, 0.0)
    on_taper = law.evaluate(
        0.5 * (step.start + step.end),
        0.0,
        float(step.radius_at(0.5 * (step.start + step.end))) - tip + 1e-4,
        0.0,
        0.0,
        0.0,
    )
    stiffness = PAPER.contact.stiffness
    assert before.normal_force == pytest.approx(stiffness * 1e-4) and before.weld_normal_force == 0.0
    assert after.normal_force == pytest.approx(stiffness * 1e-4) and after.weld_normal_force == 0.0
    assert on_taper.weld_normal_force > 0.0 and on_taper.force[0] < 0.0  # the narrowing holds the tip back


def test_a_case_without_a_step_keeps_the_hash_it_had_before_the_step_existed():
    assert not any(key.startswith("pipe.step") for key in PAPER.hashed_values())  # its values, as before
    assert PAPER.replace(**{"pipe.step_position": 0.35}).config_hash() == PAPER.config_hash()  # acts only with a step
    assert {"pipe.step", "pipe.step_position", "pipe.step_taper"} <= set(STEPS["narrowing"].hashed_values())


@pytest.mark.parametrize(
    ("overrides", "key"),
    [
        ({"pipe.step": "-1 mm", "pipe.ovality": 0.01}, "pipe.step"),
        ({"pipe.step": "-1 mm", "weld.train": [["0.3 m", "1 mm"]]}, "weld.train"),
        ({"pipe.step": "-1 mm", "pipe.step_position": "0.05 m"}, "pipe.step_position"),
        ({"pipe.step": "0.5 mm"}, "pipe.step"),
        ({"pipe.step": "-10 mm"}, "pipe.step"),
        ({"pipe.step": "-1 mm", "pipe.step_position": "0.497 m"}, "pipe.step_position"),
        ({"pipe.step": "-1 mm", "pipe.step_taper": "95 deg"}, "pipe.step_taper"),
    ],
)
def test_a_step_the_model_cannot_take_is_refused_naming_its_key(overrides, key):
    with pytest.raises(ConfigError) as refused:
        resolve_config(PARAMETERS, overrides)
    assert refused.value.key == key, str(refused.value)


def test_a_bead_past_the_step_stands_on_the_downstream_wall_in_every_contact_path():
    """A train bead of 1 mm at 0.5 m past a 1 mm narrowing at 0.3 m: its crest is at R0 - 1 mm - 1 mm, so a
    tip centre 0.1 mm inside the crest's reach, r_t from it, presses the bead by 0.1 mm, the bead alone."""
    cfg = resolve_config(PARAMETERS, {"pipe.step": "-1 mm", "weld.train": [["0.2 m", "1 mm"], ["0.5 m", "1 mm"]]})
    law, tip = ContactLaw(cfg), cfg.contact.tip_radius
    for crest, wall in ((0.2, cfg.pipe.radius), (0.5, cfg.pipe.radius - 1e-3)):
        centre = np.array([crest, 0.0, wall - 1e-3 - tip + 1e-4])
        state = law.evaluate(*centre, 0.0, 0.0, 0.0)
        compiled = evaluate_tips(law, centre[None, :], np.zeros((1, 3)))
        assert state.weld_normal_force == pytest.approx(cfg.contact.stiffness * 1e-4, rel=1e-9), crest
        assert state.normal_force == pytest.approx(state.weld_normal_force)  # off the wall: the bead alone
        assert compiled.weld_normal_force[0] == pytest.approx(state.weld_normal_force, rel=1e-12)
