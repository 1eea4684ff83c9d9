"""Run one case: the preloaded system (:mod:`pig_exudyn.simulate.preload`), the dynamic solve, the time series."""
from __future__ import annotations

import time
from typing import Callable

import exudyn as exu
import numpy as np

from pig_exudyn.config.specs import PigConfig
from pig_exudyn.errors import SimulationError
from pig_exudyn.results.records import CaseResult
from pig_exudyn.simulate.extract import ENERGY_COLUMNS, collect_time_series
from pig_exudyn.simulate.preload import preloaded_system
from pig_exudyn.simulate.solver import dynamic_settings, solve_dynamic, solver_statistics

ProgressCallback = Callable[[float], None]  #: called with the fraction of simulated time done


def run_case(cfg: PigConfig, name: str = "case", progress: ProgressCallback | None = None,
             solution_path: str | None = None) -> CaseResult:
    """Build, preload and solve one case; return its time series and statistics.

    With ``solution_path`` an Exudyn solution file is written there (see ``output.*`` keys);
    :func:`pig_exudyn.model.builder.build_pig_system` on the same configuration rebuilds the system it fits.

    Raises
    ------
    SimulationError
        The preload or dynamic solve failed, or a result is not finite.
    """
    system, steady = preloaded_system(cfg)
    settings = dynamic_settings(cfg, solution_path)
    if progress is not None:
        _attach_progress(system.mbs, cfg.solver.end_time, progress)
    start = time.perf_counter()
    try:
        solve_dynamic(system.mbs, cfg, settings)
    except exu.ExudynError as exc:
        raise SimulationError(f"dynamic solve ({cfg.solver.type}) failed: {exc}") from None
    stats = solver_statistics(system.mbs, time.perf_counter() - start)
    series = collect_time_series(system)
    unrecorded = () if cfg.output.energy else ENERGY_COLUMNS  # NaN by contract
    bad = [column for column, values in series.columns.items()
           if column not in unrecorded and not np.all(np.isfinite(values))]
    if bad:
        raise SimulationError(f"non-finite values in {', '.join(bad)}")
    return CaseResult(name, cfg, steady, stats, series)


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
