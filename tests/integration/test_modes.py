"""Modal analysis in Exudyn: reduced systems against the theory, the full model's modes, the CLI.

Part 1 builds the paper's reduced systems from Exudyn bodies, joints and Kelvin elements (the
package's own helpers) and compares them with :mod:`pig_exudyn.analysis.theory`:

* one sealing disc on a fixed hub (Eqs. 10-16): eigenfrequencies;
* one disc of the PIG passing the bead with the body constrained to axial motion, radial springs
  only (Eqs. 17-25) or rods only (Eqs. 26-34): eigenfrequencies and the time response.

Part 2 checks the full model's linearisation and classification on cases with known modes.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest
from exudyn.rigidBodyUtilities import RigidBodyInertia

from pig_exudyn.analysis import theory as th
from pig_exudyn.analysis.modal import ModeSelector, classify_mode, load_table2, match_table2, nodal_diameter
from pig_exudyn.cli.modes import MODES_COMMANDS, add_modes_commands
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.errors import ConfigError
from pig_exudyn.model.builder import add_hinged_kelvin, add_sliding_kelvin, radial_axis, segment_frame
from pig_exudyn.report.text_reports import modes_markdown
from pig_exudyn.simulate.linearise import equilibrium_system, linearise
from pig_exudyn.workflows.modes import compute_modes

CFG = resolve_config(load_parameter_set("paper"))
#: the bodies-and-joints form, whose loaded joints have the geometric stiffness these tests check
REDUNDANT = CFG.replace(**{"model.coordinates": "redundant"})
D = CFG.disc
OV = exu.OutputVariableType


def new_system():
    sc = exu.SystemContainer()
    return sc, sc.AddSystem()


def rod_inertia(mass: float, length: float) -> RigidBodyInertia:
    transverse = mass * length**2 / 12
    return RigidBodyInertia(mass=mass, inertiaTensor=np.diag([transverse, mass * 1e-6, transverse]))


def point_inertia(mass: float) -> RigidBodyInertia:
    j = mass * 1e-6
    return RigidBodyInertia(mass=mass, inertiaTensor=np.diag([j, j, j]))


def exudyn_frequencies(mbs) -> np.ndarray:
    values, _ = mbs.ComputeODE2Eigenvalues(convert2Frequencies=True, useAbsoluteValues=True)
    return np.sort(np.asarray(values))


# ============================================================================ one disc: Eqs. 10-16


def build_disc_on_fixed_hub(n: int):
    """n blocks on radial prismatic joints (k1, c1) of the ground, rods hinged on them (k3, c3),
    ring springs (k2, c2)."""
    sc, mbs = new_system()
    ground = mbs.CreateGround()
    rho = CFG.hinge_radius
    rods = []
    for i in range(n):
        angle = 2 * math.pi * i / n
        e_r, frame = radial_axis(angle), segment_frame(angle)
        hinge = rho * e_r
        block = mbs.CreateRigidBody(
            referencePosition=hinge,
            referenceRotationMatrix=frame,
            inertia=point_inertia(D.block_mass),
            gravity=[0, 0, 0],
            nodeType=exu.NodeType.RotationRxyz,
        )
        rod = mbs.CreateRigidBody(
            referencePosition=hinge + 0.5 * D.rod_length * e_r,
            referenceRotationMatrix=frame,
            inertia=rod_inertia(D.rod_mass, D.rod_length),
            gravity=[0, 0, 0],
            nodeType=exu.NodeType.RotationRxyz,
        )
        add_sliding_kelvin(mbs, ground, block, hinge, e_r, D.k_radial, D.c_radial)
        add_hinged_kelvin(mbs, block, rod, hinge, frame[:, 2], D.k_axial, D.c_axial)
        rods.append(rod)
    for i in range(n):
        mbs.CreateSpringDamper(
            itemNumbers=[rods[i], rods[(i + 1) % n]],
            stiffness=D.k_circumferential,
            damping=D.c_circumferential,
            show=False,
        )
    mbs.Assemble()
    return sc, mbs


def test_one_disc_in_exudyn_has_the_frequencies_of_eqs_10_to_16():
    sc, mbs = build_disc_on_fixed_hub(D.segments)
    exudyn_hz = exudyn_frequencies(mbs)
    p = th.DiscTheory.from_config(CFG)
    mass, _, chord = th.disc_matrices(p, ring="chord")
    # the exact linear ring (chord of Eq. 1-2) is what the multibody disc is: agreement to 1e-6
    np.testing.assert_allclose(exudyn_hz, th.natural_frequencies_hz(mass, chord), rtol=1e-6)
    # the paper's diagonal Eq. 14: the rod modes exactly, the breathing mode (highest) within 1 %
    paper = th.natural_frequencies_hz(*th.disc_matrices(p)[::2])
    np.testing.assert_allclose(exudyn_hz[: D.segments], paper[: D.segments], rtol=1e-6)
    assert exudyn_hz[-1] == pytest.approx(paper[-1], rel=0.01)


def test_one_disc_damped_frequencies_match_the_theory():
    sc, mbs = build_disc_on_fixed_hub(D.segments)
    values, _ = mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=True, useAbsoluteValues=False)
    values = np.asarray(values)
    values = values[values.imag > 1e-6]
    exudyn_hz = np.sort(values.imag / (2 * math.pi))
    p = th.DiscTheory.from_config(CFG)
    theory_hz, _ = th.damped_modes(*th.disc_matrices(p, ring="chord"))
    np.testing.assert_allclose(exudyn_hz, theory_hz, rtol=1e-5)


# ============================================================================ one disc passing the bead

V0, END = 1.5, 0.02  # m/s, s: 1 mm before the bead to well past it


def passage_parameters() -> th.PassageParameters:
    """The paper's 2-D cut: one disc, a top and a bottom segment, on the configured PIG's masses."""
    total = CFG.body.mass + 2 * (D.block_mass + D.rod_mass)
    return th.PassageParameters(
        total,
        D.block_mass + D.rod_mass,
        D.rod_mass,
        D.rod_length,
        D.k_radial,
        D.c_radial,
        D.k_axial,
        D.c_axial,
        (D.front_position, D.front_position),
        th.BeadProfile.from_config(CFG),
    )


def build_passage(model: str, p: th.PassageParameters, x0: float):
    """Body on an axial prismatic joint; two segments (top, bottom) whose Kelvin element sees the bead.

    ``radial``: blocks (segment mass) on radial prismatic joints with the radial Kelvin element;
    ``rod``: rods hinged on the body with the rotational one. Each element's user function adds the
    bead's excitation Delta(x) or beta(x) of the theory; the bead's axial reaction on the body is a
    coordinate load. The Exudyn bodies carry the inertia (and the body/rod velocity coupling).
    """
    sc, mbs = new_system()
    ground = mbs.CreateGround()
    moving = p.segment_mass if model == "radial" else p.rod_mass
    body_mass = p.body_mass - len(p.offsets) * moving
    body = mbs.CreateRigidBody(
        referencePosition=[x0, 0, 0],
        initialVelocity=[V0, 0, 0],
        gravity=[0, 0, 0],
        inertia=RigidBodyInertia(mass=body_mass, inertiaTensor=np.diag([0.004, 0.01, 0.01])),
        nodeType=exu.NodeType.RotationRxyz,
        returnDict=True,
    )
    body_id, body_node = body["bodyNumber"], body["nodeNumber"]
    mbs.CreatePrismaticJoint(
        itemNumbers=[ground, body_id], position=[x0, 0, 0], axis=[1, 0, 0], useGlobalFrame=True, show=False
    )
    geometry = th.RodBeadGeometry(p.bead, p.rod_length)
    elements = []

    def body_state(mbs_):
        return mbs_.GetNodeOutput(body_node, OV.Position)[0], mbs_.GetNodeOutput(body_node, OV.Velocity)[0]

    for offset, angle in zip(p.offsets, (0.0, math.pi)):
        e_r, frame = radial_axis(angle), segment_frame(angle)
        hinge = np.array([x0 + offset, 0, 0]) + CFG.hinge_radius * e_r
        if model == "radial":
            block = mbs.CreateRigidBody(
                referencePosition=hinge,
                referenceRotationMatrix=frame,
                inertia=point_inertia(moving),
                initialVelocity=[V0, 0, 0],
                gravity=[0, 0, 0],
                nodeType=exu.NodeType.RotationRxyz,
            )

            def force(mbs_, t, item, u, v, k, d, off, offset=offset):
                x, vx = body_state(mbs_)
                return p.k_radial * (p.bead.depth(x + offset) + u) + p.c_radial * (p.bead.slope(x + offset) * vx + v)

            element = add_sliding_kelvin(mbs, body_id, block, hinge, e_r, p.k_radial, p.c_radial)
            mbs.SetObjectParameter(element, "springForceUserFunction", force)
        else:
            rod = mbs.CreateRigidBody(
                referencePosition=hinge + 0.5 * p.rod_length * e_r,
                referenceRotationMatrix=frame,
                inertia=rod_inertia(moving, p.rod_length),
                initialVelocity=[V0, 0, 0],
                gravity=[0, 0, 0],
                nodeType=exu.NodeType.RotationRxyz,
            )

            def torque(mbs_, t, item, angle_, rate, k, d, off, offset=offset):
                x, vx = body_state(mbs_)
                beta, slope = geometry.angle_and_slope(x + offset - p.bead.position)
                return p.k_axial * (angle_ - beta) + p.c_axial * (rate - slope * vx)

            element = add_hinged_kelvin(mbs, body_id, rod, hinge, frame[:, 2], p.k_axial, p.c_axial)
            mbs.SetObjectParameter(element, "springTorqueUserFunction", torque)
        elements.append((element, offset))

    def axial_load(mbs_, t, load):
        x, vx = body_state(mbs_)
        total = 0.0
        for element, offset in elements:
            if model == "radial":
                u = mbs_.GetObjectOutput(element, OV.DisplacementLocal)
                v = mbs_.GetObjectOutput(element, OV.VelocityLocal)
                slope = p.bead.slope(x + offset)
                total -= (p.k_radial * (p.bead.depth(x + offset) + u) + p.c_radial * (slope * vx + v)) * slope
            else:
                a = mbs_.GetObjectOutput(element, OV.Rotation)
                ad = mbs_.GetObjectOutput(element, OV.AngularVelocityLocal)
                beta, slope = geometry.angle_and_slope(x + offset - p.bead.position)
                total += (p.k_axial * (a - beta) + p.c_axial * (ad - slope * vx)) * slope
        return total

    marker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=body_node, coordinate=0))
    mbs.AddLoad(eii.LoadCoordinate(markerNumber=marker, load=0.0, loadUserFunction=axial_load))
    sensors = [
        mbs.AddSensor(eii.SensorBody(bodyNumber=body_id, outputVariableType=ov, storeInternal=True, writeToFile=False))
        for ov in (OV.Velocity, OV.Acceleration)
    ]
    mbs.Assemble()
    return sc, mbs, sensors


def solve_passage(mbs, step: float = 1e-5):
    ss = exu.SimulationSettings()
    ss.timeIntegration.endTime = END
    ss.timeIntegration.numberOfSteps = round(END / step)
    ss.timeIntegration.verboseMode = 0
    ss.timeIntegration.newton.useModifiedNewton = False
    # 1e-8: the bead's excitation is read from the body's state, outside the elements' Jacobians, so
    # Newton converges linearly and stalls near 1e-7 in the rod case at 1e-10
    ss.timeIntegration.newton.relativeTolerance = 1e-8
    ss.timeIntegration.newton.absoluteTolerance = 1e-10
    ss.timeIntegration.newton.maxIterations = 50
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.9
    ss.timeIntegration.discontinuous.ignoreMaxIterations = False
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = step
    ss.show.computationTime = False
    ss.show.statistics = False
    mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)


def start_position(p: th.PassageParameters) -> float:
    return p.bead.position - p.bead.half_width - max(p.offsets) - V0 * 1e-3


@pytest.mark.parametrize("model", ["radial", "rod"])
def test_reduced_passage_model_frequencies_in_exudyn(model):
    p = passage_parameters()
    sc, mbs, _ = build_passage(model, p, x0=0.0)  # far from the bead: tips on the wall
    exudyn_hz = exudyn_frequencies(mbs)
    coupled = th.passage_frequencies_hz(p, model)
    assert exudyn_hz[0] == pytest.approx(0.0, abs=1e-3)  # free axial motion
    np.testing.assert_allclose(exudyn_hz[1:], coupled[1:], rtol=1e-6)  # measured: 3e-10
    if model == "rod":  # Eq. 27 as printed (no body-rod velocity coupling) is 0.03 % off; the multibody model has it
        printed = th.passage_frequencies_hz(p, model, inertial_coupling=False)
        assert abs(exudyn_hz[-1] / printed[-1] - 1) > 10 * abs(exudyn_hz[-1] / coupled[-1] - 1)


@pytest.mark.slow  # a time response per model in Exudyn: in CI, not in a plain pytest
@pytest.mark.parametrize("model", ["radial", "rod"])
def test_reduced_passage_time_response_in_exudyn(model):
    p = passage_parameters()
    x0 = start_position(p)
    sc, mbs, (s_vel, s_acc) = build_passage(model, p, x0)
    solve_passage(mbs)
    velocity = np.asarray(mbs.GetSensorStoredData(s_vel))
    acceleration = np.asarray(mbs.GetSensorStoredData(s_acc))
    t = velocity[:, 0]
    run = th.simulate_radial_passage if model == "radial" else th.simulate_rod_passage
    theory = run(p, V0, END, x0=x0, rtol=1e-9, t_eval=t)
    peak = np.max(np.abs(theory.axial_acceleration))
    assert peak > 0.5  # the bead acted [m/s^2]
    drop = V0 - np.min(theory.axial_velocity)
    # generalized-alpha (h = 1e-5 s, rho = 0.9) against Radau (rtol 1e-9); measured: radial 1.4e-4 of the
    # velocity drop and 5e-5 of the peak, rod 2.1e-3 and 1.5e-3 (the rod's snap-off at the release is a jump)
    tolerance = {"radial": 1e-3, "rod": 5e-3}[model]
    np.testing.assert_allclose(velocity[:, 1], theory.axial_velocity, rtol=0, atol=tolerance * drop)
    np.testing.assert_allclose(acceleration[:, 1], theory.axial_acceleration, rtol=0, atol=tolerance * peak)
    assert np.max(np.abs(acceleration[:, 1])) == pytest.approx(peak, rel=tolerance)


# ============================================================================ full model


@pytest.fixture(scope="module")
def paper_modes():
    return compute_modes(CFG, "paper")


def test_full_model_has_38_dof_and_the_rigid_axial_mode(paper_modes):
    a = paper_modes
    assert len(a.modes) == 38  # Sec. 4.1: body 6 + 16 blocks + 16 rods
    assert a.modes[0].kind == "rigid axial" and a.modes[0].frequency_hz < 1e-2
    assert a.stiffness_asymmetry < 1e-6
    kinds = [m.kind for m in a.modes[2:6]]
    assert sorted(kinds) == ["heave", "lateral", "pitch", "yaw"]
    # friction and contact give no axial stiffness at the equilibrium, and the body modes come before the disc modes
    assert all(m.kind in ("rod flapping", "disc breathing", "disc radial") for m in a.modes[6:])


@pytest.mark.slow  # two full modal analyses: in CI, not in a plain pytest
def test_minimal_coordinates_give_the_same_modes(paper_modes):
    """Same physics, other coordinates: the tree's 38 modes - no constraints, so no geometric stiffness to
    complete - equal the redundant model's completed ones within 0.5 % (issue target), their kinds alike."""
    tree = compute_modes(CFG.replace(**{"model.coordinates": "minimal"}), "minimal", sliding=False)
    assert len(tree.modes) == len(paper_modes.modes) == 38
    for redundant, minimal in zip(paper_modes.modes[1:], tree.modes[1:], strict=True):  # roll (gravity) and up
        assert minimal.frequency_hz == pytest.approx(redundant.frequency_hz, rel=5e-3)
        assert minimal.kind == redundant.kind
    assert tree.modes[0].kind == "rigid axial" and tree.modes[0].frequency_hz < 1e-2  # the free axial motion


