"""Solver choice: Exudyn simulation settings and the solve call named by ``solver.type``.

* ``generalized_alpha`` - Exudyn's implicit generalized-alpha (index 2 constraints), with
  ``solver.spectral_radius`` (rho_inf).
* ``trapezoidal`` - Exudyn's implicit trapezoidal rule (``TrapezoidalIndex2``), no numerical damping.

Explicit integrators are not offered: the joint model carries 160 algebraic constraints, which
Exudyn's explicit solvers do not handle.

A schedule of several step sizes (:mod:`pig_exudyn.simulate.schedule`) is solved by
:class:`SteppedSolve`: Exudyn's implicit solver object initialised once and advanced segment by
segment (``SolveSteps`` with each segment's end time and step), so the integrator state (the
generalized-alpha accelerations) and the stored sensor data run on across the segments.
"""

from __future__ import annotations

import exudyn as exu

from pig_exudyn.config.records import PigConfig, SolverConfig
from pig_exudyn.config.specs import SOLVER_TYPES, registry
from pig_exudyn.results.records import SolverStatistics
from pig_exudyn.simulate.schedule import StepSegment

#: Exudyn's dynamic solver of each ``solver.type`` name
DYNAMIC_SOLVERS = registry(
    SOLVER_TYPES,
    {
        "generalized_alpha": exu.DynamicSolverType.GeneralizedAlpha,
        "trapezoidal": exu.DynamicSolverType.TrapezoidalIndex2,
    },
    "solver.type",
)

LINEAR_SOLVERS = {
    "sparse": exu.LinearSolverType.EigenSparse,
    "dense": exu.LinearSolverType.EXUdense,
}


def static_settings(cfg: PigConfig) -> exu.SimulationSettings:
    """Settings of the preload (static) solve: full Newton, tight tolerance, silent."""
    ss = _silent_settings(cfg.solver)
    ss.staticSolver.newton.useModifiedNewton = False
    # friction makes the numerical Jacobian unsymmetric and stalls Newton near 1e-9; 1e-8 of ~300 N
    # leaves a force imbalance of ~3e-6 N (accelerations ~1e-6 m/s^2), far below any result
    ss.staticSolver.newton.relativeTolerance = 1e-8
    ss.staticSolver.newton.maxIterations = 50
    ss.staticSolver.numberOfLoadSteps = 1
    ss.staticSolver.adaptiveStep = True
    ss.staticSolver.verboseMode = 0
    return ss


def dynamic_settings(cfg: PigConfig, solution_path: str | None = None) -> exu.SimulationSettings:
    """Settings of the dynamic solve from ``cfg.solver``; a solution file is written to ``solution_path``."""
    sol = cfg.solver
    ss = _silent_settings(sol)
    if solution_path is not None:
        _solution_file_settings(ss, cfg, solution_path)
    ti = ss.timeIntegration
    ti.endTime = sol.end_time
    ti.numberOfSteps = max(1, round(sol.end_time / sol.step))
    ti.verboseMode = 0
    ti.newton.useModifiedNewton = True
    ti.newton.relativeTolerance = sol.newton_relative_tolerance
    ti.newton.absoluteTolerance = sol.newton_absolute_tolerance
    ti.newton.modifiedNewtonContractivity = sol.newton_contractivity
    ti.generalizedAlpha.spectralRadius = sol.spectral_radius
    ti.generalizedAlpha.computeInitialAccelerations = True
    # contact switching must converge like every other step, not be waved through
    ti.discontinuous.ignoreMaxIterations = False
    ss.solution.sensors.writePeriod = sol.output_step if sol.output_step > 0 else sol.step
    return ss


def _solution_file_settings(ss: exu.SimulationSettings, cfg: PigConfig, path: str) -> None:
    """Binary solution file of the position coordinates only (all a replay needs), in doubles."""
    f = ss.solution.file
    f.write = True
    f.binary = True
    f.name = path
    f.writePeriod = cfg.output.solution_write_period if cfg.output.solution_write_period > 0 else cfg.solver.step
    f.writeInitialValues = True
    f.export.velocities = False
    f.export.accelerations = False
    f.export.algebraicCoordinates = False
    f.export.dataCoordinates = False
    f.export.ODE1Velocities = False
    ss.outputPrecision = 16


