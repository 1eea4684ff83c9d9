"""Modal analysis of the full PIG model at its preloaded equilibrium, mode classification, report.

Linearisation (what the frequencies mean)
-----------------------------------------
1. The system is built and :func:`pig_exudyn.simulate.run.find_steady_state` finds the preloaded
   steady sliding state (tips carrying the interference preload, rods leaning under the sliding
   friction, body sagging under gravity), with the body's axial position and roll pinned. The pins
   are then **deactivated**: axial motion and roll are free, as in the paper's Table 2, whose first
   two modes (1.84e-13 Hz, 5.34e-8 Hz) are rigid-body modes.
2. The velocities are set to **zero** and the model is linearised at that configuration with
   Exudyn's own matrices: M, the numerical Jacobian ``K = -df/dq`` of the ODE2 right-hand side,
   and the constraint Jacobian ``C_q``, which gives the null-space projection (as in
   ``ComputeODE2Eigenvalues``, dense; pivoted QR in place of its SVD). K is completed by the **geometric stiffness of the loaded
   constraints**, ``-d(C_q^T lambda)/dq`` at the equilibrium multipliers (central differences of
   Exudyn's analytic ``C_q``): Exudyn's Jacobian leaves this term out, and at a preloaded
   equilibrium it matters - without it a rigid rotation of the whole preloaded PIG about its axis
   seems to cost energy and the free roll shows up at ~3 Hz. Exudyn's own
   ``ComputeODE2Eigenvalues`` frequencies are kept beside the complete ones for comparison.
   At zero velocity the regularised Coulomb friction is zero and has no position derivative, so
   **friction adds no stiffness** (it appears only as the viscous slope ``mu F_n / v_reg`` of the
   regularisation in the damping Jacobian, which undamped modes do not use); the **contact
   penalty is linearised at the preloaded equilibrium** (its normal stiffness ``k_c`` along the
   wall normal, no tangential stiffness). The drive is linearised as configured: ``paper`` and
   ``constant_force`` add no stiffness, ``velocity`` adds its PI gains. The projected K is
   symmetric to the differentiation error (recorded as ``stiffness_asymmetry``); negative
   eigenvalues (``omega^2 < 0``) are kept, flagged ``stable: false``.
3. Optionally (``sliding=True``) the damped modes at **steady sliding** are computed as well:
   velocities at the motion velocity, friction saturated at ``mu_d F_n(q)``, whose position
   derivative is a non-symmetric (circulatory) stiffness; complex eigenvalues of the first-order
   system with Exudyn's damping Jacobian, projected like the undamped one.

Classification
--------------
Each mode shape is turned into modal velocities (the eigenvector used as velocity at the
equilibrium) and split into kinetic-energy groups, read from Exudyn's outputs: the PIG body's own
translation x/y/z (axial/lateral/heave) and rotation about x/y/z (roll/pitch/yaw), each segment's
radial slide relative to the body (block + rod mass) and its rod's rotation relative to the block
(``M l^2/3``), summed per disc. Fractions are of the sum of the groups. A mode whose body groups
hold at least half is named after the largest body group ("rigid ..." below
:data:`RIGID_MODE_HZ`); otherwise it is a disc mode, "disc breathing"/"disc radial" or
"rod flapping" after the larger segment group, with its disc (front/rear/both) and nodal diameter
(the dominant circumferential harmonic of the segment amplitudes; 0 = all in phase).
"""
from __future__ import annotations

import logging
import math
import shutil
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.errors import PigError, SimulationError
from pig_exudyn.model.builder import PigSystem
from pig_exudyn.config.study import Study
from pig_exudyn.analysis.theory import analytic_pig_modes

FloatArray = np.ndarray

log = logging.getLogger("pig_exudyn")

#: Paper Table 2: the first eight modes of the ADAMS model [Hz].
TABLE2_HZ = (1.84e-13, 5.34e-8, 2.75, 38.55, 40.77, 63.55, 67.25, 470.16)
TABLE2_SOURCE = "paper Table 2 (first eight modes of the ADAMS model)"
#: Modes below this frequency are free rigid-body motions [Hz] (Table 2: 1.84e-13, 5.34e-8 Hz).
RIGID_MODE_HZ = 0.5
#: The kinds of disc-dominated modes (a ModeSelector's "disc").
DISC_KINDS = ("rod flapping", "disc breathing", "disc radial")


