"""Data of the zoomable time histories of report.html (drawn by uPlot, see :mod:`pig_exudyn.report.html`).

A 1 s record at 20 kHz is 20 000 samples per signal; a report holds several signals of several
cases, so the data are thinned to a budget: every charted signal holds at most
:data:`POINT_BUDGET` points summed over all cases of the report (a case at least
:data:`MIN_CASE_POINTS`), so ``report_assets/timeseries.js`` stays small however many
cases a study has (9 signals x 1 500 points x ~3 characters packed: ~40 kB). Each case's share is spent so:

* within ``weld_window_s`` of each disc's peak bead force every sample is kept (step resolution)
  when the windows fit in :data:`WINDOW_SHARE` of the case's points; when they do not (a study of
  many cases), the windows are cut into buckets too, finer than the rest of the record;
* the rest of the record is cut into buckets;
* a bucket keeps its minimum and maximum, in the order they occur, at the first and third quarter
  of its span - a peak is never lost, its time is off by less than half a bucket.

The kept points are written packed (:func:`pack`): each array as integer steps of a power of ten,
every one the change from the one before. A signal's step is at most a thousandth of its peak
(the peak keeps :data:`SIGNAL_DIGITS` significant digits; a 230 px chart draws a thousandth of its
height as a fraction of a pixel), the time's a tenth of the shortest interval between kept points.
Packed, a report's data take ~40 % of the 3-significant-digit text they replace (measured on
results/paper_velocity: 163 -> 64 kB, results/solver_comparison: 160 -> 73 kB), with the same points.

The data are written once per result folder as ``report_assets/timeseries.js`` (a script that sets
``window.PIG_TIMESERIES`` and unpacks it in place, which works from ``file://`` where a JSON fetch
does not); a report rebuilt where the time series are absent reads them back (:func:`read_chart_data`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import QUANTITY_BY_KEY, CaseAnalysis
from pig_exudyn.results.summary import DISCS

DATA_FILE = "timeseries.js"  #: in report_assets/
#: the quantities charted, in page order (those a case's series holds)
CHART_QUANTITIES = ("axial_com", "vertical_com", "pitch_com", "pitch_angle", "vertical_displacement")
FORCE_CHARTS = (
    ("drive_force_n", "Drive force", "N"),
    ("normal_force_front_disc_n", "Normal force, front disc", "N"),
    ("normal_force_rear_disc_n", "Normal force, rear disc", "N"),
)
#: most points per charted signal, summed over all cases of a report: ~1.2 per pixel column of a 1208 px chart, so a
#: bucket's minimum and maximum span under 2 px of the whole record (2 500 before: 30 % more bytes, nothing to see)
POINT_BUDGET = 1_500
MIN_CASE_POINTS = 24  #: fewest points per case and signal (a study of more than 104 cases exceeds the budget)
WINDOW_SHARE = 0.75  #: most of a case's points its weld windows take when they are thinned too
DATA_PREFIX = "window.PIG_TIMESERIES = "  #: what timeseries.js sets
SIGNAL_DIGITS = 4  #: significant digits a charted signal's peak keeps (:func:`signal_exponent`)
#: the second line of timeseries.js: every packed array (:func:`pack`) of ``window.PIG_TIMESERIES`` unpacked in place
UNPACK_SCRIPT = (
    "(function (D) { if (!D || !D.packed) { return; } function unpack(p) { var out = [], n = 0, "
    "s = Math.pow(10, Math.abs(p.e)); for (var i = 0; i < p.d.length; i++) { if (p.d[i] === null) "
    "{ out.push(null); continue; } n += p.d[i]; out.push(p.e < 0 ? n / s : n * s); } return out; } "
    "Object.keys(D.data).forEach(function (c) { var d = D.data[c]; Object.keys(d).forEach(function (k) "
    "{ if (d[k] && d[k].d) { d[k] = unpack(d[k]); } }); }); })(window.PIG_TIMESERIES);"
)


def keep_mask(time: np.ndarray, centres: Sequence[float], half_width_s: float) -> np.ndarray:
    """Samples within ``half_width_s`` of any of ``centres`` [s]."""
    keep = np.zeros(time.size, dtype=bool)
    for centre in centres:
        keep |= np.abs(time - centre) <= half_width_s
    return keep


def case_points(cases: int) -> int:
    """The points each of ``cases`` cases may hold per signal: the budget shared, at least the minimum."""
    return max(MIN_CASE_POINTS, POINT_BUDGET // max(1, cases))


def bucket_labels(time: np.ndarray, keep: np.ndarray, points: int) -> np.ndarray:
    """A group number per sample: a bucket of the record, or of the windows ``keep`` (see the module).

    Numbers rise with time; a run of equal numbers is one group, of which at most two points are
    kept, and the groups are at most ``points / 2``.
    """
    runs = int(np.count_nonzero(np.diff(keep.astype(np.int8)) == 1)) + int(keep[:1].sum())  # windows
    inside = int(keep.sum())
    whole = inside <= WINDOW_SHARE * points
    window_groups = inside if whole else max(1, int(WINDOW_SHARE * points / 2) - max(0, runs - 1))
    spent = inside if whole else 2 * (window_groups + max(0, runs - 1))
    outside_groups = max(1, (points - spent) // 2 - runs)  # a window splits at most one bucket in two
    labels = np.empty(time.size, dtype=np.int64)
    span = max(float(time[-1] - time[0]), 1e-300)
    labels[~keep] = np.minimum((outside_groups * (time[~keep] - time[0]) / span).astype(np.int64), outside_groups - 1)
    # the windows' buckets run over the windows' own samples, so a thinned window keeps its resolution share
    order = np.arange(inside)
    labels[keep] = order if whole else (order * window_groups) // max(1, inside)
    region = keep.astype(np.int64)
    change = np.r_[True, (np.diff(labels) != 0) | (np.diff(region) != 0)]
    return np.cumsum(change) - 1


def thinned_indices(
    time: np.ndarray, values: Sequence[np.ndarray], keep: np.ndarray, points: int
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Time and values thinned to ``points`` per signal at most, min/max per group (:func:`bucket_labels`).

    Returns
    -------
    (ndarray, list of ndarray)
        The new time axis [s] and each signal on it; a group of more than two samples gives two
        points at the first and third quarter of its span, the earlier extreme first.
    """
    groups = bucket_labels(time, keep, points)
    starts = np.flatnonzero(np.r_[True, np.diff(groups) != 0])
    ends = np.r_[starts[1:], time.size]
    stack = np.vstack([np.asarray(v, dtype=float) for v in values]) if values else np.empty((0, time.size))
    out_t: list[np.ndarray] = []
    out_v: list[np.ndarray] = []
    for start, end in zip(starts, ends):
        if end - start <= 2:
            out_t.append(time[start:end])
            out_v.append(stack[:, start:end])
            continue
        t0, t1 = time[start], time[end - 1]
        out_t.append(np.array([t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)]))
        out_v.append(_extremes(stack[:, start:end]))
    t = np.concatenate(out_t)
    merged = np.concatenate(out_v, axis=1)
    return t, [merged[i] for i in range(merged.shape[0])]