def _silent_settings(sol: SolverConfig) -> exu.SimulationSettings:
    # Exudyn prints a failed solve's banner ("STATIC SOLVER FAILED ... use showHints=True") to
    # stdout; the failure reaches the user as a SimulationError, so Exudyn's console stays off
    exu.config.printToConsole = False
    ss = exu.SimulationSettings()
    ss.linearSolver.solverType = LINEAR_SOLVERS[sol.linear_solver]
    ss.show.computationTime = False
    ss.show.statistics = False
    ss.solution.file.write = False
    ss.solution.file.writeInitialValues = True
    return ss


class SteppedSolve:
    """Exudyn's implicit solver (``solver.type``) advanced one :class:`StepSegment` at a time.

    One ``InitializeSolver`` (initial accelerations, output storage), then one ``SolveSteps`` per
    segment with that segment's end time and maximum step - Exudyn still halves a step where Newton
    fails and grows it back to the segment's step - and ``FinalizeSolver`` at the end. Sensor data
    stored internally are appended across the segments (each time once: the initial values are
    written by the first segment only).

    Parameters
    ----------
    mbs : exudyn.MainSystem
        Assembled system at its initial state.
    cfg : PigConfig
    settings : exudyn.SimulationSettings
        From :func:`dynamic_settings`; its end time and step are replaced per segment.
    """

    def __init__(self, mbs: exu.MainSystem, cfg: PigConfig, settings: exu.SimulationSettings):
        self.mbs, self.settings = mbs, settings
        self.solver = exu.MainSolverImplicitSecondOrder()
        ti = settings.timeIntegration
        ti.solverType = DYNAMIC_SOLVERS[cfg.solver.type]
        if cfg.solver.type == "trapezoidal":  # what SolveDynamic does for TrapezoidalIndex2
            ti.generalizedAlpha.useNewmark = True
            ti.generalizedAlpha.useIndex2Constraints = True
        self._write_initial = settings.solution.file.writeInitialValues
        self._initialised = False
        self._steps = 0
        mbs.sys["dynamicSolver"] = self.solver

    def advance(self, segment: StepSegment) -> None:
        """Solve from the current time to ``segment.end_s`` with steps of at most ``segment.step_s``.

        Raises
        ------
        exudyn.ExudynError
            Newton failed even at the minimum step (or a user function raised).
        """
        it = self.solver.it
        if not self._initialised:
            ti = self.settings.timeIntegration
            ti.startTime, ti.endTime, ti.numberOfSteps = segment.start_s, segment.end_s, segment.steps
            self.solver.InitializeSolver(self.mbs, self.settings)
            self._initialised = True
        else:
            self.settings.solution.file.writeInitialValues = False  # this time was written as the last segment's end
        it.startTime, it.endTime, it.maxStepSize = segment.start_s, segment.end_s, segment.step_s
        if not self.solver.SolveSteps(self.mbs, self.settings):
            raise exu.ExudynError(
                f"dynamic solve failed at t = {it.currentTime:.6g} s: Newton did not converge at the minimum step"
            )
        self._steps += it.currentStepIndex - 1  # SolveSteps counts from 1 and ends one past its last step

    @property
    def time(self) -> float:
        """Simulated time reached [s]."""
        return float(self.solver.it.currentTime)

    def finish(self) -> None:
        """Close the solve (files, statistics); the settings get their initial-value flag back."""
        self.solver.FinalizeSolver(self.mbs, self.settings)
        self.settings.solution.file.writeInitialValues = self._write_initial

    def statistics(self, wall_time_s: float) -> SolverStatistics:
        """Counters of all segments (``steps`` counted like a single solve's, i.e. plus the initial step)."""
        it = self.solver.it
        return SolverStatistics(
            wall_time_s=wall_time_s,
            steps=self._steps + 1,
            newton_iterations=int(it.newtonStepsCount),
            jacobian_updates=int(it.newtonJacobiCount),
            rejected_steps=int(it.rejectedAutomaticStepSizeSteps),
        )