@dataclass(frozen=True)
class ModeSelector:
    """Which model mode a reference frequency is compared with: the ``rank``-th lowest (1-based)
    of the modes whose kind is one of ``kinds`` ("elastic" = any mode >= RIGID_MODE_HZ,
    "disc" = any disc mode, "rigid" = any mode below it)."""

    kinds: tuple[str, ...]
    rank: int = 1

    def matches(self, mode: "Mode") -> bool:
        for kind in self.kinds:
            if kind == "elastic" and mode.frequency_hz >= RIGID_MODE_HZ:
                return True
            if kind == "rigid" and mode.frequency_hz < RIGID_MODE_HZ:
                return True
            if kind == "disc" and mode.kind in DISC_KINDS:
                return True
            if mode.kind == kind:
                return True
        return False

    def select(self, modes) -> "Mode | None":
        chosen = [m for m in modes if self.matches(m)]
        return chosen[self.rank - 1] if len(chosen) >= self.rank else None


@dataclass(frozen=True)
class ReferenceMode:
    """A reference frequency (Table 2) with its matching rule."""

    order: int                 #: Table 2 order
    frequency_hz: float        #: [Hz]
    selector: ModeSelector
    fitted: bool               #: used as a calibration target by default
    note: str


#: Table 2 and the matching rule used by the report and the shipped calibration.
TABLE2_MATCHING = (
    ReferenceMode(1, 1.84e-13, ModeSelector(("rigid axial",)), False, "rigid-body mode: free axial motion"),
    ReferenceMode(2, 5.34e-8, ModeSelector(("rigid roll",)), False, "rigid-body mode: free roll"),
    ReferenceMode(3, 2.75, ModeSelector(("elastic",)), False,
                  "no counterpart: the model has no mode between its rigid modes and its heave/lateral pair "
                  "(shown: its lowest elastic mode); not fitted"),
    ReferenceMode(4, 38.55, ModeSelector(("heave", "lateral"), 1), True, "lower of the body-translation pair"),
    ReferenceMode(5, 40.77, ModeSelector(("heave", "lateral"), 2), True, "upper of the body-translation pair"),
    ReferenceMode(6, 63.55, ModeSelector(("pitch", "yaw"), 1), True, "lower of the body-tilt pair"),
    ReferenceMode(7, 67.25, ModeSelector(("pitch", "yaw"), 2), True, "upper of the body-tilt pair"),
    ReferenceMode(8, 470.16, ModeSelector(("disc",), 1), True, "the lowest disc mode (first mode above the body modes)"),
)
#: Table 2's entries that are not rigid-body modes [Hz].
TABLE2_ELASTIC_HZ = TABLE2_HZ[2:]
MATCHING_RULE = (
    "Table 2's 1st and 2nd modes are rigid-body modes (model: rigid axial, rigid roll, below "
    f"{RIGID_MODE_HZ} Hz); its 4th/5th (38.55, 40.77 Hz) are the model's heave and lateral modes in "
    "frequency order, its 6th/7th (63.55, 67.25 Hz) its pitch and yaw modes in frequency order, its 8th "
    "(470.16 Hz) its lowest disc mode; its 3rd (2.75 Hz) has no counterpart in the model (nothing lies "
    "between the rigid modes and the heave/lateral pair) and is shown against the lowest elastic mode, "
    "not fitted."
)
LINEARISATION = (
    "preloaded steady-sliding equilibrium (find_steady_state), axial and roll pins deactivated; "
    "velocities zero: friction adds no stiffness, contact penalty linearised at the preload; "
    "Exudyn's mass matrix, numerical stiffness Jacobian and constraint Jacobian (dense null-space "
    "projection), completed by the geometric stiffness of the loaded constraints, which Exudyn's "
    "ComputeODE2Eigenvalues leaves out (its frequencies are listed as exudyn_frequencies_hz)"
)

BODY_GROUPS = {"body_x": "axial", "body_y": "lateral", "body_z": "heave",
               "roll": "roll", "pitch": "pitch", "yaw": "yaw"}
DISC_GROUPS = ("front_radial", "front_rod", "rear_radial", "rear_rod")  #: segment energy groups


@dataclass(frozen=True)
class Mode:
    """One undamped mode of the linearised model."""

    order: int                   #: 1-based, by frequency
    frequency_hz: float          #: [Hz] sqrt(|omega^2|) / 2 pi
    eigenvalue: float            #: omega^2 [1/s^2], signed
    kind: str                    #: e.g. "rigid axial", "heave", "pitch", "rod flapping", "disc breathing"
    label: str                   #: kind with its disc, nodal diameter or second group
    disc: str | None             #: "front", "rear", "both" for disc modes
    nodal_diameter: int | None   #: dominant circumferential harmonic of a disc mode
    energy: dict[str, float]     #: kinetic-energy fraction per group [-]

    @property
    def stable(self) -> bool:
        return self.eigenvalue >= 0.0


