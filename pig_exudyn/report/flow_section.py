"""The study report's section on the medium's push, for studies with flow-driven cases (``drive.mode: flow``).

A case is flow-driven when its series holds finite face pressures
(:func:`pig_exudyn.analysis.speed.has_flow_columns`); a study without one gets no such section,
no figure and no table, and its report is unchanged. The section holds:

* per group of cases with the same medium (``flow.medium``; a gas column answers a weld with a
  pressure change some hundred times smaller than a water column), the face pressures and the flow
  force around each disc's bead contact (the weld-event panels of the accelerations,
  :func:`pig_exudyn.report.plots.weld_event_figure`);
* the whole run: the pressure difference across the PIG and its speed;
* the table "Drive force at the welds" (:mod:`pig_exudyn.analysis.flow_pulse`): steady force,
  the pulse's peak, its time from contact, its half-height duration, its triangle R² and the first
  spectral peak of ``F - F0``;
* the speed metrics per case (:mod:`pig_exudyn.analysis.speed`).

Figures are written beside the others with key ``"flow"`` in the figure index.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import style
from matplotlib.figure import Figure

from pig_exudyn.analysis.case_analysis import CaseAnalysis, ReportOptions
from pig_exudyn.analysis.flow_pulse import DriveForcePulses, drive_force_pulses
from pig_exudyn.analysis.speed import PRESSURE_COLUMNS, VELOCITY_COLUMN, has_flow_columns, pressure_difference
from pig_exudyn.report import plots
from pig_exudyn.report.tables import Table
from pig_exudyn.results.formatting import format_value
from pig_exudyn.results.summary import DISCS

FLOW_KEY = "flow"  #: figure-index key of this section's figures
FORCE_COLUMN = "flow_force_n"  #: [N] the pressure force on the body, forward positive
KPA = 1e-3  #: Pa -> kPa
#: the flow-event panels reach this many weld windows (ReportOptions.weld_window_s) either side of a contact:
#: the medium's answer outlasts the bead contact
WINDOW_FACTOR = 2.0
#: (title, unit, reader) of the rows of the flow-event figure: the change from t = 0 of each signal
EVENT_ROWS = (
    (
        "rear-face pressure change, p_up - p_up(0)",
        "kPa",
        lambda s: KPA * (s[PRESSURE_COLUMNS[0]] - s[PRESSURE_COLUMNS[0]][0]),
    ),
    (
        "front-face pressure change, p_down - p_down(0)",
        "kPa",
        lambda s: KPA * (s[PRESSURE_COLUMNS[1]] - s[PRESSURE_COLUMNS[1]][0]),
    ),
    ("flow force change, F - F0", "N", lambda s: s[FORCE_COLUMN] - s[FORCE_COLUMN][0]),
)
TRIANGLE_TEXT = (
    "Triangle R²: the coefficient of determination 1 - SS_res / SS_tot of the best-fitting triangle "
    "(zero outside its base, rising linearly to its apex and falling linearly back; start, apex time, end "
    "and height fitted by least squares) of F - F0 around the pulse: three of its half-height durations "
    "either side of its peak (a base of six; an exact triangle's base is two); 1: an exact "
    "triangle, a half-sine pulse in a window three of its widths long gives 0.988. Symmetric: the apex "
    "held halfway between start and end; free: the apex anywhere between them."
)


def flow_cases(cases: Sequence[CaseAnalysis]) -> list[CaseAnalysis]:
    """The flow-driven cases among ``cases``.

    A case is flow-driven if its series holds finite face pressures and the flow force and its entry
    says ``drive.mode: flow``; an entry that does not list ``drive.mode`` (an older folder) counts if
    the rear-face pressure is positive somewhere (a series of zeros is no medium's push).

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        The analysed cases of a study.

    Returns
    -------
    list of CaseAnalysis
        In study order; empty for a study without the flow drive.
    """
    return [c for c in cases if _flow_driven(c)]


def _flow_driven(case: CaseAnalysis) -> bool:
    """Whether one case is flow-driven (see :func:`flow_cases`)."""
    if not (has_flow_columns(case.series) and case.series.has(FORCE_COLUMN)):
        return False
    mode = case.entry.parameter("drive.mode")
    return mode == "flow" if mode is not None else bool(np.any(case.series[PRESSURE_COLUMNS[0]] > 0.0))


def _contact(case: CaseAnalysis, disc: str) -> float | None:
    """[s] the bead contact of ``disc`` ("front", "rear") from the case's summary entry."""
    return case.entry.metrics.weld_time_s(disc) if case.entry.metrics is not None else None


def case_pulses(case: CaseAnalysis, options: ReportOptions) -> DriveForcePulses | None:
    """The drive force pulses of a flow-driven case (:func:`pig_exudyn.analysis.flow_pulse.drive_force_pulses`).

    Parameters
    ----------
    case : CaseAnalysis
        An analysed flow-driven case: its series, event windows and contact times.
    options : ReportOptions
        ``fundamental_rel_height`` sets the first spectral peak's threshold.

    Returns
    -------
    DriveForcePulses or None
        None for a case without the flow force.
    """
    contacts = {f"{disc} disc": t for disc in DISCS if (t := _contact(case, disc)) is not None}
    return drive_force_pulses(case.series, contacts, case.windows, rel_height=options.fundamental_rel_height)


def medium_groups(cases: Sequence[CaseAnalysis]) -> dict[str, list[CaseAnalysis]]:
    """The cases grouped by their ``flow.medium`` (one group "all cases" if the study does not vary it).

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        Flow-driven cases.

    Returns
    -------
    dict
        Medium name -> its cases, in order of first appearance.
    """
    groups: dict[str, list[CaseAnalysis]] = {}
    for case in cases:
        groups.setdefault(str(case.entry.parameter("flow.medium", "all cases")), []).append(case)
    return groups


# ---------------------------------------------------------------- figures


def _event_panels(cases: Sequence[CaseAnalysis], window_s: float) -> list[list[plots.EventPanel]]:
    """Rows of :data:`EVENT_ROWS`, a panel per disc, every case's trace around that disc's contact."""
    rows = []
    for title, unit, read in EVENT_ROWS:
        panels = []
        for disc in DISCS:
            traces = []
            for case in cases:
                contact = _contact(case, disc)
                if contact is None:
                    continue
                keep = np.abs(case.series.time - contact) <= window_s
                values = read(case.series)[keep]
                traces.append(plots.EventTrace(case.name, 1e3 * (case.series.time[keep] - contact), values))
            if traces:
                panels.append(plots.EventPanel(f"{title}: {disc} disc", f"[{unit}]", tuple(traces)))
        if panels:
            rows.append(panels)
    return rows


def record_figure(groups: Mapping[str, Sequence[CaseAnalysis]]) -> Figure:
    """The whole run of every flow-driven case: pressure difference across the PIG and speed; a column per medium.

    Parameters
    ----------
    groups : mapping
        Medium -> its cases (:func:`medium_groups`).

    Returns
    -------
    Figure
        Two rows (pressure difference [kPa], axial speed [m/s]) against time [s]; dotted lines in each
        case's colour at its bead contacts.
    """
    with style.context(plots.REPORT_STYLE):
        cols = max(1, len(groups))
        fig = Figure(figsize=(min(11.0, 3.0 + 4.0 * cols), 4.6), layout="constrained")
        axes = fig.subplots(2, cols, squeeze=False, sharex=True)
        for c, (medium, cases) in enumerate(groups.items()):
            top, bottom = axes[0][c], axes[1][c]
            for i, case in enumerate(cases):
                colour, t = f"C{i % 10}", case.series.time
                top.plot(t, KPA * pressure_difference(case.series), color=colour, lw=0.8, label=case.name)
                bottom.plot(t, case.series[VELOCITY_COLUMN], color=colour, lw=0.8)
                for disc in DISCS:
                    if (contact := _contact(case, disc)) is not None:
                        for ax in (top, bottom):
                            ax.axvline(contact, color=colour, ls=":", lw=0.6)
            top.set_title(f"{medium}: pressure difference across the PIG", loc="left", fontsize=7.5)
            bottom.set_title(f"{medium}: axial speed", loc="left", fontsize=7.5)
            top.set_ylabel("p_up - p_down [kPa]")
            bottom.set_ylabel("speed [m/s]")
            bottom.set_xlabel("time [s]")
            top.legend(fontsize=6, frameon=False)
        fig.suptitle("The medium's push over the whole run (dotted: peak bead forces)", fontsize=9)
    return fig


def write_flow_figures(
    cases: Sequence[CaseAnalysis], folder: Path, options: ReportOptions, writer: plots.FigureWriter | None = None
) -> list[dict[str, str]]:
    """The section's figures as PNG in ``folder``: per medium the weld passages, then the whole run.

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        The study's analysed cases (those not flow-driven are skipped).
    folder : Path
        The report's figure folder.
    options : ReportOptions
        Weld window, resolution.
    writer : FigureWriter, optional
        Draws the figures (:class:`~pig_exudyn.report.plots.FigureWriter`; default: here, one by one).

    Returns
    -------
    list of dict
        ``{path, caption, key}`` (key :data:`FLOW_KEY`, path relative to the folder's parent); empty
        without flow-driven cases.
    """
    flow = flow_cases(cases)
    if not flow:
        return []
    writer = writer or plots.FigureWriter(workers=1)
    groups = medium_groups(flow)
    window_s = WINDOW_FACTOR * options.weld_window_s
    window_ms = 1e3 * window_s
    written = []
    for n, (medium, members) in enumerate(groups.items()):
        rows = _event_panels(members, window_s)
        if not rows:
            continue
        path = writer.draw(
            folder / f"flow_welds_{n}.png",
            options.dpi,
            plots.weld_event_figure,
            rows,
            f"The medium's push at the welds, {medium}",
            window_ms=window_ms,
        )
        written.append(
            {
                "path": f"{folder.name}/{path.name}",
                "key": FLOW_KEY,
                "caption": f"{medium}: change from t = 0 of the rear-face (upstream) and front-face (downstream) "
                f"pressure [kPa] and of the pressure force on the PIG, F - F0 [N, forward positive], "
                f"±{window_ms:g} ms around each disc's peak bead force (time 0), step resolution, cases overlaid.",
            }
        )
    path = writer.draw(folder / "flow_record.png", options.dpi, record_figure, groups)
    written.append(
        {
            "path": f"{folder.name}/{path.name}",
            "key": FLOW_KEY,
            "caption": "Pressure difference across the PIG, upstream (rear face) minus downstream (front face) "
            "[kPa], and its axial speed [m/s] over the whole run, a column per medium; dotted: the discs' "
            "peak bead forces.",
        }
    )
    return written


# ---------------------------------------------------------------- tables


def pulse_table(pulses: Mapping[str, DriveForcePulses]) -> Table:
    """The table "Drive force at the welds": a row per case and disc.

    Parameters
    ----------
    pulses : mapping
        Case name -> its :class:`~pig_exudyn.analysis.flow_pulse.DriveForcePulses`.

    Returns
    -------
    Table
        Columns: case, disc, F0 [N], peak of F - F0 [N], its time from contact [ms], half-height
        duration [ms], triangle R² (symmetric, free), the first spectral peak of F - F0 [Hz] and its
        amplitude [N] (over the whole run, so the same in both rows of a case).
    """
    columns = [
        "case",
        "disc",
        "F0 [N]",
        "peak F - F0 [N]",
        "peak time from contact [ms]",
        "duration at half height [ms]",
        "triangle R², symmetric [-]",
        "triangle R², free [-]",
        "first spectral peak [Hz]",
        "its amplitude [N]",
    ]
    rows, resolution = [], set()
    for name, result in pulses.items():
        resolution.add(result.resolution_hz)
        for event, p in result.pulses.items():
            r2 = [None if fit is None else fit.r_squared for fit in (p.triangle, p.free_triangle)]
            rows.append(
                [name, event, result.steady_force_n, p.peak_n, p.peak_time_ms, p.half_height_ms, *r2]
                + [result.first_peak_hz, result.first_peak_n]
            )
    steps = ", ".join(str(format_value(r)) for r in sorted(resolution))
    note = (
        "F: the pressure force on the PIG (flow_force_n, forward positive); F0 its value at t = 0, the push "
        "of steady sliding. Peak: the sample of F - F0 of largest magnitude in the disc's passage window, "
        "signed; its time from the disc's bead contact; duration: between the crossings of half the peak "
        "either side of it (— if the pulse does not fall to half within the window). "
        + TRIANGLE_TEXT
        + " First spectral peak: the lowest local maximum of the amplitude spectrum of F - F0 over the whole "
        f"run (mean removed, no window) reaching the report's fundamental_rel_height of its maximum; "
        f"resolution {steps} Hz (— if none); for two equal pulses dt apart it lies at 1 / dt (the paper's "
        "Fig. 5a drive force: two triangular pulses, first peak at 7.9 Hz)."
    )
    return Table("Drive force at the welds", columns, rows, note, keys=2)


def speed_table(cases: Sequence[CaseAnalysis]) -> Table:
    """The speed metrics of each flow-driven case over its whole run (:func:`pig_exudyn.analysis.speed.speed_metrics`).

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        Flow-driven cases (their :attr:`CaseAnalysis.speed`).

    Returns
    -------
    Table
        Speed excursion ratio [-], least speed [m/s], time below half speed [ms], stalled, time held
        [ms], recovery distance [m], largest pressure difference [kPa].
    """
    columns = [
        "case",
        "speed excursion ratio [-]",
        "least speed [m/s]",
        "time below half speed [ms]",
        "stalled",
        "time held [ms]",
        "recovery distance [m]",
        "largest pressure difference [kPa]",
    ]

    def scaled(value: Any, scale: float) -> Any:
        return value * scale if isinstance(value, (int, float)) and not isinstance(value, bool) else value

    rows = []
    for case in cases:
        s = case.speed
        rows.append(
            [
                case.name,
                s.get("speed_excursion_ratio"),
                s.get("min_speed_m_s"),
                scaled(s.get("time_below_half_speed_s"), 1e3),
                s.get("stalled"),
                scaled(s.get("time_held_s"), 1e3),
                s.get("recovery_distance_m"),
                scaled(s.get("largest_pressure_difference_pa"), KPA),
            ]
        )
    note = (
        "Over the whole run, against the steady speed (drive.velocity). Speed excursion ratio: largest speed "
        "over the steady speed; stalled: below 1 % of the steady speed for over 10 ms; time held: how long the "
        "stall lasted (to the record end if it never restarted); recovery distance: travel from the restart "
        "(without a stall: from the lowest speed) until the speed stays within 5 % of the steady speed (— if it "
        "does not settle before the record ends). Per passage the same keys, prefixed front_disc_ and "
        "rear_disc_, are in summary.json."
    )
    return Table("Speed through the welds", columns, rows, note)


def flow_context(
    cases: Sequence[CaseAnalysis], figures: Sequence[Mapping[str, str]], options: ReportOptions
) -> dict[str, Any] | None:
    """What the templates render of the section; None for a study without flow-driven cases.

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        The study's analysed cases.
    figures : sequence of dict
        The report's figures (those of key :data:`FLOW_KEY` are the section's).
    options : ReportOptions
        The report options.

    Returns
    -------
    dict or None
        ``figures``, ``tables`` and ``notes``; None if there is neither a flow-driven case nor a
        flow figure (a rebuilt report without series keeps the figures, its tables are left out).
    """
    flow = flow_cases(cases)
    shown = [f for f in figures if f.get("key") == FLOW_KEY]
    if not flow and not shown:
        return None
    notes = []
    if not flow:
        notes.append("no flow-driven case's time series is in this folder: the tables are left out")
    pulses = {c.name: p for c in flow if (p := case_pulses(c, options)) is not None}
    tables = []
    if pulses and any(p.pulses for p in pulses.values()):
        tables.append(pulse_table(pulses))
    elif flow:
        notes.append("no disc reached the bead in any flow-driven case: no drive force pulse to read")
    if flow:
        tables.append(speed_table(flow))
    if flow and not any(f["path"].split("/")[-1].startswith("flow_welds") for f in shown):
        notes.append("no disc reached the bead: the weld-passage figure is left out")
    return {"figures": shown, "tables": tables, "notes": notes}
