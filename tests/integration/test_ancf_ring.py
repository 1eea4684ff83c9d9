"""The ANCF ring of ``disc.model: ancf_ring`` (pig_exudyn.model.ancf) against closed-form ring solutions.

Free ring (E 40 MPa, 20 x 10 mm section, R 70 mm, rho 1200 kg/m^3) of 8, 16 and 32 3D cable elements:

* uniform radial line load p: ``delta = p R^2 / EA`` (thin ring, membrane only);
* in-plane bending with n nodal diameters: the extensible curved Euler-Bernoulli ring
  (:func:`in_plane_frequency`, -> ``sqrt(EI/(rho A R^4)) n (n^2-1)/sqrt(n^2+1) / (2 pi)`` for EA -> inf);
* out of plane the cable has no torsion: its own formula ``omega^2 = EI n^2 (n^2+1)/(rho A R^4)``
  (:func:`out_of_plane_frequency`, derived in the module docstring) applies, n = 1 being the tilt,
  and NOT the Kirchhoff ring's ``EI (n^2-1)^2 / (rho A R^4)`` (torsion-rigid limit);

each with the error falling as the mesh is refined. The free vibration conserves kinetic + strain
energy as :mod:`~pig_exudyn.model.ancf` forms them (the cable has no energy outputs).
"""

from __future__ import annotations

import math

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pig_exudyn.analysis.theory import (
    in_plane_frequency,
    in_plane_frequency_inextensible,
    out_of_plane_frequency,
    uniform_pressure_deflection,
)
from pig_exudyn.model.ancf import (
    RingMesh,
    RingSection,
    add_ring_cables,
    hermite,
    internal_dissipation_power,
    kinetic_energy,
    sector_weights,
    strain_energy,
)

E, WIDTH, THICKNESS, RADIUS, DENSITY = 40e6, 0.02, 0.01, 0.07, 1200.0  # Pa, m, m, m, kg/m^3
SECTION = RingSection(E * WIDTH * THICKNESS, E * WIDTH * THICKNESS**3 / 12.0, DENSITY * WIDTH * THICKNESS, 0.0, 0.0)
MESHES = (8, 16, 32)
PRESSURE = 100.0  # N/m: delta/R ~ 1e-3


def free_ring(elements: int, section: RingSection = SECTION, points_per_element: int = 1):
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    mesh = RingMesh.circle(elements, points_per_element, RADIUS, 0.0)
    nodes, _ = add_ring_cables(mbs, mesh, section, "free")
    return sc, mbs, mesh, nodes


def radial_line_load(mesh: RingMesh, pressure: float) -> np.ndarray:
    """Consistent nodal forces of a dead radial line load [N/m] on the free ring (6-point Gauss)."""
    points, weights = np.polynomial.legendre.leggauss(6)
    length = mesh.element_length
    xi = 0.5 * (points + 1.0)
    shape, _, _ = hermite(xi, length)
    out = np.zeros((mesh.elements, 6))
    for e in range(mesh.elements):
        phi = 2.0 * np.pi * e / mesh.elements + xi * length / mesh.radius
        load = pressure * np.column_stack([np.zeros_like(phi), np.sin(phi), np.cos(phi)])
        f = np.einsum("g,gk,gd->kd", 0.5 * length * weights, shape, load)
        following = (e + 1) % mesh.elements
        out[e, :3] += f[0]
        out[e, 3:] += f[1]
        out[following, :3] += f[2]
        out[following, 3:] += f[3]
    return out.ravel()


def pressure_deflection(elements: int) -> np.ndarray:
    """Radial displacement [m] of every node of the free ring under the uniform line load (static)."""
    _, mbs, mesh, nodes = free_ring(elements)
    size = 6 * elements
    mass = exu.MatrixContainer()
    mass.Initialize(size, size, useDenseMatrix=False)
    load = list(radial_line_load(mesh, PRESSURE))
    mbs.AddObject(
        eii.ObjectGenericODE2(
            nodeNumbers=nodes, massMatrix=mass, forceVector=load, visualization=eii.VObjectGenericODE2(show=False)
        )
    )
    # six coordinates held, statically determinate and untouched by a uniform expansion: x at three
    # nodes (x translation, two tilts), y at the top node, z at the two side nodes (y, z, roll)
    ground = mbs.AddNode(eii.NodePointGround())
    m_ground = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    n = elements
    for node, coordinate in ((0, 0), (n // 4, 0), (n // 2, 0), (0, 1), (n // 4, 2), (3 * n // 4, 2)):
        marker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=nodes[node], coordinate=coordinate))
        mbs.AddObject(eii.CoordinateConstraint(markerNumbers=[m_ground, marker]))
    mbs.Assemble()
    settings = exu.SimulationSettings()
    settings.staticSolver.verboseMode = 0
    settings.staticSolver.newton.relativeTolerance = 1e-12
    mbs.SolveStatic(settings)
    q = np.array([mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates) for node in nodes])
    phi = 2.0 * np.pi * np.arange(n) / n
    return q[:, 1] * np.sin(phi) + q[:, 2] * np.cos(phi)


