"""Run one case: the preloaded system (:mod:`pig_exudyn.simulate.preload`), the dynamic solve, the time series.

The dynamic solve follows the step schedule of ``solver.schedule`` (:mod:`pig_exudyn.simulate.schedule`):
one step throughout, or fine steps over the weld passages and coarse steps elsewhere. With
``weld_windows`` the windows still ahead are predicted again from the state reached at the end of
each fine stretch, and a bead contact found outside the fine stretches is logged as a warning.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterator

import exudyn as exu
import numpy as np

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.results.records import CaseResult, SolverStatistics, SteadyState
from pig_exudyn.results.summary import DISCS
from pig_exudyn.results.timeseries import TimeSeries
from pig_exudyn.simulate.extract import ENERGY_COLUMNS, collect_time_series, weld_contact_now
from pig_exudyn.simulate.preload import preloaded_system
from pig_exudyn.simulate.schedule import StepSegment, fixed_segments, reprojected_windows, weld_window_segments
from pig_exudyn.simulate.solver import SteppedSolve, dynamic_settings

log = logging.getLogger("pig_exudyn")

ProgressCallback = Callable[[float], None]  #: called with the fraction of simulated time done


def run_case(
    cfg: PigConfig, name: str = "case", progress: ProgressCallback | None = None, solution_path: str | None = None
) -> CaseResult:
    """Build, preload and solve one case; return its time series and statistics.

    With ``solution_path`` an Exudyn solution file is written there (see ``output.*`` keys);
    :func:`pig_exudyn.model.builder.build_pig_system` on the same configuration rebuilds the system it fits.

    Parameters
    ----------
    cfg : PigConfig
        Resolved SI configuration, e.g. ``load_study(...).cases[0].config``.
    name : str
        Case name, carried into the result and into log messages.
    progress : callable, optional
        Called with the fraction of the simulated time done [-], from 0 to 1.
    solution_path : str, optional
        Where to write the Exudyn solution file; none is written when not given.

    Returns
    -------
    CaseResult
        The configuration, the preloaded steady state, the solver statistics and the time series
        (``series``, SI columns of :data:`pig_exudyn.results.timeseries.COLUMNS`).

    Raises
    ------
    SimulationError
        The preload or dynamic solve failed, or a result is not finite.
    """
    system, steady = preloaded_system(cfg)
    settings = dynamic_settings(cfg, solution_path)
    if progress is not None:
        _attach_progress(system.mbs, cfg.solver.end_time, progress)
    solved: list[StepSegment] = []
    try:
        stats = _solve_scheduled(system, steady, settings, solved)
    except exu.ExudynError as exc:
        raise SimulationError(f"dynamic solve ({cfg.solver.type}) failed: {exc}") from None
    series = collect_time_series(system)
    coarse = coarse_contact(series, solved, cfg.solver.step) if cfg.solver.schedule == "weld_windows" else None
    if coarse:
        log.warning("case %s: %s", name, coarse)
    unrecorded = () if cfg.output.energy else ENERGY_COLUMNS  # NaN by contract
    bad = [
        column
        for column, values in series.columns.items()
        if column not in unrecorded and not np.all(np.isfinite(values))
    ]
    if bad:
        raise SimulationError(f"non-finite values in {', '.join(bad)}")
    return CaseResult(name, cfg, steady, stats, series, (coarse,) if coarse else ())


def _solve_scheduled(
    system, steady: SteadyState, settings: exu.SimulationSettings, solved: list[StepSegment]
) -> SolverStatistics:
    """Advance Exudyn's solver through the schedule's segments; ``solved`` receives each segment done."""
    driver = SteppedSolve(system.mbs, system.config, settings)
    start = time.perf_counter()
    for segment in _schedule(system, steady, driver):
        driver.advance(segment)
        solved.append(segment)
    driver.finish()
    return driver.statistics(time.perf_counter() - start)


def _schedule(system, steady: SteadyState, driver: SteppedSolve) -> Iterator[StepSegment]:
    """The segments of ``solver.schedule``; weld_windows re-predicts the windows ahead after each fine stretch."""
    sol = system.config.solver
    if sol.schedule == "fixed":
        yield from fixed_segments(sol.end_time, sol.step)
        return
    velocity = system.config.drive.velocity
    # (disc, window) in the preload's time base: a body sliding on at `velocity`
    pending = list(zip(DISCS, steady.pulse_windows_s))
    plan = weld_window_segments(
        0.0,
        sol.end_time,
        steady.pulse_windows_s,
        sol.step,
        sol.coarse_step,
        sol.window_margin,
        lead_step=sol.outer_step,
        tail_step=sol.outer_step,
    )
    tracks_position = system.config.drive.mode == "velocity"
    look_again = False
    while plan:
        segment = plan.pop(0)
        yield segment
        if segment.end_s >= sol.end_time - 1e-12 or not (look_again or (plan and segment.step_s == sol.step)):
            continue
        travelled, velocity_now = _axial_motion(system)
        touching = weld_contact_now(system)
        # a window is done once the body has travelled past its end and the disc is off the bead, not when its
        # predicted time is over: a PIG slowed on a bead at low speed stays on it longer, its rods trailing
        pending = [(disc, w) for disc, w in pending if velocity * w[1] > travelled or touching[disc]]
        windows = [w for _, w in pending]
        ahead = reprojected_windows(windows, velocity, driver.time, travelled, velocity_now)
        ahead = [
            (a0, max(a1, driver.time + sol.coarse_step) if touching[disc] else a1)
            for (disc, _), (a0, a1) in zip(pending, ahead)
        ]
        if ahead and tracks_position:
            # a drive holding x_ref = v t pulls the body back onto the preload's clock (measured, 2 mm bead
            # at 1.5 m/s: the rear disc touched at its first prediction, 2.4 ms before the re-prediction)
            ahead = [(min(a[0], w[0]), max(a[1], w[1])) for a, w in zip(ahead, windows)]
        look_again = bool(pending) and not ahead  # halted or backing: no prediction, so look again soon
        if look_again:
            on_bead = any(touching.values()) or any(velocity * w[0] <= travelled for w in windows)
            plan = [
                StepSegment(
                    driver.time,
                    min(driver.time + sol.window_margin, sol.end_time),
                    sol.step if on_bead else sol.coarse_step,
                )
            ]
            continue
        plan = weld_window_segments(
            driver.time, sol.end_time, ahead, sol.step, sol.coarse_step, sol.window_margin, tail_step=sol.outer_step
        )


def _axial_motion(system) -> tuple[float, float]:
    """The body's axial displacement since t = 0 [m] and its axial velocity [m/s], now."""
    mbs, node = system.mbs, system.body_node
    displacement = mbs.GetNodeOutput(node, exu.OutputVariableType.Displacement)
    initial = mbs.GetNodeOutput(node, exu.OutputVariableType.Displacement, configuration=exu.ConfigurationType.Initial)
    velocity = mbs.GetNodeOutput(node, exu.OutputVariableType.Velocity)
    return float(displacement[0] - initial[0]), float(velocity[0])


