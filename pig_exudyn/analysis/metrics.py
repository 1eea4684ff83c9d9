"""The metric registry and the scalar results of a solved case.

:data:`PEAK_METRICS` is the one list of the summary's whole-record peaks: each names its time-series
column (SI), the unit it is quoted in (the paper's: accelerations in g, pitch in deg/s²), a label
and the conversion from SI. Analysis, report, comparison, claims and calibration all take the peak
names from here.

Every peak is read from the step-resolution series: the weld spike is narrow, and a coarser
sample under-reads it.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pig_exudyn.analysis.events import bead_contact, disc_event_windows, lift_off, peak_event
from pig_exudyn.analysis.filters import DEFAULT_FILTER, apply_filter, low_pass_filter
from pig_exudyn.analysis.speed import SPEED_METRICS, SpeedMetric, speed_metrics
from pig_exudyn.results.records import CaseResult
from pig_exudyn.results.summary import DISCS, CaseMetrics, CaseSummary
from pig_exudyn.results.timeseries import TimeSeries, tip_angle_deg, tip_columns

STANDARD_GRAVITY = 9.80665  #: [m/s^2] one g, for accelerations quoted in g
DEG_PER_RAD = 180.0 / math.pi  #: [deg/rad]


def si_to_g(value):
    """[m/s^2] -> [g]."""
    return value / STANDARD_GRAVITY


def rad_to_deg(value):
    """[rad/...] -> [deg/...]."""
    return value * DEG_PER_RAD


@dataclass(frozen=True)
class Metric:
    """A summary peak: its key, the time-series column it is read from, its unit and label."""

    key: str  #: summary key, e.g. ``peak_axial_acc_com_g``
    column: str  #: time-series column (SI), see :data:`pig_exudyn.results.timeseries.COLUMNS`
    unit: str  #: display unit ("g", "deg/s²")
    plain_unit: str  #: the same in ASCII ("deg/s^2"), for calibration files and their reports
    label: str  #: e.g. "Axial acceleration, centre of mass"
    from_si: Callable  #: SI value (or array) -> value in ``unit``

    @property
    def scale(self) -> float:
        """SI value * scale = value in :attr:`unit`."""
        return self.from_si(1.0)


PEAK_METRICS: tuple[Metric, ...] = (
    Metric("peak_axial_acc_com_g", "axial_acc_com_m_s2", "g", "g", "Axial acceleration, centre of mass", si_to_g),
    Metric(
        "peak_vertical_acc_com_g", "vertical_acc_com_m_s2", "g", "g", "Vertical acceleration, centre of mass", si_to_g
    ),
    Metric(
        "peak_pitch_acc_com_deg_s2",
        "pitch_acc_com_rad_s2",
        "deg/s²",
        "deg/s^2",
        "Pitch acceleration, centre of mass",
        rad_to_deg,
    ),
    Metric("peak_axial_acc_front_g", "axial_acc_front_m_s2", "g", "g", "Axial acceleration, front mark point", si_to_g),
    Metric(
        "peak_vertical_acc_front_g",
        "vertical_acc_front_m_s2",
        "g",
        "g",
        "Vertical acceleration, front mark point",
        si_to_g,
    ),
)
#: The body's motion, not its accelerations: what a designer reads beside them (not part of the
#: solver comparison's peaks, PEAK_KEYS; summaries from before these columns have no such peaks)
MOTION_METRICS: tuple[Metric, ...] = (
    Metric(
        "peak_pitch_angle_deg", "pitch_angle_rad", "deg", "deg", "Pitch angle, from the steady attitude", rad_to_deg
    ),
    Metric(
        "peak_vertical_displacement_mm",
        "vertical_displacement_m",
        "mm",
        "mm",
        "Vertical displacement, centre of mass",
        lambda value: value * 1e3,
    ),
)
METRIC_BY_KEY: dict[str, Metric] = {m.key: m for m in (*PEAK_METRICS, *MOTION_METRICS)}
PEAK_KEYS: tuple[str, ...] = tuple(m.key for m in PEAK_METRICS)
EVENT_MARGIN_S = 0.005  #: [s] a disc's event window opens this long before its weld contact (report default too)


def peak_abs(values: np.ndarray) -> float:
    """Return the largest magnitude of a signal; NaN for an empty one.

    Parameters
    ----------
    values : numpy.ndarray
        Samples [any unit].

    Returns
    -------
    float
        ``max(abs(values))`` [same unit].

    Examples
    --------
    >>> import numpy as np
    >>> peak_abs(np.array([0.5, -2.0, 1.0]))
    2.0
    """
    return float(np.max(np.abs(values))) if values.size else math.nan


def bead_peak_force_time(time: np.ndarray, weld_force: np.ndarray) -> float | None:
    """Return the time [s] at which a disc's bead normal force peaks; None if the disc never touched the bead.

    The peak comes some milliseconds after the first touch (:func:`pig_exudyn.analysis.events.bead_contact`
    gives both); it was called the "weld contact time" (:func:`weld_contact_time`, kept as its old name).

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s].
    weld_force : numpy.ndarray
        The disc's normal force on the weld bead [N].

    Returns
    -------
    float or None
        The time of the largest force [s].

    Examples
    --------
    >>> import numpy as np
    >>> bead_peak_force_time(np.array([0.0, 0.5, 1.0]), np.array([0.0, 3.0, 1.0]))
    0.5
    >>> bead_peak_force_time(np.array([0.0, 0.5]), np.zeros(2)) is None
    True
    """
    if weld_force.size == 0 or np.max(weld_force) <= 0.0:
        return None
    return float(time[int(np.argmax(weld_force))])


weld_contact_time = bead_peak_force_time  #: the old name of :func:`bead_peak_force_time`


def disc_bead_contact(series: TimeSeries, disc: str) -> dict[str, float]:
    """First touch [s], last touch [s] and peak normal force [N] of one disc on the weld bead.

    Parameters
    ----------
    series : TimeSeries
        The solved case's series in memory (with its ``weld_force_<disc>_disc_n`` column).
    disc : str
        ``"front"`` or ``"rear"``.

    Returns
    -------
    dict
        ``<disc>_disc_bead_first_touch_s``, ``..._last_touch_s`` and ``..._peak_force_n``; empty if the
        disc never touched the bead or the series has no such column.
    """
    column = f"weld_force_{disc}_disc_n"
    contact = bead_contact(series.time, series[column]) if series.has(column) else None
    if contact is None:
        return {}
    return {
        f"{disc}_disc_bead_first_touch_s": contact.first_touch_s,
        f"{disc}_disc_bead_last_touch_s": contact.last_touch_s,
        f"{disc}_disc_bead_peak_force_n": contact.peak_force_n,
    }


def pre_weld_mask(result: CaseResult, margin_s: float = 0.01) -> np.ndarray:
    """Samples of steady sliding: after the first 10 ms and before the front disc's weld window."""
    t = result.series.time
    first = result.steady.pulse_windows_s[0][0]
    return (t > margin_s) & (t < first - margin_s)