def ring_modes(elements: int) -> dict[tuple[str, int], float]:
    """Lowest frequency [Hz] of each (plane, nodal diameters) of the free ring, rigid-body modes left out."""
    _, mbs, _, _ = free_ring(elements)
    mbs.Assemble()
    frequencies, vectors = mbs.ComputeODE2Eigenvalues(
        exu.SimulationSettings(), useSparseSolver=False, numberOfEigenvalues=0, convert2Frequencies=True
    )
    phi = 2.0 * np.pi * np.arange(elements) / elements
    modes: dict[tuple[str, int], float] = {}
    for k, frequency in enumerate(frequencies):
        if frequency < 1e-3:
            continue
        position = np.asarray(vectors)[:, k].reshape(elements, 6)[:, :3]
        axial = position[:, 0]
        radial = position[:, 1] * np.sin(phi) + position[:, 2] * np.cos(phi)
        plane = "out" if np.sum(axial**2) > np.sum(position[:, 1:] ** 2) else "in"
        harmonics = np.abs(np.fft.rfft(axial if plane == "out" else radial))
        modes.setdefault((plane, int(np.argmax(harmonics))), float(frequency))
    return modes


@pytest.fixture(scope="module")
def modes_per_mesh():
    return {n: ring_modes(n) for n in MESHES}


def relative_errors(values: dict[int, float], reference: float) -> list[float]:
    return [abs(values[n] - reference) / reference for n in MESHES]


def test_uniform_pressure_deflection_converges_to_thin_ring_theory():
    reference = uniform_pressure_deflection(PRESSURE, SECTION, RADIUS)  # p R^2 / EA = 61.25 um
    deflections = {n: pressure_deflection(n) for n in MESHES}
    for radial in deflections.values():
        assert np.ptp(radial) <= 1e-9 * reference  # uniform round the ring
    errors = relative_errors({n: float(np.mean(d)) for n, d in deflections.items()}, reference)
    assert errors[0] < 1e-3 and errors[2] < 1e-5, errors  # measured 4.8e-4, 3.2e-5, 2.0e-6
    assert errors[0] > errors[1] > errors[2]


@pytest.mark.parametrize("diameters", [2, 3])
def test_in_plane_bending_frequencies_converge_to_ring_theory(modes_per_mesh, diameters):
    reference = in_plane_frequency(diameters, SECTION, RADIUS)  # 45.83 / 129.56 Hz
    values = {n: modes_per_mesh[n][("in", diameters)] for n in MESHES}
    errors = relative_errors(values, reference)
    assert errors[0] > errors[1] > errors[2]
    # n=2 (3) measured 3.5e-2 (6.7e-2), 1.5e-3 (3.4e-3), 5.6e-5 (1.6e-4)
    assert errors[1] < 5e-3 and errors[2] < 5e-4, errors
    # the extensible ring lies just below the classic inextensible formula
    assert reference == pytest.approx(in_plane_frequency_inextensible(diameters, SECTION, RADIUS), rel=5e-3)


@pytest.mark.parametrize("diameters", [1, 2, 3])
def test_out_of_plane_frequencies_follow_the_torsion_free_cable_formula(modes_per_mesh, diameters):
    reference = out_of_plane_frequency(diameters, SECTION, RADIUS)  # 24.21 (tilt) / 76.56 / 162.40 Hz
    values = {n: modes_per_mesh[n][("out", diameters)] for n in MESHES}
    errors = relative_errors(values, reference)
    assert errors[0] >= errors[1] >= errors[2]
    # n=2 (3) measured 2.2e-3 (1.4e-2), 1.4e-4 (9.8e-4), 8.7e-6 (6.3e-5)
    assert errors[1] < 2e-3 and errors[2] < 2e-4, errors
    if diameters >= 2:  # not the Kirchhoff ring of rigid torsion
        base = math.sqrt(SECTION.bending_stiffness / (SECTION.mass_per_length * RADIUS**4)) / (2.0 * math.pi)
        assert values[32] > 1.15 * base * (diameters**2 - 1)