def coarse_contact(series: TimeSeries, solved: list[StepSegment], fine_step: float) -> str | None:
    """A warning if the bead was touched where the schedule took coarse steps (its peaks would be off)."""
    touching = (series["weld_force_front_disc_n"] > 0.0) | (series["weld_force_rear_disc_n"] > 0.0)
    fine = np.zeros_like(touching)
    for segment in solved:
        if segment.step_s == fine_step:
            fine |= (series.time >= segment.start_s) & (series.time <= segment.end_s)
    outside = touching & ~fine
    if not outside.any():
        return None
    t = series.time[outside]
    return (
        f"bead contact at {t.min():.4g}-{t.max():.4g} s fell outside the fine-step windows; its peaks are "
        "not step-resolved (solver.schedule: fixed, or a wider solver.window_margin)"
    )


def _attach_progress(mbs: exu.MainSystem, end_time: float, progress: ProgressCallback, every: float = 0.02) -> None:
    """Report the simulated fraction every ``every`` of the run (one Python call per step)."""
    state = {"next": every}

    def pre_step(mbs_, t):
        fraction = t / end_time
        if fraction >= state["next"]:
            state["next"] = fraction + every
            progress(min(fraction, 1.0))
        return True

    mbs.SetPreStepUserFunction(pre_step)
