"""The PIG's speed through its weld passages and, under the flow drive, the pressure difference across it.

A passage is a disc's event window (:func:`pig_exudyn.analysis.events.disc_event_windows`): from the
disc's bead contact (in the summary, its event margin before it) to the next disc's, the last one to the
end of the record, so each window holds the dip its contact causes and the recovery after it.
:func:`speed_metrics` reads, over the whole record and over each passage, the speed extremes against the
steady speed ``v_steady`` (the case's ``drive.velocity``, the body's initial velocity and the speed it
slides at before the weld), the time spent below half of it, whether the PIG stalled
(:data:`STALL_SPEED_FRACTION`, :data:`STALL_TIME_S`) and the distance it travels until its speed settles
again (:data:`RECOVERY_BAND`). Speed metrics are read for every drive (under the velocity drive they
merely confirm the held speed); the pressure metrics only from a series holding finite
:data:`PRESSURE_COLUMNS` (``drive.mode: flow``).

Crossing times are interpolated linearly between samples, so a piecewise-linear trace is read exactly
and a sampled one to a fraction of a step. Pure numpy; no Exudyn.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from pig_exudyn.analysis.events import disc_event_windows
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.timeseries import TimeSeries

#: [-] a PIG sliding slower than this share of its steady speed has stopped for inspection purposes
#: (15-35 mm/s at the paper's 1.5-3.5 m/s); relative to v_steady, so that it scales with the case
STALL_SPEED_FRACTION = 0.01
#: [s] how long the speed must stay below the stall speed to count as a stall. A bead contact lasts
#: as long as a tip takes to cross the 10 mm bead: 2.9 ms at 3.5 m/s, 6.7 ms at 1.5 m/s; its dip
#: cannot last longer while the PIG keeps moving. 5 ms would be met by a contact that all but stops
#: the PIG at 1.5 m/s; 10 ms is 1.5 times the longest contact, so only a PIG held beyond any bead
#: contact counts (and 200 samples at the paper's 5e-5 s step resolve it)
STALL_TIME_S = 0.010
HALF_SPEED_FRACTION = 0.5  #: [-] ``time_below_half_speed_s`` counts the time below this share of v_steady
#: [-] the speed has recovered once |v - v_steady| stays within this share of v_steady: a tool sampling
#: at a fixed rate spaces its readings along the pipe in proportion to the speed, so within 5 % of
#: the steady speed the spacing is within 5 % of the one it was set for
RECOVERY_BAND = 0.05

VELOCITY_COLUMN = "axial_velocity_m_s"  #: [m/s]
POSITION_COLUMN = "axial_position_m"  #: [m]
#: [Pa] rear (upstream) and front (downstream) face of the PIG, written by the flow drive only
PRESSURE_COLUMNS = ("pressure_upstream_pa", "pressure_downstream_pa")
#: disc event -> its bead normal force column [N] (in memory only, see timeseries.EXTRA_COLUMNS)
WELD_FORCE_COLUMNS = {"front disc": "weld_force_front_disc_n", "rear disc": "weld_force_rear_disc_n"}


@dataclass(frozen=True)
class SpeedMetric:
    """A speed or pressure number of the summary: its key, unit and label."""

    key: str  #: summary key over the whole case; a passage's is prefixed (``front_disc_...``)
    unit: str  #: "-", "m/s", "s", "m", "Pa" (booleans "-")
    label: str
    flow_only: bool = False  #: read only from a series with the pressure columns (flow drive)
    case_only: bool = False  #: over the whole case only (no per-passage value)


SPEED_METRICS: tuple[SpeedMetric, ...] = (
    SpeedMetric("speed_excursion_ratio", "-", "Largest speed over the steady speed"),
    SpeedMetric("min_speed_m_s", "m/s", "Lowest axial speed"),
    SpeedMetric("max_speed_m_s", "m/s", "Largest axial speed"),
    SpeedMetric("time_below_half_speed_s", "s", "Time below half the steady speed"),
    SpeedMetric(
        "stalled",
        "-",
        f"Stalled (below {STALL_SPEED_FRACTION:.0%} of the steady speed for over {STALL_TIME_S * 1e3:g} ms)",
    ),
    SpeedMetric("stall_time_s", "s", "Start of the stall"),
    SpeedMetric("restart_time_s", "s", "Restart after the stall"),
    SpeedMetric("time_held_s", "s", "Time held in the stall"),
    SpeedMetric(
        "recovery_distance_m", "m", f"Travel until the speed stays within {RECOVERY_BAND:.0%} of the steady speed"
    ),
    SpeedMetric("largest_pressure_difference_pa", "Pa", "Largest pressure difference across the PIG", True),
    SpeedMetric("steady_pressure_difference_pa", "Pa", "Pressure difference across the PIG at t = 0", True, True),
)


@dataclass(frozen=True)
class Stall:
    """A stretch in which the PIG stood still: |v| below the stall speed for longer than the stall time."""

    start_s: float  #: [s] the speed fell below the stall speed
    restart_s: float | None  #: [s] it rose above it again; None if it never did before the record end
    held_s: float  #: [s] restart - start; to the record end if it never restarted (a lower bound then)


def event_prefix(event: str) -> str:
    """Summary-key prefix of a disc event: ``"front disc"`` -> ``"front_disc_"``.

    Parameters
    ----------
    event : str
        A disc event name of :func:`pig_exudyn.analysis.events.disc_event_windows`.

    Returns
    -------
    str
        The name with underscores for spaces and a trailing underscore.
    """
    return event.replace(" ", "_") + "_"


def _crossing(time: np.ndarray, values: np.ndarray, level: float, i: int) -> float:
    """[s] where the line through samples ``i`` and ``i + 1`` meets ``level`` (they lie on either side)."""
    share = (level - values[i]) / (values[i + 1] - values[i])
    return float(time[i] + share * (time[i + 1] - time[i]))


def below_intervals(time: np.ndarray, values: np.ndarray, level: float) -> tuple[tuple[float, float | None], ...]:
    """The stretches in which ``values`` lies below ``level``, ends interpolated linearly.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    values : ndarray
        Samples, same length [any unit].
    level : float
        Threshold [same unit]; a sample equal to it is not below.

    Returns
    -------
    tuple of (float, float or None)
        ``(start, end)`` [s] of each stretch; ``start`` is ``time[0]`` for a stretch open at the
        record start, ``end`` None for one still open at the record end.

    Examples
    --------
    >>> import numpy as np
    >>> below_intervals(np.arange(5.0), np.array([2.0, 0.0, 2.0, 2.0, 0.0]), 1.0)
    ((0.5, 1.5), (3.5, None))
    """
    time, values = np.asarray(time, dtype=float), np.asarray(values, dtype=float)
    below = values < level
    if not below.any():
        return ()
    edges = np.diff(below.astype(np.int8))
    firsts = list(np.flatnonzero(edges == 1) + 1)  # first sample below of each stretch
    lasts = list(np.flatnonzero(edges == -1))  # last sample below of each stretch
    if below[0]:
        firsts.insert(0, 0)
    if below[-1]:
        lasts.append(values.size - 1)
    intervals = []
    for first, last in zip(firsts, lasts):
        start = float(time[0]) if first == 0 else _crossing(time, values, level, first - 1)
        end = None if last == values.size - 1 else _crossing(time, values, level, last)
        intervals.append((start, end))
    return tuple(intervals)


def time_below(time: np.ndarray, values: np.ndarray, level: float) -> float:
    """Total time [s] in which ``values`` lies below ``level`` (linear interpolation between samples).

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    values : ndarray
        Samples, same length [any unit].
    level : float
        Threshold [same unit].

    Returns
    -------
    float
        The summed length of :func:`below_intervals` [s], a stretch open at the end counted to ``time[-1]``.
    """
    end_of_record = float(time[-1])
    return float(
        sum((end_of_record if end is None else end) - start for start, end in below_intervals(time, values, level))
    )


def find_stalls(
    time: np.ndarray,
    velocity: np.ndarray,
    stall_speed_m_s: float,
    stall_time_s: float = STALL_TIME_S,
    position: np.ndarray | None = None,
) -> tuple[Stall, ...]:
    """The stalls of a record: |v| below ``stall_speed_m_s`` for longer than ``stall_time_s``.

    A PIG held at a bead twitches: its discs ring, and the speed flicks above the stall speed for a
    few milliseconds (measured in studies/flow_surge.yaml: up to 6 cm/s, 5 % of a 2 s hold) while it
    travels nowhere. With ``position`` given, consecutive stretches below the stall speed are joined
    while the joined stretch's net speed, distance over time, stays below it too.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    velocity : ndarray
        Axial velocity [m/s].
    stall_speed_m_s : float
        Speed below which the PIG stands still [m/s] (:data:`STALL_SPEED_FRACTION` of v_steady).
    stall_time_s : float
        Least time below it [s] (:data:`STALL_TIME_S`).
    position : ndarray, optional
        Axial position [m] per sample; joins the twitches of a hold (none joined without it).

    Returns
    -------
    tuple of Stall
        In time order. A stretch still open at the record end counts if it has lasted longer than
        ``stall_time_s`` by then (its ``restart_s`` None); a shorter one cannot be told from a dip yet.
    """
    stretches = list(below_intervals(time, np.abs(velocity), stall_speed_m_s))
    if position is not None:
        stretches = _joined(stretches, time, position, stall_speed_m_s)
    stalls = []
    for start, end in stretches:
        held = (float(time[-1]) if end is None else end) - start
        if held > stall_time_s:
            stalls.append(Stall(start, end, held))
    return tuple(stalls)


def _joined(stretches, time: np.ndarray, position: np.ndarray, speed: float) -> list:
    """Join consecutive stretches while the joined one's net speed |x(end) - x(start)| / duration < ``speed``."""
    joined: list = []
    for start, end in stretches:
        if joined:
            first = joined[-1][0]
            stop = float(time[-1]) if end is None else end
            travel = abs(np.interp(stop, time, position) - np.interp(first, time, position))
            if travel < speed * (stop - first):
                joined[-1] = (first, end)
                continue
        joined.append((start, end))
    return joined