def smooth_velocity(phi: float, amplitude: float = 0.05) -> np.ndarray:
    """Nodal velocity (position rate, slope rate) of the field ``v = a cos(2 phi) (e_x + 2 e_r)`` [m/s, 1/s]."""

    def field(angle):
        return amplitude * math.cos(2 * angle) * np.array([1.0, 2.0 * math.sin(angle), 2.0 * math.cos(angle)])

    h = 1e-6
    return np.concatenate([field(phi), (field(phi + h) - field(phi - h)) / (2.0 * h * RADIUS)])


def energy_balance_residual(steps: int, section: RingSection) -> tuple[float, float]:
    """(max |E + W_damping - E_0| / E_0, W_damping / E_0) of a free ring set ringing in its n = 2 shape for 50 ms."""
    _, mbs, mesh, nodes = free_ring(16, section)
    for i, node in enumerate(nodes):  # axial and radial velocity with 2 nodal diameters, slopes consistent
        mbs.SetNodeParameter(node, "initialVelocities", list(smooth_velocity(2.0 * np.pi * i / 16)))
    ov = exu.OutputVariableType
    coordinates = [
        mbs.AddSensor(eii.SensorNode(nodeNumber=n, outputVariableType=ov.Coordinates, storeInternal=True))
        for n in nodes
    ]
    velocities = [
        mbs.AddSensor(eii.SensorNode(nodeNumber=n, outputVariableType=ov.Coordinates_t, storeInternal=True))
        for n in nodes
    ]
    mbs.Assemble()
    settings = exu.SimulationSettings()
    settings.timeIntegration.endTime = 0.05
    settings.timeIntegration.numberOfSteps = steps
    settings.timeIntegration.verboseMode = 0
    settings.timeIntegration.generalizedAlpha.spectralRadius = 1.0
    settings.solution.sensors.writePeriod = settings.timeIntegration.endTime / steps
    settings.solution.file.write = False
    mbs.SolveDynamic(settings)
    q = np.stack([np.asarray(mbs.GetSensorStoredData(s))[:, 1:] for s in coordinates], axis=1) + mesh.reference
    q_t = np.stack([np.asarray(mbs.GetSensorStoredData(s))[:, 1:] for s in velocities], axis=1)
    time = np.asarray(mbs.GetSensorStoredData(coordinates[0]))[:, 0]
    energy = kinetic_energy(mesh, section, q_t) + strain_energy(mesh, section, q)
    power = internal_dissipation_power(mesh, section, q, q_t)
    dissipated = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(time))])
    balance = energy + dissipated
    return float(np.max(np.abs(balance - balance[0])) / energy[0]), float(dissipated[-1] / energy[0])


def test_free_vibration_conserves_the_rings_energy_terms():
    """Undamped: kinetic + strain energy constant to round-off; damped: the balance closes at second order in h."""
    undamped, work = energy_balance_residual(2000, SECTION)
    assert work == 0.0 and undamped < 1e-6  # measured 2e-8
    ratio = 2e-4  # s, stiffness-proportional damping (the c2/k2 of Table 1)
    damped = RingSection(
        SECTION.axial_stiffness,
        SECTION.bending_stiffness,
        SECTION.mass_per_length,
        ratio * SECTION.axial_stiffness,
        ratio * SECTION.bending_stiffness,
    )
    coarse, work = energy_balance_residual(2000, damped)
    fine, _ = energy_balance_residual(4000, damped)
    assert work > 0.5  # the damping took most of the energy
    assert fine < 1e-3 and 3.5 < coarse / fine < 4.5, (coarse, fine)  # measured 2.0e-3, 5.1e-4


# ----------------------------------------------------------------- the ring disc in the PIG model


