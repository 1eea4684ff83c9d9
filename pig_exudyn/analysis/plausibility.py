"""Is a solved case's result physical? Flags for a case that ran "ok" but whose result means little.

A solve can end without error and still give a result nobody should quote: the PIG bounced off the
weld and ran backwards (a bead it cannot climb), or the run stored too few rows for its peaks and
spectra to mean anything. :func:`result_flags` names such results, each flag a code and a reason
(``"reversed: ..."``); :func:`assess_result` puts them into the case's summary entry under
``flags`` (and the configuration's warnings under ``warnings``), so the summary, the report and the
terminal say so instead of a plain "ok"; :func:`missed_weld` records a run that ended before a disc
passed the weld (``missed_weld``), which the reports leave out. Pure: numbers in, strings out.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.weld_reach import weld_reach
from pig_exudyn.results.summary import CaseSummary

MIN_SAMPLES = 100  #: fewest stored rows whose peaks and spectra are quoted without a flag
REVERSAL_SPEED = 1e-3  #: [m/s] an axial velocity below minus this is the PIG running backwards
FLAGS = ("reversed", "few_samples", "not_finite")  #: the codes a flag starts with


def stored_rows(entry: CaseSummary, config: PigConfig) -> int | None:
    """[-] rows the case's time series holds: one per output step (every step if 0), at most one per step taken.

    None if the entry has no solver statistics (a failed case).
    """
    if entry.statistics is None:
        return None
    steps = int(entry.statistics.steps)
    if config.solver.output_step <= 0:
        return steps + 1
    return min(steps + 1, math.floor(config.solver.end_time / config.solver.output_step + 1e-9) + 1)


def result_flags(entry: CaseSummary, config: PigConfig, rows: int | None = None) -> list[str]:
    """The flags of an ok case's result (empty when nothing is wrong, or the case failed).

    Parameters
    ----------
    entry : CaseSummary
        The case's summary entry, with its metrics and solver statistics.
    config : PigConfig
        The case's resolved configuration.
    rows : int, optional
        Rows of the case's time series; default: :func:`stored_rows`.

    Returns
    -------
    list of str
        ``"<code>: <reason>"``, codes from :data:`FLAGS`.
    """
    if not entry.ok or entry.metrics is None:
        return []
    flags = []
    lowest = entry.metrics.min_axial_velocity_m_s
    if lowest is not None and lowest < -REVERSAL_SPEED:
        flags.append(
            f"reversed: the PIG ran backwards (lowest axial velocity {lowest:.3g} m/s); it did not pass the "
            "weld as a pig does, its peaks are not those of a passage"
        )
    rows = stored_rows(entry, config) if rows is None else rows
    if rows is not None and rows < MIN_SAMPLES:
        flags.append(
            f"few_samples: the time series holds {rows} rows, fewer than {MIN_SAMPLES}; its peaks and spectra "
            "mean little (lower solver.output_step)"
        )
    bad = [key for key, value in entry.metrics.peaks.items() if value is not None and not math.isfinite(float(value))]
    if bad:
        flags.append(f"not_finite: {', '.join(bad)} not finite")
    return flags


def assess_result(entry: CaseSummary, config: PigConfig, config_warnings: Sequence[str] = ()) -> CaseSummary:
    """Return ``entry`` with its :func:`result_flags` under ``flags`` and ``config_warnings`` added to ``warnings``.

    The keys are written only when there is something to say, so summaries stay as before otherwise.

    Parameters
    ----------
    entry : CaseSummary
        The case's summary entry.
    config : PigConfig
        The case's configuration.
    config_warnings : sequence of str
        Warnings on the configuration (e.g. outside the converged coverage).

    Returns
    -------
    CaseSummary
        ``entry`` itself when nothing is added, else a copy.
    """
    extra = dict(entry.extra)
    warnings = [*config_warnings, *(w for w in extra.get("warnings") or () if w not in config_warnings)]
    if warnings:
        extra["warnings"] = warnings
    flags = result_flags(entry, config)
    if flags:
        extra["flags"] = flags
    return dataclasses.replace(entry, extra=extra) if extra != entry.extra else entry


def missed_weld(entry: CaseSummary, config: PigConfig) -> CaseSummary:
    """Return ``entry`` with what its run missed of the weld: ``missed_weld`` and a warning (ok cases only).

    A run too short for a disc (:func:`pig_exudyn.config.weld_reach.weld_reach`) was warned about
    before it ran (the case's config warnings); it is recorded under ``missed_weld``
    (:meth:`~pig_exudyn.config.weld_reach.WeldReach.record`) so that reports leave it out. A disc
    that should have passed by the end at ``drive.velocity`` but never touched the bead is judged by
    the body's lowest axial velocity: a PIG that kept moving forward was slower than
    ``drive.velocity`` (a flow drive) and the run too short for it - recorded too, without an end
    time (the speed it would keep is not known); one that stopped or ran back did so before the bead,
    a result - a warning only.

    Parameters
    ----------
    entry : CaseSummary
        The case's summary entry (its metrics give the observed weld times; without metrics none is judged).
    config : PigConfig
        The case's configuration.

    Returns
    -------
    CaseSummary
        ``entry`` itself when nothing is added, else a copy.
    """
    if not entry.ok:
        return entry
    reach = weld_reach(config)
    extra = {**entry.extra, "missed_weld": reach.record()} if reach.kind else dict(entry.extra)
    metrics = entry.metrics
    unseen = [
        d for d in reach.discs if d.state == "passes" and metrics is not None and metrics.weld_time_s(d.disc) is None
    ]
    if unseen:
        lowest = metrics.min_axial_velocity_m_s
        moving = lowest is not None and lowest > REVERSAL_SPEED
        warning = _unseen_warning(unseen, reach, lowest, moving)
        extra["warnings"] = [*extra.get("warnings", ()), warning]
        if moving and not reach.kind:
            met = [d.disc for d in reach.discs if metrics.weld_time_s(d.disc) is not None]
            kind = "rear" if met else "none"  # the front disc comes first
            extra["missed_weld"] = {
                "kind": kind,
                "discs": [d.disc for d in unseen],
                "end_time_s": reach.end_time_s,
                "needed_end_time_s": None,
                "message": warning,
            }
    return dataclasses.replace(entry, extra=extra) if extra != entry.extra else entry


def _unseen_warning(unseen: Sequence, reach, lowest: float | None, moving: bool) -> str:
    """The warning of discs predicted to pass at ``drive.velocity`` that never touched the bead."""
    discs = " and ".join(d.disc for d in unseen) + (" discs" if len(unseen) > 1 else " disc")
    when = " and ".join(f"{d.enter_s:.3g} s" for d in unseen)
    head = (
        f"the {discs} never met the weld, though at drive.velocity {reach.velocity:g} m/s it would have at "
        f"{when}, before the run ended at {reach.end_time_s:g} s"
    )
    if moving:
        return (
            f"{head}: the PIG kept moving (lowest axial velocity {lowest:.3g} m/s) but slower than drive.velocity; "
            "lengthen solver.end_time"
        )
    return f"{head}: the PIG slowed or stopped before the bead"