def settle_time(
    time: np.ndarray, velocity: np.ndarray, target_m_s: float, band_m_s: float, start_s: float, end_s: float
) -> float | None:
    """The first time [s] from which |v - target| <= band holds until ``end_s``, looking from ``start_s``.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    velocity : ndarray
        Axial velocity [m/s].
    target_m_s : float
        The speed to settle at [m/s].
    band_m_s : float
        Half-width of the band around it [m/s].
    start_s, end_s : float
        The stretch searched [s].

    Returns
    -------
    float or None
        ``start_s`` if no sample of the stretch lies outside the band; the interpolated time the speed
        last entered the band otherwise; None if the stretch holds no sample or ends outside the band.
    """
    inside = np.flatnonzero((time >= start_s) & (time <= end_s))
    if inside.size == 0:
        return None
    excess = np.abs(velocity[inside] - target_m_s) - band_m_s
    outside = np.flatnonzero(excess > 0.0)
    if outside.size == 0:
        return float(start_s)
    last = int(outside[-1])
    if last == inside.size - 1:
        return None
    return _crossing(time[inside], excess, 0.0, last)


def travel(series: TimeSeries) -> np.ndarray:
    """Axial travel [m]: the ``axial_position_m`` column, else the trapezoidal integral of the velocity.

    Parameters
    ----------
    series : TimeSeries
        A case's series with ``axial_velocity_m_s``.

    Returns
    -------
    ndarray
        Position per sample [m]; only differences of it are used.
    """
    if series.has(POSITION_COLUMN):
        return series[POSITION_COLUMN]
    v = series[VELOCITY_COLUMN]
    return np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(series.time))])


