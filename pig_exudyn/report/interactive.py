"""Data of the zoomable time histories of report.html (drawn by uPlot, see :mod:`pig_exudyn.report.html`).

A 1 s record at 20 kHz is 20 000 samples per signal; a report holds several signals of several
cases, so the data are thinned where nothing happens and kept whole where the weld events are:

* within ``weld_window_s`` of each disc's weld contact every sample is kept (step resolution);
* elsewhere the record is cut into buckets and each bucket keeps its minimum and maximum, in the
  order they occur, at the bucket's first and third quarter - a spike is never lost, its time is
  off by less than half a bucket.

The data are written once per result folder as ``report_assets/timeseries.js`` (a script that sets
``window.PIG_TIMESERIES``, which works from ``file://`` where a JSON fetch does not).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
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
POINT_BUDGET = 6_000  #: about this many samples per signal summed over all cases (data size)


def keep_mask(time: np.ndarray, centres: Sequence[float], half_width_s: float) -> np.ndarray:
    """Samples within ``half_width_s`` of any of ``centres`` [s]."""
    keep = np.zeros(time.size, dtype=bool)
    for centre in centres:
        keep |= np.abs(time - centre) <= half_width_s
    return keep


def thinned_indices(
    time: np.ndarray, values: Sequence[np.ndarray], keep: np.ndarray, buckets: int
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Time and values thinned to min/max per bucket outside ``keep``, whole inside it.

    Returns
    -------
    (ndarray, list of ndarray)
        The new time axis [s] and each signal on it; a bucket's two points sit at its first and
        third quarter, the earlier extreme first.
    """
    edges = np.linspace(time[0], time[-1], buckets + 1)
    which = np.clip(np.searchsorted(edges, time, side="right") - 1, 0, buckets - 1)
    out_t, out_v = [time[keep]], [[v[keep]] for v in values]
    free = ~keep
    for b in np.unique(which[free]):
        idx = np.flatnonzero(free & (which == b))
        if idx.size <= 2:
            out_t.append(time[idx])
            for lists, v in zip(out_v, values):
                lists.append(v[idx])
            continue
        start, width = edges[b], edges[b + 1] - edges[b]
        out_t.append(np.array([start + 0.25 * width, start + 0.75 * width]))
        for lists, v in zip(out_v, values):
            seg = v[idx]
            lo, hi = int(np.argmin(seg)), int(np.argmax(seg))
            lists.append(np.array([seg[min(lo, hi)], seg[max(lo, hi)]]))
    t = np.concatenate(out_t)
    order = np.argsort(t, kind="stable")
    return t[order], [np.concatenate(lists)[order] for lists in out_v]


def _rounded(values: np.ndarray, digits: int = 4) -> list[float | None]:
    return [float(f"{v:.{digits}g}") if math.isfinite(v) else None for v in values]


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
        budget = POINT_BUDGET / max(1, len(cases))
        buckets = int(max(200, (budget - keep.sum()) / 2))
        signals = [_display(case, chart["key"]) for chart in charts]
        present = [s for s in signals if s is not None]
        t, thinned = thinned_indices(time, present, keep, buckets)
        it = iter(thinned)
        data[case.name] = {
            "t": _rounded(t, 7),
            "contacts_s": contacts,
            **{chart["key"]: (_rounded(next(it), 3) if s is not None else None) for chart, s in zip(charts, signals)},
        }
    return {"charts": charts, "cases": [c.name for c in cases], "window_s": weld_window_s, "data": data}


def _display(case: CaseAnalysis, key: str) -> np.ndarray | None:
    """A charted signal in its display unit (quantities) or SI (forces); None if the case lacks it."""
    if key in QUANTITY_BY_KEY:
        analysis = case.step.get(key)
        return None if analysis is None else np.asarray(analysis.values)
    return np.asarray(case.series[key]) if case.series.has(key) else None


def write_chart_data(asset_dir: Path, data: dict[str, Any]) -> int:
    """Write ``data`` as ``asset_dir/timeseries.js``; returns its size [bytes]."""
    asset_dir.mkdir(parents=True, exist_ok=True)
    path = Path(asset_dir) / DATA_FILE
    path.write_text("window.PIG_TIMESERIES = " + json.dumps(data, separators=(",", ":")) + ";\n", encoding="utf-8")
    return path.stat().st_size