def disc_windows(metrics: CaseMetrics, end_s: float, margin_s: float = EVENT_MARGIN_S) -> dict[str, tuple]:
    """Disc event windows [s] from a case's bead peak-force times and predicted weld windows.

    Each disc's window opens ``margin_s`` before the earlier of its peak-force time and its predicted
    window (see :func:`pig_exudyn.analysis.events.disc_event_windows`).
    """
    starts = []
    for disc in DISCS:
        hit = metrics.weld_time_s(disc)
        window = metrics.predicted_window_s(disc) or [hit, hit]
        starts.append(None if hit is None else min(hit, window[0] if window[0] is not None else hit))
    return disc_event_windows(end_s, starts[0], starts[1], margin_s)


def event_peaks(series: TimeSeries, windows: dict[str, tuple], filter_name: str = DEFAULT_FILTER) -> dict:
    """|peak| and its time per disc event and metric, raw (step resolution) and through ``filter_name``.

    Returns
    -------
    dict
        The ``event_peaks`` record of :class:`~pig_exudyn.results.summary.CaseMetrics`.
    """
    time = series.time
    rate = 1.0 / float(np.median(np.diff(time)))
    flt = low_pass_filter(filter_name)
    metrics = [m for m in METRIC_BY_KEY.values() if series.has(m.column)]
    readings = {
        "raw": {m.key: m.from_si(series[m.column]) for m in metrics},
        flt.name: {m.key: m.from_si(apply_filter(series[m.column], rate, flt)) for m in metrics},
    }
    record = {}
    for event, (start, end) in windows.items():
        entry: dict = {"window_s": [float(start), float(end)]}
        for reading, values in readings.items():
            peaks = {}
            for key, signal in values.items():
                ev = peak_event(time, np.abs(signal), start, end)
                if ev is not None:
                    peaks[key], peaks[f"{key}_time_s"] = ev.max_value, ev.max_time_s
            entry[reading] = peaks
        record[event] = entry
    return record