def test_constraint_geometric_stiffness_frees_the_roll():
    # without gravity the preloaded PIG must have two free rigid-body modes (Table 2: 1.8e-13, 5.3e-8 Hz);
    # Exudyn's own ComputeODE2Eigenvalues leaves the loaded joints' geometric stiffness out and shows roll at ~3 Hz
    # the redundant form's joints carry the loads (the tree has none: tests/unit/model/test_tree.py)
    a = compute_modes(REDUNDANT.replace(**{"environment.gravity": 0.0}), "no gravity", sliding=False)
    assert [m.kind for m in a.modes[:2]] == ["rigid axial", "rigid roll"]
    assert a.modes[1].frequency_hz < 1e-2
    assert 1.0 < sorted(a.exudyn_frequencies_hz)[1] < 10.0
    # heave and lateral (and pitch and yaw) are degenerate pairs for an axisymmetric, unloaded-by-gravity PIG
    assert a.modes[2].frequency_hz == pytest.approx(a.modes[3].frequency_hz, rel=1e-6)
    assert a.modes[4].frequency_hz == pytest.approx(a.modes[5].frequency_hz, rel=1e-6)


def test_colored_geometric_stiffness_equals_one_column_at_a_time():
    system, q0 = equilibrium_system(REDUNDANT.replace(**{"body.com_offset": 0.02}))
    fast, full = linearise(system, q0), linearise(system, q0, colored=False)
    geometric = full.stiffness_exudyn - full.stiffness
    difference = (fast.stiffness_exudyn - fast.stiffness) - geometric
    assert np.linalg.norm(difference) < 1e-6 * np.linalg.norm(geometric)
    assert np.linalg.norm(geometric - geometric.T) < 1e-6 * np.linalg.norm(geometric)  # Hessian of lambda^T C