@dataclass(frozen=True)
class DampedMode:
    """A damped mode at steady sliding (complex eigenvalue lambda)."""

    frequency_hz: float   #: [Hz] |Im lambda| / 2 pi
    damping_ratio: float  #: [-] -Re lambda / |lambda|


@dataclass(frozen=True)
class ModalAnalysis:
    """Modes of one case."""

    name: str
    config: PigConfig
    coordinates: int          #: ODE2 coordinates of the model
    constraints: int          #: algebraic equations
    modes: tuple[Mode, ...]
    sliding: tuple[DampedMode, ...] = field(default_factory=tuple)
    exudyn_frequencies_hz: tuple[float, ...] = field(default_factory=tuple)  #: ComputeODE2Eigenvalues, for comparison
    stiffness_asymmetry: float = 0.0  #: ||K - K^T|| / ||K|| of the projected complete stiffness [-]

    @property
    def frequencies_hz(self) -> list[float]:
        return [m.frequency_hz for m in self.modes]

    def elastic_frequencies_hz(self) -> list[float]:
        """Frequencies [Hz] of the modes at or above :data:`RIGID_MODE_HZ`, ascending."""
        return [m.frequency_hz for m in self.modes if m.frequency_hz >= RIGID_MODE_HZ]


# ---------------------------------------------------------------------------------------------
# Linearisation and eigen-solution
# ---------------------------------------------------------------------------------------------


def equilibrium_system(cfg: PigConfig):
    """Build the model and bring it to its preloaded equilibrium (pins off, state = initial).

    Returns the :class:`pig_exudyn.model.builder.PigSystem` and the equilibrium ODE2 coordinates.
    """
    import exudyn as exu

    from pig_exudyn.model.builder import build_pig_system
    from pig_exudyn.simulate.run import find_steady_state

    system = build_pig_system(cfg)
    find_steady_state(system)
    q0 = np.array(system.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial))
    return system, q0


def _set_initial_velocities(mbs, velocities: np.ndarray) -> None:
    import exudyn as exu

    mbs.systemData.SetODE2Coordinates_t(list(velocities), configuration=exu.ConfigurationType.Initial)


def _sliding_velocities(system, q0: np.ndarray) -> np.ndarray:
    """Every node moving axially at the motion velocity (the steady sliding state)."""
    mbs = system.mbs
    v = np.zeros_like(q0)
    nodes = {mbs.GetObject(b)["nodeNumber"] for b in system.bodies}
    for node in nodes:
        v[mbs.GetNodeODE2Index(node)] = system.config.drive.velocity
    return v


@dataclass(frozen=True)
class Linearisation:
    """Exudyn's linearised ODE2 system at an equilibrium (dense, SI).

    ``M q'' + D q' + K q + C_q^T lambda = 0`` with the constraints ``C_q q = 0``. ``stiffness`` is
    complete: Exudyn's numerical Jacobian ``-df/dq`` (``stiffness_exudyn``) minus the geometric
    stiffness of the loaded constraints, ``d(C_q^T lambda)/dq`` at the equilibrium multipliers,
    which Exudyn's Jacobian (and so ``ComputeODE2Eigenvalues``) leaves out: at a preloaded
    equilibrium that term is what makes a rigid rotation of the whole preloaded PIG cost nothing
    (without it the free roll shows up at ~3 Hz). The sign is fixed by that check (a test).
    """

    mass: FloatArray               #: (n, n) [kg, kg m, kg m^2]
    stiffness: FloatArray          #: (n, n) complete
    stiffness_exudyn: FloatArray   #: (n, n) Exudyn's -df/dq
    damping: FloatArray            #: (n, n) Exudyn's -df/dq'
    constraint_jacobian: FloatArray  #: (n, n_AE) C_q^T
    null_space: FloatArray         #: (n, n_dof) orthonormal basis of the admissible motions


def _silent_static_settings():
    import exudyn as exu

    ss = exu.SimulationSettings()
    ss.linearSolver.solverType = exu.LinearSolverType.EXUdense
    ss.staticSolver.verboseMode = 0
    ss.solution.file.write = False
    ss.solution.sensors.active = False
    ss.show.computationTime = False
    ss.show.statistics = False
    return ss