def disc_lift_off(series: TimeSeries, disc: str) -> dict[str, float | int | tuple | None]:
    """First lift-off [s], longest lift-off [s], number of tips that lifted off, and which, of one disc's tips.

    ``<disc>_disc_lift_off_by_tip`` lists every tip that left the wall with its angle
    (:func:`pig_exudyn.results.timeseries.tip_angle_deg`), first lift-off, longest and total time off
    (:mod:`pig_exudyn.results.summary_values`). A ring disc's columns are its sectors
    (:mod:`pig_exudyn.results.timeseries`), so its numbers count sectors off the wall. Empty without
    tip columns (a series from before them).
    """
    columns = tip_columns(series.columns, disc)
    if not columns:
        return {}
    found = [lift_off(series.time, series[c]) for c in columns]
    lifted = [f for f in found if f.intervals]
    by_tip = tuple(
        {
            "tip": i,
            "angle_deg": tip_angle_deg(i, len(columns)),
            "first_s": f.first_s,
            "longest_s": f.longest_s,
            "total_s": float(sum(end - start for start, end in f.intervals)),
        }
        for i, f in enumerate(found)
        if f.intervals
    )
    return {
        f"{disc}_disc_lift_off_s": min((f.first_s for f in lifted), default=None),
        f"{disc}_disc_lift_off_duration_s": max((f.longest_s for f in lifted), default=None),
        f"{disc}_disc_lift_off_tips": len(lifted),
        f"{disc}_disc_lift_off_by_tip": by_tip,
    }


def motion_peaks(series: TimeSeries) -> dict[str, float]:
    """Whole-record peaks of :data:`MOTION_METRICS` whose columns the series holds."""
    return {m.key: m.from_si(peak_abs(series[m.column])) for m in MOTION_METRICS if series.has(m.column)}