def _extremes(segment: np.ndarray) -> np.ndarray:
    """Per row of ``segment`` its minimum and maximum, the earlier first (NaN samples ignored)."""
    lo = np.argmin(np.where(np.isnan(segment), np.inf, segment), axis=1)
    hi = np.argmax(np.where(np.isnan(segment), -np.inf, segment), axis=1)
    rows = np.arange(segment.shape[0])
    return np.column_stack([segment[rows, np.minimum(lo, hi)], segment[rows, np.maximum(lo, hi)]])


def pack(values: np.ndarray, exponent: int) -> dict[str, Any]:
    """``values`` as ``{"e": exponent, "d": [...]}``: integer steps of 10**exponent, each the change from the last.

    A non-finite value is a None, which changes nothing (the next integer counts from the one before).
    :func:`unpack` (and the script :data:`UNPACK_SCRIPT`) gives the values back to within half a step.
    """
    changes: list[int | None] = []
    last = 0
    for value in np.asarray(values, dtype=float):
        if not math.isfinite(value):
            changes.append(None)
            continue
        step = int(round(value / 10.0**exponent)) if exponent >= 0 else int(round(value * 10.0**-exponent))
        changes.append(step - last)
        last = step
    return {"e": int(exponent), "d": changes}


def unpack(packed: Mapping[str, Any]) -> np.ndarray:
    """The values of :func:`pack` (NaN where it holds None), as the page's script unpacks them."""
    exponent, total, out = int(packed["e"]), 0, []
    for change in packed["d"]:
        if change is None:
            out.append(math.nan)
            continue
        total += int(change)
        out.append(total / 10.0**-exponent if exponent < 0 else total * 10.0**exponent)
    return np.asarray(out, dtype=float)