def test_sector_weights_split_the_points_by_their_arcs():
    """Each point counts with the share of its arc inside each sector: boundary points half to each side."""
    weights = sector_weights(64, 8)
    np.testing.assert_array_equal(weights.sum(axis=0), 1.0)
    np.testing.assert_array_equal(weights.sum(axis=1), 8.0)
    top = weights[0]
    assert list(np.flatnonzero(top == 1.0)) == [0, 1, 2, 3, 61, 62, 63] and list(np.flatnonzero(top == 0.5)) == [4, 60]
    np.testing.assert_array_equal(weights[2], np.roll(top, 16))  # sector i is sector 0 turned by 2 pi i / n
    uneven = sector_weights(30, 8)  # 3.75 points per sector
    np.testing.assert_allclose(uneven.sum(axis=0), 1.0, rtol=1e-14)
    np.testing.assert_allclose(uneven.sum(axis=1), 3.75, rtol=1e-14)
    np.testing.assert_allclose(uneven[0], uneven[0][(-np.arange(30)) % 30])  # symmetric about the top


@pytest.fixture(scope="module")
def ring_config(paper_config):
    return paper_config.replace(
        **{"model.coordinates": "redundant", "disc.model": "ancf_ring"}
    )  # the ring has no tree form


def test_a_ring_mesh_too_coarse_for_the_bead_is_refused(paper_config):
    from pig_exudyn.errors import ConfigError

    refusal = r"disc\.ancf\.elements: 8 is out of range; 8 elements x 4 points .* 14\.2 mm apart"
    with pytest.raises(ConfigError, match=refusal) as info:
        paper_config.replace(**{"model.coordinates": "redundant", "disc.model": "ancf_ring", "disc.ancf.elements": 8})
    assert "\n" not in str(info.value)
    paper_config.replace(
        **{
            "model.coordinates": "redundant",
            "disc.model": "ancf_ring",
            "disc.ancf.elements": 8,
            "disc.ancf.points_per_element": 6,
        }
    )
    paper_config.replace(**{"disc.ancf.elements": 8})  # segment discs do not use the ring's mesh


def test_compiled_ring_forces_equal_the_array_formulas_and_derive_from_the_potential(ring_config):
    from pig_exudyn.model.ancf import item_coordinates
    from pig_exudyn.model.contact import ContactLaw, ContactPhase
    from pig_exudyn.simulate.preload import preloaded_system

    system, _ = preloaded_system(ring_config)
    ring = system.rings[0]
    q, _ = item_coordinates(system.mbs, ring)
    rng = np.random.default_rng(7)
    q = q + 1e-4 * rng.standard_normal(q.shape)
    q[3:6] = [0.02, -0.03, 0.01]  # a visibly turned body
    q_t = rng.standard_normal(q.shape)
    sliding = ring.contact_law.in_phase(ContactPhase(1.0, 0.3))
    with ring.element.phase(sliding):
        compiled = ring.element.generalised_forces(q, q_t)
    reference = ring.element.generalised_forces_numpy(q, q_t, sliding)
    assert np.allclose(compiled, reference, rtol=0.0, atol=1e-9 * np.abs(compiled).max())

    def suspension_energy(coordinates):
        x_b, v_b, rotation, omega, nodes, nodes_t = ring.element.split(ring.element._reference + coordinates, 0.0 * q)
        mesh = ring.mesh
        return float(
            ring.element.suspension(
                mesh.points(nodes), mesh.points(nodes_t), x_b, v_b, rotation, omega
            ).potential_energy
        )

    # the suspension is conservative: its generalised force at rest is minus its energy's gradient
    with ring.element.phase(ContactLaw(ring_config, weight=0.0)):  # no contact stiffness nor damping
        forces = ring.element.generalised_forces(q, 0.0 * q)
    for index in (0, 2, 3, 4, 5, 6, 10, 40):  # body translation and rotation, ring positions and slopes
        h = 1e-7
        step = np.zeros_like(q)
        step[index] = h
        gradient = (suspension_energy(q + step) - suspension_energy(q - step)) / (2.0 * h)
        assert forces[index] == pytest.approx(-gradient, rel=1e-5, abs=1e-6 * np.abs(forces).max())