def case_metrics(result: CaseResult) -> CaseMetrics:
    """Compute the per-case numbers of ``summary.json`` (SI, peaks in their metric's unit).

    Parameters
    ----------
    result : CaseResult
        A solved case: its time series, steady state and configuration.

    Returns
    -------
    CaseMetrics
        Peaks, each disc's bead contact (first touch, peak force and its time, last touch), predicted
        windows, energy balance, steady forces, lift-offs (per tip too) and event peaks.
    """
    s = result.series
    steady = pre_weld_mask(result)
    mu = result.config.contact.mu_dynamic
    normal_steady = s["normal_force_front_disc_n"][steady] + s["normal_force_rear_disc_n"][steady]
    balance = s["kinetic_energy_j"] + s["potential_energy_j"] + s["dissipated_energy_j"] - s["drive_work_j"]
    flow = max(float(np.max(np.abs(s["drive_work_j"]))), float(np.max(s["dissipated_energy_j"])), 1e-12)
    energy_recorded = bool(np.all(np.isfinite(balance)))  # output.energy: false leaves the energy columns NaN
    front, rear = (tuple(window) for window in result.steady.pulse_windows_s[:2])
    lifted = {**disc_lift_off(s, "front"), **disc_lift_off(s, "rear")}
    bead = {**disc_bead_contact(s, "front"), **disc_bead_contact(s, "rear")}
    metrics = CaseMetrics(
        peaks={**{m.key: m.from_si(peak_abs(s[m.column])) for m in PEAK_METRICS}, **motion_peaks(s)},
        front_disc_bead_peak_force_time_s=bead_peak_force_time(s.time, s["weld_force_front_disc_n"]),
        rear_disc_bead_peak_force_time_s=bead_peak_force_time(s.time, s["weld_force_rear_disc_n"]),
        predicted_front_weld_window_s=front,
        predicted_rear_weld_window_s=rear,
        energy_balance_residual=float(np.max(np.abs(balance - balance[0])) / flow) if energy_recorded else None,
        steady_drive_force_n=float(np.mean(s["drive_force_n"][steady])) if steady.any() else None,
        steady_friction_force_n=result.steady.friction_force_n,
        steady_mu_dynamic_normal_force_n=float(mu * np.mean(normal_steady)) if steady.any() else None,
        min_axial_velocity_m_s=float(np.min(s["axial_velocity_m_s"])),
        max_axial_velocity_m_s=float(np.max(s["axial_velocity_m_s"])),
        steady_normal_force_front_disc_n=result.steady.normal_force_front_n,
        steady_normal_force_rear_disc_n=result.steady.normal_force_rear_n,
        **lifted,
        **bead,
    )
    windows = disc_windows(metrics, float(s.time[-1]))
    return dataclasses.replace(metrics, event_peaks=event_peaks(s, windows) if windows else None)


# ---------------------------------------------------------------- speed and pressure (analysis.speed)
# Not peaks: kept out of METRIC_BY_KEY, whose metrics event_peaks reads per event and the study table
# lists. CaseMetrics has no field for them, so they go to the entry's ``extra`` under their own flat
# keys (which round-trip there), ready to be read as CaseMetrics fields of the same names later.
SPEED_METRIC_BY_KEY: dict[str, SpeedMetric] = {m.key: m for m in SPEED_METRICS}


def case_speed_metrics(result: CaseResult, metrics: CaseMetrics) -> dict[str, float | bool | None]:
    """The speed metrics of a solved case (every drive), with its pressure metrics under the flow drive.

    Parameters
    ----------
    result : CaseResult
        The solved case: its series and ``drive.velocity`` (the steady speed).
    metrics : CaseMetrics
        Its metrics (:func:`case_metrics`), whose weld times and predicted windows give the passages,
        the same windows as its ``event_peaks``.

    Returns
    -------
    dict
        :func:`pig_exudyn.analysis.speed.speed_metrics` (keys of :data:`SPEED_METRIC_BY_KEY`, per passage
        prefixed ``front_disc_``/``rear_disc_``); empty for a non-positive ``drive.velocity``, to which no
        ratio can be taken.
    """
    steady = result.config.drive.velocity
    if not steady > 0.0:
        return {}
    return speed_metrics(result.series, steady, disc_windows(metrics, float(result.series.time[-1])))


def with_speed_metrics(entry: CaseSummary, result: CaseResult) -> CaseSummary:
    """Return ``entry`` with :func:`case_speed_metrics` among its ``extra`` keys (``entry`` itself if none).

    Parameters
    ----------
    entry : CaseSummary
        An ok case's summary entry, with its metrics.
    result : CaseResult
        The solved case.

    Returns
    -------
    CaseSummary
        A copy holding the speed keys; ``entry`` unchanged if it has no metrics or there is nothing to add.
    """
    found = case_speed_metrics(result, entry.metrics) if entry.metrics is not None else {}
    return dataclasses.replace(entry, extra={**entry.extra, **found}) if found else entry