def linearise(system, q0: np.ndarray, velocities: np.ndarray | None = None, step: float = 1e-7,
              colored: bool = True) -> Linearisation:
    """Exudyn's mass, stiffness and damping matrices and constraint Jacobian at ``q0``.

    Parameters
    ----------
    system : PigSystem
        At its equilibrium, with the multipliers of the equilibrium in its AE coordinates.
    q0 : array
        Equilibrium ODE2 coordinates [m, rad].
    velocities : array, optional
        ODE2 velocities at which the force Jacobians are taken [m/s, rad/s]; default zero.
    step : float
        Central-difference step of the constraint geometric stiffness [m, rad].
    colored : bool
        Perturb the same coordinate of all blocks (or all rods) at once (18 instead of n columns,
        see :func:`_geometric_stiffness`); ``False`` perturbs one coordinate at a time.
    """
    import exudyn as exu

    mbs = system.mbs
    _set_initial_velocities(mbs, np.zeros_like(q0) if velocities is None else velocities)
    settings = _silent_static_settings()
    solver = exu.MainSolverStatic()
    solver.InitializeSolver(mbs, settings)
    try:
        n = solver.GetODE2size()
        solver.ComputeMassMatrix(mbs)
        mass = np.array(solver.GetSystemMassMatrix())
        solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=-1.0, scalarFactor_ODE2_t=0.0, scalarFactor_ODE1=0.0)
        stiffness = np.array(solver.GetSystemJacobian())[:n, :n]
        solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=0.0, scalarFactor_ODE2_t=-1.0, scalarFactor_ODE1=0.0)
        damping = np.array(solver.GetSystemJacobian())[:n, :n]
        multipliers = np.array(mbs.systemData.GetAECoordinates(configuration=exu.ConfigurationType.Initial))

        def constraint_jacobian(q: np.ndarray) -> np.ndarray:
            mbs.systemData.SetODE2Coordinates(list(q), configuration=exu.ConfigurationType.Current)
            before = np.array(solver.GetSystemJacobian())
            solver.ComputeJacobianAE(mbs, scalarFactor_ODE2=1.0, scalarFactor_ODE2_t=0.0, scalarFactor_ODE1=0.0,
                                     velocityLevel=False)  # adds C_q^T into the ODE2 x AE block
            return (np.array(solver.GetSystemJacobian()) - before)[:n, n:]

        cq = constraint_jacobian(q0)
        geometric = np.zeros((n, n))
        if multipliers.size and np.any(multipliers):
            geometric = _geometric_stiffness(system, q0, constraint_jacobian, multipliers, step, colored)
    finally:
        mbs.systemData.SetODE2Coordinates(list(q0), configuration=exu.ConfigurationType.Current)
        solver.FinalizeSolver(mbs, settings)
    return Linearisation(mass, stiffness - geometric, stiffness, damping, cq, null_space_basis(cq))


def null_space_basis(constraint_jacobian: np.ndarray, tolerance: float = 1e-12) -> np.ndarray:
    """Orthonormal basis of the motions the constraints admit: the complement of range(C_q^T).

    Pivoted QR (Exudyn's ComputeODE2Eigenvalues uses an SVD; same space, but QR is far cheaper
    when a multithreaded BLAS shares a loaded machine).
    """
    import scipy.linalg as sla

    n = constraint_jacobian.shape[0]
    if constraint_jacobian.size == 0:
        return np.eye(n)
    q, r, _ = sla.qr(constraint_jacobian, pivoting=True)
    diagonal = np.abs(np.diag(r))
    rank = int(np.sum(diagonal > tolerance * diagonal[0])) if diagonal.size and diagonal[0] > 0 else 0
    return q[:, rank:]


