"""The minimal-coordinate model (``model.coordinates: minimal``): its coordinates, its kinematics, its forces.

References: the paper's 38 degrees of freedom for 2 x 8 segments (Sec. 2); Exudyn's own kinematic-tree
kinematics (``MarkerKinematicTreeRigid``) for the compiled kinematics; the redundant model
(:mod:`pig_exudyn.model.builder`) for the preloaded steady state, the same physics in other coordinates.
"""

from __future__ import annotations

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pig_exudyn.errors import ConfigError
from pig_exudyn.model.builder import build_pig_system
from pig_exudyn.model.tree import body_poses
from pig_exudyn.simulate.preload import preloaded_system


@pytest.fixture(scope="module")
def minimal(paper_config):
    return paper_config.replace(**{"model.coordinates": "minimal", "weld.height": 0.002})


def random_state(size: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.normal(scale=0.05, size=size), rng.normal(scale=1.0, size=size)


def test_the_tree_carries_the_papers_38_coordinates_and_no_constraint(minimal):
    system = build_pig_system(minimal)
    data = system.mbs.systemData
    assert data.ODE2Size() == 6 + 2 * 2 * minimal.disc.segments == 38  # paper Sec. 2: 38 degrees of freedom
    assert data.AEsize() == 2  # only the preload's axial and roll pins (inactive in the dynamic solve)
    assert len(system.segments) == 16 and system.tree is not None


def test_the_compiled_kinematics_equal_exudyns_tree_kinematics(minimal):
    """Tip positions and velocities of every rod at random states, against Exudyn's markers on the links."""
    system = build_pig_system(minimal)
    mbs, geometry = system.mbs, system.tree.geometry
    markers = [
        mbs.AddMarker(
            eii.MarkerKinematicTreeRigid(
                objectNumber=system.tree.tree, linkNumber=s.rod, localPosition=list(geometry.tip)
            )
        )
        for s in system.segments
    ]
    mbs.Assemble()
    for seed in range(3):
        q, q_t = random_state(38, seed)
        mbs.systemData.SetODE2Coordinates(list(q))
        mbs.systemData.SetODE2Coordinates_t(list(q_t))
        positions, velocities = geometry.points(q, q_t, geometry.tip)
        exudyn_p = np.array([mbs.GetMarkerOutput(m, exu.OutputVariableType.Position) for m in markers])
        exudyn_v = np.array([mbs.GetMarkerOutput(m, exu.OutputVariableType.Velocity) for m in markers])
        np.testing.assert_allclose(positions[:, 0], exudyn_p, atol=1e-14)
        np.testing.assert_allclose(velocities[:, 0], exudyn_v, atol=1e-13)


def test_the_generalised_forces_are_the_virtual_work_of_the_tip_and_ring_forces(minimal):
    """Q . dq equals the work of the forces on a small displacement, for a random state (the J^T f mapping)."""
    system = build_pig_system(minimal)
    element = system.tree.element
    q, q_t = random_state(38, 7)
    q = q * 0.01
    q_t = np.zeros(38)  # static: no damping, no friction
    q[6::2] -= 0.004  # every block pressed in: the tips on the wall
    forces = element.generalised_forces(q, q_t)
    assert np.any(forces != 0.0)
    jacobian = -element.jacobian(q, q_t, 1.0, 0.0)  # dQ/dq
    dq = np.random.default_rng(3).normal(scale=1e-8, size=38)
    predicted = jacobian @ dq
    actual = element.generalised_forces(q + dq, q_t) - forces
    np.testing.assert_allclose(actual, predicted, rtol=1e-3, atol=1e-6 * np.abs(forces).max())


def test_the_preloaded_steady_state_equals_the_redundant_models(paper_config, minimal):
    """Same physics, other coordinates: steady drag to 1e-6, normal forces and tip lines alike."""
    _, redundant = preloaded_system(paper_config.replace(**{"weld.height": 0.002}))
    _, tree = preloaded_system(minimal)
    assert tree.friction_force_n == pytest.approx(redundant.friction_force_n, rel=1e-6)
    assert tree.normal_force_front_n == pytest.approx(redundant.normal_force_front_n, rel=1e-6)
    assert tree.normal_force_rear_n == pytest.approx(redundant.normal_force_rear_n, rel=1e-6)
    assert tree.tip_axial_position_front_m == pytest.approx(redundant.tip_axial_position_front_m, abs=1e-9)
    assert tree.tip_axial_position_rear_m == pytest.approx(redundant.tip_axial_position_rear_m, abs=1e-9)


def test_the_drawn_bodies_sit_where_the_tree_puts_them(minimal):
    """The bodies standing for the tree in a viewer: their tips where the tree's kinematics put them."""
    tree_system = build_pig_system(minimal)
    geometry = tree_system.tree.geometry
    q, _ = random_state(38, 11)
    body, blocks, rods = body_poses(geometry, q[None, :])
    tips, _ = geometry.points(q, np.zeros(38), geometry.tip)
    centres, _ = geometry.points(q, np.zeros(38), geometry.centre)
    from scipy.spatial.transform import Rotation

    for k in range(len(tree_system.segments)):
        rotation = Rotation.from_euler("XYZ", rods[k, 0, 3:]).as_matrix()
        np.testing.assert_allclose(rods[k, 0, :3] + rotation @ [0.0, 0.5 * minimal.disc.rod_length, 0.0], tips[k, 0])
        np.testing.assert_allclose(rods[k, 0, :3], centres[k, 0])
    np.testing.assert_allclose(body[0, :3], geometry.body_reference[:3] + q[:3])


def test_an_ancf_ring_disc_is_refused_in_minimal_coordinates(paper_config):
    with pytest.raises(ConfigError, match="ANCF ring disc has nodes, not joints"):
        paper_config.replace(**{"model.coordinates": "minimal", "disc.model": "ancf_ring"})


def test_the_per_tip_reference_law_is_refused_in_minimal_coordinates_and_not_ignored(paper_config):
    # the tree evaluates every tip in its kernel: per_tip would have been silently ignored
    with pytest.raises(ConfigError, match="per_tip .* redundant form only"):
        paper_config.replace(**{"model.coordinates": "minimal", "contact.evaluation": "per_tip"})
    redundant = paper_config.replace(**{"model.coordinates": "redundant", "contact.evaluation": "per_tip"})
    assert redundant.contact.evaluation == "per_tip"


def test_the_redundant_form_keeps_the_hash_it_had_and_the_minimal_default_has_its_own(paper_config):
    """A key added with its old behaviour (redundant) as neutral value: a redundant case keeps the hash of the
    results run before the key existed; the minimal default (paper.yaml) is hashed."""
    assert paper_config.model.coordinates == "minimal"  # the shipped default
    assert paper_config.hashed_values()["model.coordinates"] == "minimal"
    redundant = paper_config.replace(**{"model.coordinates": "redundant"})
    assert "model.coordinates" not in redundant.hashed_values()
    assert paper_config.config_hash() != redundant.config_hash()


def test_the_body_motion_formed_from_the_node_samples_equals_exudyns_link_sensors(minimal):
    """Acceleration, angular acceleration and front-mark acceleration over a short solve, against
    Exudyn's own ``SensorKinematicTree`` outputs of the body link (what the redundant body sensors give)."""
    from pig_exudyn.model.sensors import read_sensor
    from pig_exudyn.model.tree import BODY_LINK, body_motion
    from pig_exudyn.simulate.preload import find_steady_state
    from pig_exudyn.simulate.schedule import fixed_segments
    from pig_exudyn.simulate.solver import SteppedSolve, dynamic_settings

    cfg = minimal.replace(**{"solver.end_time": 0.01, "solver.schedule": "fixed"})
    system = build_pig_system(cfg)
    mbs = system.mbs
    front = [cfg.body.front_mark - cfg.body.com_offset, 0.0, 0.0]
    ov = exu.OutputVariableType
    wanted = {"a": (ov.Acceleration, [0.0, 0.0, 0.0]), "alpha": (ov.AngularAcceleration, [0.0, 0.0, 0.0])}
    wanted["front"] = (ov.Acceleration, front)
    exudyn_sensors = {
        k: mbs.AddSensor(
            eii.SensorKinematicTree(
                objectNumber=system.tree.tree,
                linkNumber=BODY_LINK,
                localPosition=local,
                outputVariableType=variable,
                storeInternal=True,
                writeToFile=False,
            )
        )
        for k, (variable, local) in wanted.items()
    }
    mbs.Assemble()
    steady = find_steady_state(system)
    system.drive_law.install(steady.friction_force_n, steady.pulse_windows_s)
    driver = SteppedSolve(mbs, cfg, dynamic_settings(cfg))
    for segment in fixed_segments(cfg.solver.end_time, cfg.solver.step):
        driver.advance(segment)
    driver.finish()
    q, q_t, q_tt = (read_sensor(mbs, system.sensors[k])[:, 1:] for k in ("coordinates", "velocities", "accelerations"))
    motion = body_motion(system.tree.geometry, q, q_t, q_tt, front)
    formed = {"a": motion.acceleration, "alpha": motion.angular_acceleration, "front": motion.point_acceleration}
    for k, sensor in exudyn_sensors.items():
        reference = read_sensor(mbs, sensor)[:, 1:]
        assert np.abs(reference).max() > 0.0
        np.testing.assert_allclose(formed[k], reference, atol=1e-9 * np.abs(reference).max() + 1e-12)


def test_the_energy_balance_closes_as_tightly_as_the_redundant_models(paper_config):
    """kinetic + potential + dissipated - drive work stays constant through a weld passage (3.5 m/s, front
    disc), the tree's terms formed from its coordinates as tightly as the redundant model's from its sensors."""
    from pig_exudyn.simulate.run import run_case

    short = {"drive.velocity": 3.5, "solver.end_time": 0.14, "weld.height": 0.002}
    residual = {}
    for coordinates in ("redundant", "minimal"):
        s = run_case(paper_config.replace(**short, **{"model.coordinates": coordinates})).series
        assert s["weld_force_front_disc_n"].max() > 0.0  # the front disc met the bead
        balance = s["kinetic_energy_j"] + s["potential_energy_j"] + s["dissipated_energy_j"] - s["drive_work_j"]
        residual[coordinates] = float(np.max(np.abs(balance - balance[0])))
    assert residual["minimal"] <= 1.1 * residual["redundant"] + 1e-6
    assert residual["minimal"] < 0.01  # [J] of ~10 J of kinetic energy