@pytest.mark.parametrize(
    "case, tolerance",
    [
        ({}, 0.07),  # measured 6.3 %: the hoop stiffness at the rim, k2 at the rods' centres
        ({"disc.k_axial": "200 N*mm/deg"}, 0.005),  # measured 0.07 %: rods lean 10x less
        ({"disc.k_circumferential": "1e-3 N/mm", "disc.ancf.youngs_modulus": "0.02 MPa"}, 0.005),  # 0.1 %: no hoop
    ],
)
def test_ring_disc_in_steady_sliding_gives_the_segment_discs_drag(paper_set, case, tolerance):
    """Matched interference and stiffness (EA = 2 n k2 sin^2(pi/n) R / pi); the drag is the steady friction."""
    from pig_exudyn.config.resolve import resolve_config
    from pig_exudyn.simulate.preload import preloaded_system

    segments = resolve_config(paper_set, case)
    ring = resolve_config(paper_set, {**case, "model.coordinates": "redundant", "disc.model": "ancf_ring"})
    _, steady_segments = preloaded_system(segments)
    _, steady_ring = preloaded_system(ring)
    assert steady_ring.friction_force_n == pytest.approx(steady_segments.friction_force_n, rel=tolerance)
    for disc in ("front", "rear"):
        normal = getattr(steady_ring, f"normal_force_{disc}_n")
        assert normal == pytest.approx(getattr(steady_segments, f"normal_force_{disc}_n"), rel=tolerance)


def test_ring_disc_case_runs_through_the_front_weld_with_a_closed_energy_balance(ring_config):
    from pig_exudyn.analysis.metrics import case_metrics
    from pig_exudyn.results.timeseries import tip_column, tip_columns
    from pig_exudyn.simulate.run import run_case

    result = run_case(ring_config.replace(**{"solver.end_time": 0.32}), name="ring")
    s = result.series.columns
    balance = s["kinetic_energy_j"] + s["potential_energy_j"] + s["dissipated_energy_j"] - s["drive_work_j"]
    flow = max(np.max(np.abs(s["drive_work_j"])), np.max(s["dissipated_energy_j"]))
    assert np.max(np.abs(balance - balance[0])) / flow < 1e-3  # measured 6.3e-5
    assert s["weld_force_front_disc_n"].max() > 100.0 and s["weld_force_rear_disc_n"].max() == 0.0
    assert s["normal_force_front_disc_n"][0] == pytest.approx(result.steady.normal_force_front_n, rel=1e-6)
    metrics = case_metrics(result)
    assert metrics.energy_balance_residual < 1e-3
    # one normal force per sector, as the segment disc has one per tip; the sectors sum to the disc's
    for disc in ("front", "rear"):
        columns = tip_columns(s, disc)
        assert columns == [tip_column(disc, i) for i in range(ring_config.disc.segments)]
        sectors = np.sum([s[c] for c in columns], axis=0)
        np.testing.assert_allclose(sectors, s[f"normal_force_{disc}_disc_n"], rtol=1e-12, atol=1e-9)
        first, longest, lifted = metrics.lift_off(disc)  # the lift-off metrics read the sectors unchanged
        assert lifted is not None and 0 <= lifted <= ring_config.disc.segments
    # sector i about the angle of tip i: in steady sliding the body's weight rests on the bottom sector, and
    # sectors mirrored in the vertical plane (i and n - i) carry the same
    steady = np.array([s[c][0] for c in tip_columns(s, "front")])
    assert int(np.argmax(steady)) == 4 and int(np.argmin(steady)) == 0
    np.testing.assert_allclose(steady[1:], steady[:0:-1], rtol=1e-6)


def test_ring_modes_are_classified_with_their_nodal_diameters(ring_config):
    """pig-exudyn modes on a ring model: the rims' axial ("rod flapping") modes carry j = 0 ... 4 in order."""
    from pig_exudyn.model.ancf import ring_radius, ring_section
    from pig_exudyn.workflows.modes import compute_modes

    analysis = compute_modes(ring_config, "ring", sliding=False)
    flapping = {}
    for mode in analysis.modes:
        if mode.kind == "rod flapping" and mode.disc == "front":
            flapping.setdefault(mode.nodal_diameter, mode.frequency_hz)
    assert set(range(5)) <= set(flapping)
    assert flapping[2] < flapping[3] < flapping[4]
    # the rim as a rigid ring on its axial suspension: sqrt(n k3 / l^2 / m_ring) / (2 pi) = 125 Hz
    d = ring_config.disc
    ring_mass = ring_section(ring_config).mass_per_length * 2.0 * math.pi * ring_radius(ring_config)
    rigid = math.sqrt(d.segments * d.k_axial / d.rod_length**2 / ring_mass) / (2.0 * math.pi)
    assert flapping[0] == pytest.approx(rigid, rel=0.15)  # measured 123.4 Hz
    assert analysis.modes[0].kind == "rigid axial"