def test_known_disc_modes_on_the_full_model():
    # a heavy body on nearly unloaded tips, no gravity: the discs are those of Eqs. 10-16 on a fixed hub
    cfg = CFG.replace(
        **{
            "body.mass": 1e4,
            "body.inertia_axial": 25.0,  # [kg m^2] below a solid cylinder's m R^2 / 2 (28 kg m^2 at 1e4 kg, R = 75 mm)
            "body.inertia_transverse": 50.0,
            "contact.stiffness": 1.0,
            "environment.gravity": 0.0,
        }
    )
    a = compute_modes(cfg, "known", sliding=False)
    assert all(m.frequency_hz < 0.5 and m.kind.startswith("rigid") for m in a.modes[:6])
    rods = [m for m in a.modes if m.kind == "rod flapping"]
    radial = [m for m in a.modes if m.kind in ("disc breathing", "disc radial")]
    assert len(rods) == len(radial) == 16
    f_rod = math.sqrt(D.k_axial / (D.rod_mass * D.rod_length**2 / 3)) / (2 * math.pi)  # Eqs. 11, 15: 208.66 Hz
    for mode in rods:
        assert mode.frequency_hz == pytest.approx(f_rod, rel=1e-3)
    breathing = [m for m in radial if m.nodal_diameter == 0]
    assert {m.kind for m in breathing} == {"disc breathing"} and len(breathing) == 2  # one per disc
    s2 = math.sin(math.pi / D.segments) ** 2
    f_breathing = math.sqrt((D.k_radial + 4 * D.k_circumferential * s2) / (D.block_mass + D.rod_mass)) / (2 * math.pi)
    for mode in breathing:
        assert mode.frequency_hz == pytest.approx(f_breathing, rel=1e-3)


