"""A one-DOF Kelvin oscillator built with the package's own Exudyn helpers against its exact solution.

Reference: m x'' + c x' + k x = 0, x(0) = x0, x'(0) = 0 has the closed form
x(t) = exp(-zeta w t) (x0 cos(wd t) + zeta w x0 / wd sin(wd t)), wd = w sqrt(1 - zeta^2).
Generalized-alpha is second-order accurate, so halving the step must cut the error about fourfold.
"""

from __future__ import annotations

import math

import exudyn as exu
import numpy as np
import pytest
from exudyn.rigidBodyUtilities import InertiaCuboid

from pig_exudyn.model.builder import add_hinged_kelvin, add_sliding_kelvin

MASS, K, C, X0, END = 1.0, 400.0, 2.0, 0.01, 0.5  # kg, N/m, N s/m, m, s (w = 20 rad/s, zeta = 0.05)


def exact(t: np.ndarray) -> np.ndarray:
    w = math.sqrt(K / MASS)
    zeta = C / (2.0 * math.sqrt(K * MASS))
    wd = w * math.sqrt(1.0 - zeta**2)
    return np.exp(-zeta * w * t) * (X0 * np.cos(wd * t) + zeta * w * X0 / wd * np.sin(wd * t))


def simulate(
    step: float, solver=exu.DynamicSolverType.GeneralizedAlpha, rotational: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.CreateGround()
    side = 0.1
    inertia = InertiaCuboid(MASS / side**3, [side] * 3)
    if rotational:
        # a rotor about z with moment of inertia J: same equation with K [N m/rad], C [N m s/rad]
        j_zz = inertia.Inertia()[2, 2]
        created = mbs.CreateRigidBody(
            inertia=inertia,
            referencePosition=[0, 0, 0],
            initialAngularVelocity=[0, 0, 0],
            nodeType=exu.NodeType.RotationRxyz,
            returnDict=True,
        )
        add_hinged_kelvin(mbs, ground, created["bodyNumber"], [0, 0, 0], [0, 0, 1], K * j_zz, C * j_zz)
        coordinate = 5
        mbs.Assemble()
        q0 = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
        q0[coordinate] = X0
        mbs.systemData.SetODE2Coordinates(q0, configuration=exu.ConfigurationType.Initial)
    else:
        created = mbs.CreateRigidBody(
            inertia=inertia,
            referencePosition=[0, 0, 0],
            initialDisplacement=[X0, 0, 0],
            nodeType=exu.NodeType.RotationRxyz,
            returnDict=True,
        )
        add_sliding_kelvin(mbs, ground, created["bodyNumber"], [0, 0, 0], [1, 0, 0], K, C)
        coordinate = 0
        mbs.Assemble()
    ss = exu.SimulationSettings()
    ss.timeIntegration.endTime = END
    ss.timeIntegration.numberOfSteps = round(END / step)
    ss.timeIntegration.verboseMode = 0
    ss.timeIntegration.newton.relativeTolerance = 1e-12
    ss.timeIntegration.newton.absoluteTolerance = 1e-14
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.8
    ss.solution.file.write = False
    ss.show.computationTime = False
    node = created["nodeNumber"]
    sensor = mbs.AddSensor(
        exu.itemInterface.SensorNode(
            nodeNumber=node,
            outputVariableType=exu.OutputVariableType.Coordinates,
            storeInternal=True,
            writeToFile=False,
        )
    )
    mbs.Assemble()
    if rotational:
        mbs.systemData.SetODE2Coordinates(q0, configuration=exu.ConfigurationType.Initial)
    mbs.SolveDynamic(ss, solverType=solver)
    data = mbs.GetSensorStoredData(sensor)
    return data[:, 0], data[:, 1 + coordinate]


def max_error(step: float, **kwargs) -> float:
    t, x = simulate(step, **kwargs)
    return float(np.max(np.abs(x - exact(t))))


@pytest.mark.parametrize("rotational", [False, True], ids=["radial_slider", "rod_hinge"])
def test_kelvin_oscillator_matches_exact_solution_with_second_order(rotational):
    errors = [max_error(h, rotational=rotational) for h in (2e-3, 1e-3, 5e-4)]
    # accuracy: 0.1 % of the amplitude at the finest step
    assert errors[-1] < 1e-3 * X0
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    assert all(1.8 < p < 2.3 for p in orders), orders


def test_trapezoidal_rule_is_second_order_too():
    errors = [max_error(h, solver=exu.DynamicSolverType.TrapezoidalIndex2) for h in (2e-3, 1e-3)]
    assert 1.8 < math.log2(errors[0] / errors[1]) < 2.3