def passage_windows(series: TimeSeries, margin_s: float = 0.0) -> dict[str, tuple[float, float]]:
    """Each disc's passage window [s] from its first sample of bead force (``weld_force_*_disc_n > 0``).

    Parameters
    ----------
    series : TimeSeries
        A solved series in memory (the weld-force columns are not written to files; a series read
        from a file has no passages here: take the windows from its summary entry instead).
    margin_s : float
        Lead of each window before its contact [s].

    Returns
    -------
    dict
        ``{"front disc": (start, end), "rear disc": (start, end)}`` [s] of the discs that touched
        (:func:`pig_exudyn.analysis.events.disc_event_windows`).
    """
    starts = []
    for column in WELD_FORCE_COLUMNS.values():
        touched = np.flatnonzero(series[column] > 0.0) if series.has(column) else np.array([], dtype=int)
        starts.append(float(series.time[touched[0]]) if touched.size else None)
    return disc_event_windows(float(series.time[-1]), starts[0], starts[1], margin_s)


def has_flow_columns(series: TimeSeries) -> bool:
    """Whether the series holds finite :data:`PRESSURE_COLUMNS` (a flow-drive case).

    Parameters
    ----------
    series : TimeSeries
        A case's series.

    Returns
    -------
    bool
        True if both pressure columns are present and finite throughout (a column of NaN, as an
        unrecorded one would be, counts as absent, so no NaN reaches the summary).
    """
    return all(series.has(c) and bool(np.all(np.isfinite(series[c]))) for c in PRESSURE_COLUMNS)