def test_classification_rules():
    body = {
        "body_x": 0.0,
        "body_y": 0.0,
        "body_z": 0.0,
        "roll": 0.0,
        "pitch": 0.0,
        "yaw": 0.0,
        "front_radial": 0.0,
        "front_rod": 0.0,
        "rear_radial": 0.0,
        "rear_rod": 0.0,
    }
    assert classify_mode({**body, "body_x": 1.0}, 1e-6)[0] == "rigid axial"
    kind, label, disc, nodal = classify_mode({**body, "body_z": 0.6, "pitch": 0.4}, 50.0)
    assert (kind, label) == ("heave", "heave + pitch")
    patterns = {
        "front_rod": np.ones(8),
        "rear_rod": np.zeros(8),
        "front_radial": np.zeros(8),
        "rear_radial": np.zeros(8),
    }
    assert classify_mode({**body, "front_rod": 0.95, "rear_rod": 0.05}, 200.0, patterns)[1:] == (
        "rod flapping (front disc, j=0)",
        "front",
        0,
    )
    assert nodal_diameter(np.cos(2 * 2 * math.pi * np.arange(8) / 8)) == 2


def test_table2_matching_rule(paper_modes):
    rows = {r["table2_order"]: r for r in match_table2(paper_modes)}
    assert rows[1]["model_kind"] == "rigid axial" and rows[2]["model_kind"] == "rigid roll"
    assert {rows[4]["model_kind"], rows[5]["model_kind"]} == {"heave", "lateral"}
    assert {rows[6]["model_kind"], rows[7]["model_kind"]} == {"pitch", "yaw"}
    assert rows[8]["model_kind"].startswith("rod flapping")
    assert [r.fitted for r in load_table2().modes] == [False, False, False, True, True, True, True, True]
    assert ModeSelector(("heave", "lateral"), 2).select(paper_modes.modes).order == rows[5]["model_order"]