def _geometric_stiffness(system, q0: np.ndarray, constraint_jacobian, multipliers: np.ndarray, step: float,
                         colored: bool) -> np.ndarray:
    """``d(C_q^T lambda)/dq`` at fixed multipliers by central differences of Exudyn's analytic C_q.

    The PIG's constraints join the body to each block (prismatic) and each block to its rod
    (revolute); pins are inactive. So perturbing coordinate k of *all* blocks at once still gives
    each block's and rod's rows from that block alone, and the same for all rods; only the body's
    rows mix, and those follow from symmetry (the term is the Hessian of ``lambda^T C(q)``) with
    the body's own columns, which are perturbed one by one: 18 perturbed columns instead of n.
    """
    n = q0.size

    def column(direction: np.ndarray) -> np.ndarray:
        plus = constraint_jacobian(q0 + step * direction) @ multipliers
        minus = constraint_jacobian(q0 - step * direction) @ multipliers
        return (plus - minus) / (2.0 * step)

    geometric = np.zeros((n, n))
    if not colored:
        for j in range(n):
            direction = np.zeros(n)
            direction[j] = 1.0
            geometric[:, j] = column(direction)
        return geometric
    mbs = system.mbs

    def coordinates(body: int) -> np.ndarray:
        node = mbs.GetObject(body)["nodeNumber"]
        start = mbs.GetNodeODE2Index(node)
        return np.arange(start, start + len(mbs.GetNodeOutput(node, _ov().Coordinates)))

    body = coordinates(system.body)
    blocks = [coordinates(s.block) for s in system.segments]
    rods = [coordinates(s.rod) for s in system.segments]
    for j in body:
        direction = np.zeros(n)
        direction[j] = 1.0
        geometric[:, j] = column(direction)
    for group, partners in ((blocks, rods), (rods, blocks)):
        for k in range(len(group[0])):
            direction = np.zeros(n)
            for coords in group:
                direction[coords[k]] = 1.0
            response = column(direction)
            for own, partner in zip(group, partners):
                rows = np.concatenate([own, partner])
                geometric[rows, own[k]] = response[rows]
    geometric[np.ix_(body, np.concatenate(blocks))] = geometric[np.ix_(np.concatenate(blocks), body)].T
    return geometric


def _ov():
    import exudyn as exu

    return exu.OutputVariableType


def undamped_eigen(lin: Linearisation) -> tuple[np.ndarray, np.ndarray, float]:
    """(omega^2 [1/s^2], full mode shapes as columns, relative asymmetry of the projected K)."""
    import scipy.linalg as sla

    basis = lin.null_space
    k = basis.T @ lin.stiffness @ basis
    m = basis.T @ lin.mass @ basis
    asymmetry = float(np.linalg.norm(k - k.T) / max(np.linalg.norm(k), 1e-300))
    values, vectors = sla.eigh(0.5 * (k + k.T), 0.5 * (m + m.T))
    return values, basis @ vectors, asymmetry


def _damped(lin: Linearisation) -> tuple[DampedMode, ...]:
    basis = lin.null_space
    k = basis.T @ lin.stiffness @ basis
    d = basis.T @ lin.damping @ basis
    m = basis.T @ lin.mass @ basis
    n = m.shape[0]
    minv = np.linalg.inv(m)
    values = np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ k, -minv @ d]]))
    return _damped_modes(values)


def _exudyn_frequencies(mbs) -> list[float]:
    """Exudyn's own ``ComputeODE2Eigenvalues`` [Hz] (no constraint geometric stiffness), for comparison."""
    import exudyn as exu

    try:
        values, _ = mbs.ComputeODE2Eigenvalues(simulationSettings=_silent_static_settings(), useAbsoluteValues=True,
                                               convert2Frequencies=True, computeComplexEigenvalues=False)
    except exu.ExudynError as exc:
        raise SimulationError(f"eigenvalue computation failed: {exc}") from None
    return [float(v) for v in values]


def compute_modes(cfg: PigConfig, name: str = "case", *, sliding: bool = True, compare_exudyn: bool = True) -> ModalAnalysis:
    """Linearise the full model at its preloaded equilibrium and classify its modes.

    Parameters
    ----------
    cfg : PigConfig
        Resolved SI configuration (the solver and output keys are not used).
    name : str
        Case name, carried into the result.
    sliding : bool
        Also compute the damped modes at steady sliding (see the module docstring).
    compare_exudyn : bool
        Also run Exudyn's ``ComputeODE2Eigenvalues`` (no constraint geometric stiffness) for comparison.

    Returns
    -------
    ModalAnalysis

    Raises
    ------
    SimulationError
        The equilibrium or the eigenvalue computation failed, or a frequency is not finite.
    """
    import exudyn as exu

    system, q0 = equilibrium_system(cfg)
    mbs = system.mbs
    try:
        lin = linearise(system, q0)
        eigenvalues, vectors, asymmetry = undamped_eigen(lin)
        exudyn_hz = _exudyn_frequencies(mbs) if compare_exudyn else []
        damped: tuple[DampedMode, ...] = ()
        if sliding:
            damped = _damped(linearise(system, q0, _sliding_velocities(system, q0)))
    except exu.ExudynError as exc:
        raise SimulationError(f"linearisation failed: {exc}") from None
    modes, _ = classified_modes(system, q0, eigenvalues, vectors)
    return ModalAnalysis(name, cfg, int(mbs.systemData.ODE2Size()), int(mbs.systemData.AEsize()), tuple(modes),
                         damped, tuple(exudyn_hz), asymmetry)


