"""The numerical checks of a line run, before its numbers are reported.

* The reduced line's flow grid: the line run again on cells half as long (``line.cell_length / 2``);
  the arrival time and every feature's entry speed and front pressure compared.
* The passages' step: :data:`STEP_CHECKS` passages (those of the largest axial peaks) run again at half
  ``solver.step`` and half ``solver.coarse_step`` (``<case>/passages_half_step/``); their peaks and
  lift-off durations compared.

Both go to ``line_summary.json`` under ``convergence``, each with its largest relative change.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pig_exudyn.analysis.line_compare import relative_difference
from pig_exudyn.analysis.line_readings import PEAK_KEYS
from pig_exudyn.flow.line_model import LineHistory
from pig_exudyn.results.summary import StudySummary

STEP_CHECKS = 2  #: passages run again at half the step


def grid_check(coarse: LineHistory, fine: LineHistory, cell_length: float) -> dict[str, Any]:
    """The reduced line on two flow grids: the largest relative change of what the line reports.

    Parameters
    ----------
    coarse, fine : LineHistory
        The line at ``cell_length`` and at half of it.
    cell_length : float
        [m] the reported grid's cells.

    Returns
    -------
    dict
        ``cell_length_m``, ``arrival_time_change`` [-], ``entry_speed_change`` [-] and
        ``entry_pressure_change`` [-] (the largest over the features).
    """
    old = {c.index: c for c in coarse.crossings}
    speeds = [
        relative_difference(c.entry_speed_m_s, old[c.index].entry_speed_m_s) for c in fine.crossings if c.index in old
    ]
    pressures = [
        relative_difference(c.entry_pressure_front_pa, old[c.index].entry_pressure_front_pa)
        for c in fine.crossings
        if c.index in old
    ]
    return {
        "cell_length_m": cell_length,
        "half_cell_length_m": 0.5 * cell_length,
        "arrival_time_change": relative_difference(fine.arrival_time_s, coarse.arrival_time_s),
        "entry_speed_change": max(speeds, default=math.nan),
        "entry_pressure_change": max(pressures, default=math.nan),
    }


def step_check_cases(passages: StudySummary, chosen: int = STEP_CHECKS) -> list[str]:
    """The passages to run again at half the step: those of the largest axial peaks, and every listed
    feature's (a dent, a bore step: each one of a kind, its peaks no girth weld's)."""
    ok = [e for e in passages.cases if e.ok and e.value("peak_axial_acc_com_g") is not None]
    ok.sort(key=lambda e: -float(e.value("peak_axial_acc_com_g")))
    largest = [e.name for e in ok[:chosen]]
    return largest + [e.name for e in ok if not e.name.endswith("girth_weld") and e.name not in largest]


def halved_steps(config) -> dict[str, float]:
    """The overrides of a passage at half its steps (the fine and the coarse one)."""
    return {"solver.step": 0.5 * config.solver.step, "solver.coarse_step": 0.5 * config.solver.coarse_step}


def step_check(
    base: StudySummary,
    halved: StudySummary,
    liftoff: Callable[[str, str], float],
) -> dict[str, Any]:
    """The passages at half the step against the same passages at the step.

    Parameters
    ----------
    base, halved : StudySummary
        The passages, and the checked ones at half the step (same case names).
    liftoff : callable
        ``liftoff(study, case)`` -> the passage's lift-off duration [s] (``study``: "base" or "halved").

    Returns
    -------
    dict
        ``passages`` (the names), per peak key its largest relative change, and ``liftoff_duration_change``.
    """
    names = [e.name for e in halved.cases if e.ok and base.case(e.name) is not None]
    result: dict[str, Any] = {"passages": names}
    for key in PEAK_KEYS:
        changes = [relative_difference(halved.case(n).value(key), base.case(n).value(key)) for n in names]
        result[f"{key}_change"] = max(changes, default=math.nan)
    durations = [relative_difference(liftoff("halved", n), liftoff("base", n)) for n in names]
    result["liftoff_duration_change"] = max(durations, default=math.nan)
    return result


def half_step_folder(folder: Path) -> Path:
    """Where a line case's half-step passages go."""
    return folder / "passages_half_step"