def test_analytic_estimate_is_close_to_the_model(paper_modes):
    analytic = {m.kind: m.frequency_hz for m in th.analytic_pig_modes(CFG)}
    model = {m.kind: m.frequency_hz for m in reversed(paper_modes.modes)}  # lowest of each kind wins
    for kind in ("heave", "lateral", "pitch", "yaw", "rod flapping"):
        assert model[kind] == pytest.approx(analytic[kind], rel=0.15), kind


def test_sliding_friction_damps_the_body_modes(paper_modes):
    damped = paper_modes.sliding
    assert damped and all(0.0 < m.damping_ratio < 1.0 for m in damped)
    heave = next(m for m in paper_modes.modes if m.kind == "heave").frequency_hz
    assert damped[0].frequency_hz == pytest.approx(heave, rel=0.2)


# ============================================================================ the Exudyn-free side

ROOT = Path(__file__).resolve().parents[2]


def test_modal_analysis_imports_no_exudyn():
    code = "import sys\nimport pig_exudyn.analysis.modal\nassert 'exudyn' not in sys.modules, 'exudyn loaded'\n"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]


def test_table2_data_and_matching_rule():
    table2 = load_table2()
    assert table2.frequencies_hz == (1.84e-13, 5.34e-8, 2.75, 38.55, 40.77, 63.55, 67.25, 470.16)
    assert [m.order for m in table2.modes] == list(range(1, 9))
    assert table2.modes[4].selector == ModeSelector(("heave", "lateral"), 2)
    assert "below 0.5 Hz" in table2.matching_rule and "\n" not in table2.matching_rule