def signal_exponent(values: np.ndarray, digits: int = SIGNAL_DIGITS) -> int:
    """The power of ten that keeps ``digits`` significant digits of the signal's peak (0 for a zero signal)."""
    finite = np.abs(np.asarray(values, dtype=float))
    finite = finite[np.isfinite(finite)]
    peak = float(finite.max()) if finite.size else 0.0
    return math.floor(math.log10(peak)) - digits + 1 if peak > 0.0 else 0


def time_exponent(time: np.ndarray) -> int:
    """The power of ten a tenth of the shortest positive interval between the kept times rounds down to."""
    steps = np.diff(np.asarray(time, dtype=float))
    steps = steps[steps > 0.0]
    return math.floor(math.log10(float(steps.min()))) - 1 if steps.size else -9


def chart_data(cases: Sequence[CaseAnalysis], weld_window_s: float) -> dict[str, Any]:
    """The charts' data: per case its thinned time axis [s] and each charted signal in its display unit."""
    charts = [
        {"key": k, "title": QUANTITY_BY_KEY[k].title, "unit": QUANTITY_BY_KEY[k].unit}
        for k in CHART_QUANTITIES
        if any(k in c.step for c in cases)
    ]
    charts += [
        {"key": col, "title": title, "unit": unit}
        for col, title, unit in FORCE_CHARTS
        if any(c.series.has(col) for c in cases)
    ]
    data = {}
    for case in cases:
        time = case.series.time
        contacts = [
            t
            for t in (case.entry.metrics.weld_time_s(d) if case.entry.metrics else None for d in DISCS)
            if t is not None
        ]
        keep = keep_mask(time, contacts, weld_window_s)
        signals = [_display(case, chart["key"]) for chart in charts]
        present = [s for s in signals if s is not None]
        t, thinned = thinned_indices(time, present, keep, case_points(len(cases)))
        packed = [pack(v, signal_exponent(v)) for v in thinned]
        it = iter(packed)
        data[case.name] = {
            "t": pack(t, time_exponent(t)),
            "contacts_s": contacts,
            **{chart["key"]: (next(it) if s is not None else None) for chart, s in zip(charts, signals)},
        }
    return {
        "charts": charts,
        "cases": [c.name for c in cases],
        "window_s": weld_window_s,
        "point_budget": POINT_BUDGET,
        "case_points": case_points(len(cases)),
        "packed": True,
        "data": data,
    }


def _display(case: CaseAnalysis, key: str) -> np.ndarray | None:
    """A charted signal in its display unit (quantities) or SI (forces); None if the case lacks it."""
    if key in QUANTITY_BY_KEY:
        analysis = case.step.get(key)
        return None if analysis is None else np.asarray(analysis.values)
    return np.asarray(case.series[key]) if case.series.has(key) else None


def write_chart_data(asset_dir: Path, data: dict[str, Any]) -> int:
    """Write ``data`` as ``asset_dir/timeseries.js`` (its first line; the unpacking script the second).

    Returns
    -------
    int
        The file's size [bytes].
    """
    asset_dir.mkdir(parents=True, exist_ok=True)
    path = Path(asset_dir) / DATA_FILE
    text = DATA_PREFIX + json.dumps(data, separators=(",", ":")) + ";\n" + UNPACK_SCRIPT + "\n"
    path.write_text(text, encoding="utf-8")
    return path.stat().st_size


def read_chart_data(asset_dir: Path) -> dict[str, Any] | None:
    """The data a report wrote into ``asset_dir/timeseries.js`` (as written: packed); None if absent or damaged."""
    path = Path(asset_dir) / DATA_FILE
    try:
        text = path.read_text(encoding="utf-8").strip().split("\n", 1)[0]  # an older file: the data alone
        data = json.loads(text.removeprefix(DATA_PREFIX).removesuffix(";"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return data if isinstance(data, dict) and isinstance(data.get("charts"), list) else None