def classified_modes(system: PigSystem, q0: np.ndarray, eigenvalues: np.ndarray,
                     vectors: np.ndarray) -> tuple[tuple[Mode, ...], np.ndarray]:
    """Modes sorted by frequency and classified, with their shape vectors as columns in that order.

    Raises
    ------
    SimulationError
        A frequency is not finite.
    """
    if not np.all(np.isfinite(eigenvalues)):
        raise SimulationError("non-finite eigenvalues")
    frequencies = np.sqrt(np.abs(eigenvalues)) / (2.0 * math.pi)
    order = np.argsort(frequencies)
    reader = ModeShapeReader(system, q0)
    modes = []
    for rank, k in enumerate(order, start=1):
        energy, pattern = reader.energy_groups(vectors[:, k])
        kind, label, disc, nodal = classify_mode(energy, float(frequencies[k]), pattern)
        modes.append(Mode(rank, float(frequencies[k]), float(eigenvalues[k]), kind, label, disc, nodal, energy))
    return tuple(modes), vectors[:, order]


def _damped_modes(values: np.ndarray) -> tuple[DampedMode, ...]:
    values = values[np.isfinite(values)]
    oscillatory = values[values.imag / (2.0 * math.pi) > 1e-3]  # drop real (over-damped) and conjugate roots
    oscillatory = oscillatory[np.argsort(oscillatory.imag)]
    return tuple(DampedMode(float(v.imag / (2.0 * math.pi)), float(-v.real / abs(v))) for v in oscillatory)


class ModeShapeReader:
    """Kinetic-energy groups of a mode shape, read through Exudyn's outputs at the equilibrium.

    The eigenvector is set as the velocity of the equilibrium configuration; the body's velocity
    and angular velocity, the radial springs' relative velocity and the rod hinges' relative
    angular velocity are then exactly the mode's modal velocities (linear in the vector).
    """

    def __init__(self, system, q0: np.ndarray):
        self.system = system
        self.q0 = q0
        cfg = system.config
        d = cfg.disc
        self.body_mass = cfg.body.mass
        self.body_inertia = np.array([cfg.body.inertia_axial, cfg.body.inertia_transverse, cfg.body.inertia_transverse])
        self.segment_mass = d.block_mass + d.rod_mass
        self.rod_inertia = d.rod_mass * d.rod_length**2 / 3.0

    def energy_groups(self, vector: np.ndarray) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """(fraction per group, segment amplitude patterns per disc group) of one mode shape."""
        import exudyn as exu

        ov = exu.OutputVariableType
        mbs = self.system.mbs
        mbs.systemData.SetODE2Coordinates(list(self.q0), configuration=exu.ConfigurationType.Current)
        mbs.systemData.SetODE2Coordinates_t(list(vector), configuration=exu.ConfigurationType.Current)
        node = self.system.body_node
        v = np.asarray(mbs.GetNodeOutput(node, ov.Velocity))
        w = np.asarray(mbs.GetNodeOutput(node, ov.AngularVelocity))
        energy = {"body_x": 0.5 * self.body_mass * v[0] ** 2, "body_y": 0.5 * self.body_mass * v[1] ** 2,
                  "body_z": 0.5 * self.body_mass * v[2] ** 2, "roll": 0.5 * self.body_inertia[0] * w[0] ** 2,
                  "pitch": 0.5 * self.body_inertia[1] * w[1] ** 2, "yaw": 0.5 * self.body_inertia[2] * w[2] ** 2}
        patterns = {}
        for disc in ("front", "rear"):
            segments = [s for s in self.system.segments if s.disc == disc]
            slide = np.array([float(np.ravel(mbs.GetObjectOutput(s.radial_spring, ov.VelocityLocal))[0]) for s in segments])
            turn = np.array([float(np.ravel(mbs.GetObjectOutput(s.axial_spring, ov.AngularVelocityLocal))[0]) for s in segments])
            energy[f"{disc}_radial"] = 0.5 * self.segment_mass * float(np.sum(slide**2))
            energy[f"{disc}_rod"] = 0.5 * self.rod_inertia * float(np.sum(turn**2))
            patterns[f"{disc}_radial"], patterns[f"{disc}_rod"] = slide, turn
        mbs.systemData.SetODE2Coordinates_t(list(np.zeros_like(vector)), configuration=exu.ConfigurationType.Current)
        total = sum(energy.values())
        fractions = {k: (e / total if total > 0 else 0.0) for k, e in energy.items()}
        return fractions, patterns