def pressure_difference(series: TimeSeries) -> np.ndarray:
    """The pressure difference across the PIG, upstream (rear face) minus downstream (front face) [Pa].

    Parameters
    ----------
    series : TimeSeries
        A series with :data:`PRESSURE_COLUMNS`.

    Returns
    -------
    ndarray
        ``pressure_upstream_pa - pressure_downstream_pa`` per sample [Pa]; positive pushes the PIG forward.
    """
    return series[PRESSURE_COLUMNS[0]] - series[PRESSURE_COLUMNS[1]]


def window_speed_metrics(
    series: TimeSeries, steady_velocity_m_s: float, start_s: float, end_s: float, stalls: tuple[Stall, ...]
) -> dict[str, float | bool | None]:
    """The speed metrics of one window (a passage or the whole record), unprefixed keys.

    Parameters
    ----------
    series : TimeSeries
        The case's series (``axial_velocity_m_s``, ``axial_position_m`` if present).
    steady_velocity_m_s : float
        The steady speed v_steady [m/s], positive.
    start_s, end_s : float
        The window [s].
    stalls : tuple of Stall
        The record's stalls (:func:`find_stalls`); the first one starting in the window is its stall.

    Returns
    -------
    dict
        The :data:`SPEED_METRICS` keys that are not flow-only; empty if the window holds fewer than two
        samples. Not stalled: ``stall_time_s`` and ``restart_time_s`` None, ``time_held_s`` 0.
        ``recovery_distance_m`` counts from the restart (from the window's lowest speed without a
        stall) and is None if the speed does not settle before the window ends (or never restarts).
    """
    t, v = series.time, series[VELOCITY_COLUMN]
    mask = (t >= start_s) & (t <= end_s)
    if np.count_nonzero(mask) < 2:
        return {}
    tw, vw = t[mask], v[mask]
    stall = next((s for s in stalls if start_s <= s.start_s <= end_s), None)
    origin = float(tw[int(np.argmin(vw))]) if stall is None else stall.restart_s
    band = RECOVERY_BAND * steady_velocity_m_s
    settled = None if origin is None else settle_time(t, v, steady_velocity_m_s, band, origin, end_s)
    recovery = None
    if (
        settled is not None
    ):  # a length: inspection data is placed along the pipe, so the disturbed stretch is one of pipe
        x = travel(series)
        recovery = float(np.interp(settled, t, x) - np.interp(origin, t, x))
    return {
        "speed_excursion_ratio": float(np.max(vw) / steady_velocity_m_s),
        "min_speed_m_s": float(np.min(vw)),
        "max_speed_m_s": float(np.max(vw)),
        "time_below_half_speed_s": time_below(tw, vw, HALF_SPEED_FRACTION * steady_velocity_m_s),
        "stalled": stall is not None,
        "stall_time_s": None if stall is None else stall.start_s,
        "restart_time_s": None if stall is None else stall.restart_s,
        "time_held_s": 0.0 if stall is None else stall.held_s,
        "recovery_distance_m": recovery,
    }