@pytest.mark.parametrize("folder", ["paper_velocity_modes", "paper_velocity_table2_modes"])
def test_modes_md_is_rebuilt_from_modes_json(folder):
    # the template reproduces the committed report from the committed records, character for character
    result = ROOT / "results" / folder
    # the committed report is the subject: both files must be committed beside each other
    assert (result / "modes.json").is_file() and (result / "modes.md").is_file(), f"results/{folder} is not committed"
    summary = json.loads((result / "modes.json").read_text())
    text = modes_markdown(
        summary["study"],
        summary["cases"],
        linearisation=summary["linearisation"],
        matching_rule=summary["matching_rule"],
        table2_hz=summary["table2_hz"],
    )
    assert text == (result / "modes.md").read_text()


# ============================================================================ CLI


def run_cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="pig-exudyn")
    add_modes_commands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args([str(a) for a in argv])
    return MODES_COMMANDS[args.command](args)


def test_modes_command_writes_json_and_report(tmp_path, capsys):
    study = tmp_path / "one.yaml"
    study.write_text(
        textwrap.dedent("""\
        name: one
        parameters: paper
        cases:
          - {name: middle, set: {body.com_offset: 0 mm}}
          - {name: front, set: {body.com_offset: 40 mm}}
        """)
    )
    out = tmp_path / "modes"
    assert run_cli(["modes", study, "--out", out, "--no-sliding"]) == 0
    data = json.loads((out / "modes.json").read_text())
    assert [c["name"] for c in data["cases"]] == ["middle", "front"]
    for case in data["cases"]:
        assert case["status"] == "ok"
        assert len(case["frequencies_hz"]) == len(case["kinds"]) == 38
        assert case["kinds"][0] == "rigid axial"
        assert len(case["table2_match"]) == 8
    assert data["table2_hz"][-1] == 470.16
    report = (out / "modes.md").read_text()
    assert "| order | model [Hz] | model mode | analytic [Hz] | analytic mode | Table 2 [Hz] |" in report
    assert (out / "study.yaml").exists()
    # an existing result folder is kept without --force
    with pytest.raises(ConfigError, match="--force"):
        run_cli(["modes", study, "--out", out])
    assert run_cli(["modes", study, "--out", out, "--force", "--no-sliding", "--set", "disc.segments=6"]) == 0
    assert len(json.loads((out / "modes.json").read_text())["cases"][0]["frequencies_hz"]) == 6 + 4 * 6
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no staging folder left


def test_modes_command_bad_study_is_a_config_error(tmp_path):
    study = tmp_path / "bad.yaml"
    study.write_text("name: bad\nset: {disc.segmnts: 8}\n")
    with pytest.raises(ConfigError, match="disc.segments"):
        run_cli(["modes", study, "--out", tmp_path / "out"])
    assert not (tmp_path / "out").exists()