def nodal_diameter(amplitudes: np.ndarray) -> int:
    """Dominant circumferential harmonic j (0 .. n/2) of amplitudes at n equally spaced segments."""
    spectrum = np.abs(np.fft.rfft(np.asarray(amplitudes, dtype=float)))
    return int(np.argmax(spectrum))


def classify_mode(energy: dict[str, float], frequency_hz: float,
                  patterns: dict[str, np.ndarray] | None = None) -> tuple[str, str, str | None, int | None]:
    """(kind, label, disc, nodal diameter) of a mode from its energy fractions (see module docstring)."""
    body = {name: energy.get(group, 0.0) for group, name in BODY_GROUPS.items()}
    body_share = sum(body.values())
    if body_share >= 0.5:
        ranked = sorted(body.items(), key=lambda item: -item[1])
        kind = ("rigid " if frequency_hz < RIGID_MODE_HZ else "") + ranked[0][0]
        second = ranked[1]
        label = f"{kind} + {second[0]}" if second[1] >= 0.25 * body_share and second[1] >= 0.15 else kind
        return kind, label, None, None
    radial = energy.get("front_radial", 0.0) + energy.get("rear_radial", 0.0)
    rod = energy.get("front_rod", 0.0) + energy.get("rear_rod", 0.0)
    group = "radial" if radial >= rod else "rod"
    front = energy.get(f"front_{group}", 0.0)
    rear = energy.get(f"rear_{group}", 0.0)
    share = front / (front + rear) if front + rear > 0 else 0.5
    disc = "front" if share >= 0.8 else "rear" if share <= 0.2 else "both"
    nodal = None
    if patterns is not None:
        key = f"{'front' if front >= rear else 'rear'}_{group}"
        nodal = nodal_diameter(patterns[key])
    if group == "radial":
        kind = "disc breathing" if nodal == 0 else "disc radial"
    else:
        kind = "rod flapping"
    label = f"{kind} ({disc} disc{'s' if disc == 'both' else ''}" + (f", j={nodal})" if nodal is not None else ")")
    return kind, label, disc, nodal


# ---------------------------------------------------------------------------------------------
# Table 2 matching and the report
# ---------------------------------------------------------------------------------------------


def match_table2(analysis: ModalAnalysis, references=TABLE2_MATCHING) -> list[dict[str, Any]]:
    """Pair Table 2's modes with the model's by :data:`MATCHING_RULE` (one row per reference)."""
    rows = []
    for ref in references:
        mode = ref.selector.select(analysis.modes)
        difference = (mode.frequency_hz - ref.frequency_hz) / ref.frequency_hz if mode and ref.frequency_hz > 1e-3 else None
        rows.append({"table2_order": ref.order, "table2_hz": ref.frequency_hz, "fitted": ref.fitted, "note": ref.note,
                     "model_order": mode.order if mode else None,
                     "model_hz": mode.frequency_hz if mode else None,
                     "model_kind": mode.label if mode else None,
                     "relative_difference": difference})
    return rows


def analysis_record(analysis: ModalAnalysis, shown: int = 40) -> dict[str, Any]:
    """The JSON entry of one case."""
    return {
        "name": analysis.name, "status": "ok", "error": None,
        "coordinates": analysis.coordinates, "constraints": analysis.constraints, "dof": len(analysis.modes),
        "frequencies_hz": analysis.frequencies_hz,
        "kinds": [m.label for m in analysis.modes],
        "exudyn_frequencies_hz": list(analysis.exudyn_frequencies_hz),
        "stiffness_asymmetry": analysis.stiffness_asymmetry,
        "modes": [{**asdict(m), "stable": m.stable} for m in analysis.modes[:shown]],
        "analytic": [asdict(m) for m in analytic_pig_modes(analysis.config)],
        "table2_match": match_table2(analysis),
        "sliding_damped": [asdict(m) for m in analysis.sliding[:shown]],
        "parameters": {k: v for k, v in analysis.config.flat().items() if k.split(".")[0] in ("body", "disc", "contact", "drive", "environment")},
    }


def _fmt(value: float | None, digits: int = 4) -> str:
    if value is None:
        return "-"
    if value != 0.0 and (abs(value) < 1e-2 or abs(value) >= 1e5):
        return f"{value:.3g}"
    return f"{value:.{digits}g}"