def speed_metrics(
    series: TimeSeries,
    steady_velocity_m_s: float,
    windows: dict[str, tuple[float, float]] | None = None,
    stall_time_s: float = STALL_TIME_S,
) -> dict[str, float | bool | None]:
    """The speed (and, under the flow drive, pressure) metrics of a case, whole record and per passage.

    Parameters
    ----------
    series : TimeSeries
        The case's series, ``axial_velocity_m_s`` among its columns.
    steady_velocity_m_s : float
        The steady speed v_steady [m/s]: the case's ``drive.velocity``; positive.
    windows : dict, optional
        Disc event -> (start, end) [s], e.g. :func:`pig_exudyn.analysis.metrics.disc_windows`;
        default :func:`passage_windows` of the series.
    stall_time_s : float
        Least time below the stall speed that makes a stall [s] (:data:`STALL_TIME_S`).

    Returns
    -------
    dict
        :data:`SPEED_METRICS` keys over the whole record, then the same prefixed per passage
        (``front_disc_min_speed_m_s`` ...; :func:`event_prefix`). The pressure keys only with
        :func:`has_flow_columns`. Values are finite floats, booleans or None (never NaN).

    Raises
    ------
    ValueError
        ``steady_velocity_m_s`` is not a positive finite number (the ratios and bands are relative to it).
    """
    if not (np.isfinite(steady_velocity_m_s) and steady_velocity_m_s > 0.0):
        raise ValueError(f"the steady speed must be positive, not {steady_velocity_m_s!r} m/s")
    t, v = series.time, series[VELOCITY_COLUMN]
    windows = passage_windows(series) if windows is None else windows
    position = series[POSITION_COLUMN] if series.has(POSITION_COLUMN) else None
    stalls = find_stalls(t, v, STALL_SPEED_FRACTION * steady_velocity_m_s, stall_time_s, position)
    flow = has_flow_columns(series)
    dp = pressure_difference(series) if flow else None
    start, end = float(t[0]), float(t[-1])
    record = window_speed_metrics(series, steady_velocity_m_s, start, end, stalls)
    if flow:
        record["largest_pressure_difference_pa"] = float(np.max(dp))
        record["steady_pressure_difference_pa"] = float(dp[0])  # t = 0: the push of steady sliding
    for event, (start, end) in windows.items():
        passage = window_speed_metrics(series, steady_velocity_m_s, start, end, stalls)
        mask = (t >= start) & (t <= end)
        if flow and passage:
            passage["largest_pressure_difference_pa"] = float(np.max(dp[mask]))
        record.update({event_prefix(event) + key: value for key, value in passage.items()})
    return record


def case_speed(entry: CaseSummary, series: TimeSeries, windows: Mapping[str, tuple]) -> dict[str, Any]:
    """The speed metrics of a case read from its series (pressure metrics too if it holds the flow columns).

    Read afresh rather than from the entry, so result folders written before these metrics have them too.

    Parameters
    ----------
    entry : CaseSummary
        The case's summary entry: ``drive.velocity`` among its parameters is the steady speed.
    series : TimeSeries
        The case's series.
    windows : mapping
        Disc event -> (start, end) [s], the case's passages (:func:`pig_exudyn.analysis.case_analysis.event_windows`).

    Returns
    -------
    dict
        :func:`speed_metrics`; empty without a velocity column or a positive
        steady speed.
    """
    if not series.has(VELOCITY_COLUMN):
        return {}
    # drive.velocity is listed only where a study varies it; it is the body's initial velocity throughout
    steady = entry.parameter("drive.velocity", float(series[VELOCITY_COLUMN][0]))
    if not (isinstance(steady, (int, float)) and np.isfinite(steady) and steady > 0.0):
        return {}
    return speed_metrics(series, float(steady), dict(windows))