def markdown_report(study_name: str, records: list[dict[str, Any]], rows: int = 12) -> str:
    """``modes.md``: per case, the model's first modes beside the analytic model's and Table 2."""
    lines = [f"# Modes of study `{study_name}`", "",
             f"Linearisation: {LINEARISATION}.", "",
             f"Matching rule for Table 2: {MATCHING_RULE}", ""]
    for record in records:
        lines += [f"## Case `{record['name']}`", ""]
        if record["status"] != "ok":
            lines += [f"Failed: {record['error']}", ""]
            continue
        lines += [f"{record['coordinates']} ODE2 coordinates, {record['constraints']} constraints, {record['dof']} DOF.", "",
                  "| order | model [Hz] | model mode | analytic [Hz] | analytic mode | Table 2 [Hz] |",
                  "|---:|---:|---|---:|---|---:|"]
        analytic = record["analytic"]
        for i in range(max(rows, len(TABLE2_HZ))):
            mode = record["modes"][i] if i < len(record["modes"]) else None
            theory = analytic[i] if i < len(analytic) else None
            table2 = TABLE2_HZ[i] if i < len(TABLE2_HZ) else None
            lines.append(f"| {i + 1} | {_fmt(mode['frequency_hz']) if mode else '-'} | {mode['label'] if mode else ''} | "
                         f"{_fmt(theory['frequency_hz']) if theory else '-'} | {theory['kind'] if theory else ''} | "
                         f"{_fmt(table2) if table2 is not None else ''} |")
        lines += ["", "Table 2 matched to the model's modes (rule above):", "",
                  "| Table 2 order | Table 2 [Hz] | model order | model [Hz] | model mode | difference | note |",
                  "|---:|---:|---:|---:|---|---:|---|"]
        for row in record["table2_match"]:
            diff = f"{100 * row['relative_difference']:+.1f} %" if row["relative_difference"] is not None else "-"
            lines.append(f"| {row['table2_order']} | {_fmt(row['table2_hz'])} | {row['model_order']} | "
                         f"{_fmt(row['model_hz'])} | {row['model_kind'] or ''} | {diff} | {row['note']} |")
        if record["sliding_damped"]:
            lines += ["", "Damped modes at steady sliding (friction saturated, complex eigenvalues), first 8:", "",
                      "| frequency [Hz] | damping ratio |", "|---:|---:|"]
            lines += [f"| {_fmt(m['frequency_hz'])} | {m['damping_ratio']:.3g} |" for m in record["sliding_damped"][:8]]
        lines.append("")
    return "\n".join(lines)


def run_modes_study(study: Study, out_dir: Path, *, force: bool = False, sliding: bool = True) -> dict[str, Any]:
    """Modes of every case of ``study`` into ``out_dir`` (``modes.json``, ``modes.md``, ``study.yaml``).

    The folder is assembled in a hidden sibling and moved into place at the end; an existing folder
    is replaced only with ``force``. A case whose analysis fails is recorded, the others still run.

    Raises
    ------
    ConfigError
        ``out_dir`` exists and ``force`` is False (nothing is touched then).
    """
    from pig_exudyn.results.files import refuse_existing_folder, write_json_atomic, write_result_folder, write_text_atomic
    from pig_exudyn.workflows.study import study_hash, versions

    out_dir = Path(out_dir)
    refuse_existing_folder(out_dir, force)
    records = []
    for case in study.cases:
        try:
            records.append(analysis_record(compute_modes(case.config, case.name, sliding=sliding)))
        except PigError as exc:
            records.append({"name": case.name, "status": "failed", "error": str(exc)})
        log.info("modes of case %s: %s", case.name, records[-1]["status"])
    summary = {
        "study": study.name, "description": study.description, "parameter_set": study.parameter_set.name,
        "versions": versions(), "config_hash": study_hash(study),
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "linearisation": LINEARISATION, "rigid_mode_hz": RIGID_MODE_HZ,
        "table2_hz": list(TABLE2_HZ), "table2_source": TABLE2_SOURCE, "matching_rule": MATCHING_RULE,
        "cases": records,
    }

    def write(staging: Path) -> None:
        shutil.copyfile(study.source, staging / "study.yaml")
        write_json_atomic(staging / "modes.json", summary)
        write_text_atomic(staging / "modes.md", markdown_report(study.name, records))

    write_result_folder(out_dir, write)
    return summary


