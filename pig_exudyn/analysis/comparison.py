"""Comparison of solver and parameter settings (a study's ``compare:`` list).

:func:`compare_cases` sets each case against a reference case: relative peak differences, RMS
differences of the time histories, shifts of the spectral peak. The reference is the finest step of
the case's *group*: the cases that agree on every setting the study varies besides the compared
ones (and what those determine), so a trigger or a disc model is compared at the same speed, not
across speeds. Cases that differ
only in ``solver.step`` (three or more steps) form a ladder; each peak of a ladder gets a
grid-convergence verdict (:mod:`pig_exudyn.analysis.convergence`: observed order, Richardson
extrapolate, Roache's GCI, asymptotic-range check). The recommendation is the coarsest step of a
ladder at which every peak is within the tolerance of its extrapolate - never the finest run
merely because it is the finest; without a converged ladder there is no recommendation.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import QUANTITY_BY_KEY, QUANTITY_OF_METRIC, uniform_series, values_known
from pig_exudyn.analysis.convergence import GridConvergence, grid_convergence
from pig_exudyn.analysis.metrics import PEAK_KEYS
from pig_exudyn.analysis.spectra import amplitude_spectrum, spectral_peak
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.timeseries import TimeSeries

#: the summary peaks compared between cases (all of them)
COMPARE_PEAKS = PEAK_KEYS
#: the quantities whose time histories and spectra are compared: one per summary peak
COMPARE_QUANTITIES = tuple(QUANTITY_OF_METRIC[key].key for key in PEAK_KEYS)


def case_setting(entry: CaseSummary, key: str, config: Mapping[str, Any] | None = None) -> Any:
    """Value of dotted ``key`` for a case: its summary parameters, its solver record, or its config.json."""
    if key in (entry.parameters or {}):
        return entry.parameters[key]
    section, _, name = key.partition(".")
    if section == "solver" and name in (entry.solver or {}):
        return entry.solver[name]
    item = (config or {}).get(key)
    return item.get("value") if isinstance(item, Mapping) else item


@dataclass(frozen=True)
class CompareRow:
    """One case against the reference case."""

    name: str
    settings: dict[str, Any]  #: compare key -> value
    status: str
    wall_time_s: float | None  #: [s]
    newton_iterations: int | None
    steps: int | None
    peak_rel_diff: dict[str, float]  #: summary peak -> (case - ref) / abs(ref) [-]
    rms_rel_diff: dict[str, float]  #: quantity -> RMS(case - ref) / RMS(ref) on the reference grid [-]
    frequency_shift_hz: dict[str, float]  #: quantity -> amplitude-spectrum peak frequency minus the reference's [Hz]
    reference: str = ""  #: the case this one is set against

    @property
    def max_peak_rel_diff(self) -> float:
        finite = [abs(v) for v in self.peak_rel_diff.values() if math.isfinite(v)]
        return max(finite) if finite else math.nan


@dataclass(frozen=True)
class ConvergenceOrder:
    """Observed order p of a ladder of steps from consecutive solutions' differences, abs(f(h_i) - f(h_i+1)) ~ h_i^p."""

    group: str
    steps_s: tuple[float, ...]  #: [s] coarse to fine
    metric: str
    differences: tuple[float, ...]  #: between consecutive steps, coarse to fine
    order: float


@dataclass(frozen=True)
class LadderConvergence:
    """The grid-convergence verdict of one step ladder: every peak, and the step good for all of them."""

    group: str
    cases: tuple[str, ...]  #: case names, finest step first
    steps_s: tuple[float, ...]  #: [s] finest first
    peaks: dict[str, GridConvergence]  #: summary peak key -> its convergence
    recommended_step: float | None  #: [s] coarsest step within tolerance on every peak
    recommended_case: str | None
    family: str = ""  #: the solver and contact settings apart from the step

    @property
    def verdict(self) -> str:
        """One line: the recommended step and its worst peak error, or the peaks that have not converged."""
        if self.recommended_step is None:
            failing = [k for k, c in self.peaks.items() if not c.converged]
            return f"not converged: refine ({', '.join(failing) or 'no peaks'})"
        worst = max((c.errors[c.steps.index(self.recommended_step)] or 0.0) for c in self.peaks.values())
        return f"converged to {100 * worst:.2g} % at h = {self.recommended_step:g} s"


@dataclass(frozen=True)
class Comparison:
    """The ``compare:`` section of a study."""

    keys: tuple[str, ...]
    reference: str | None  #: the one reference case, or None when each group has its own (rows say which)
    tolerance: float
    rows: list[CompareRow]
    orders: list[ConvergenceOrder]
    recommended: str | None  #: the case at the recommended step of the cheapest converged ladder
    resolution_hz: float = math.nan  #: [Hz] amplitude-spectrum resolution of the reference (for the shifts)
    ladders: tuple[LadderConvergence, ...] = ()  #: grid-convergence verdicts of the step ladders
    group_keys: tuple[str, ...] = ()  #: the varied settings that make the groups (each with its own reference)

    @property
    def steps_compared(self) -> bool:
        """Whether the study compares solver steps (a step ladder, or ``solver.step`` among the keys)."""
        return bool(self.ladders) or "solver.step" in self.keys


def _step_of(entry: CaseSummary) -> float:
    value = case_setting(entry, "solver.step")
    return float(value) if value is not None else math.inf


def _rms_rel(reference: TimeSeries, other: TimeSeries, column: str) -> float:
    t = reference.time
    mask = (t >= other.time[0]) & (t <= other.time[-1])
    ref = reference[column][mask]
    diff = np.interp(t[mask], other.time, other[column]) - ref
    scale = float(np.sqrt(np.mean(ref**2))) if ref.size else 0.0
    return float(np.sqrt(np.mean(diff**2))) / scale if scale > 0 else math.nan


def _peak_frequency(series: TimeSeries, column: str) -> float:
    series, _ = uniform_series(series)
    spectrum = amplitude_spectrum(series[column], 1.0 / series.sample_step)
    return spectral_peak(spectrum.frequency_hz, spectrum.amplitude, fmin_hz=spectrum.resolution_hz).frequency_hz


def observed_order(steps: Sequence[float], differences: Sequence[float]) -> float:
    """Observed convergence order from a ladder of steps [-].

    Parameters
    ----------
    steps : sequence of float
        Steps h_i [s], coarse to fine, one per difference (the coarser step of each pair).
    differences : sequence of float
        abs(f(h_i) - f(h_i+1)) of a result f between consecutive steps. For f = f0 + C h^p and a
        constant step ratio these are C (1 - r^-p) h_i^p, so the slope of log(difference) over
        log(step) is p exactly.

    Returns
    -------
    float
        The least-squares slope; NaN with fewer than two positive differences.
    """
    pairs = [(h, e) for h, e in zip(steps, differences) if h > 0 and e > 0 and math.isfinite(e)]
    if len(pairs) < 2:
        return math.nan
    h, e = np.log(np.array(pairs)).T
    return float(np.polyfit(h, e, 1)[0])


def _ladders(
    entries: Sequence[CaseSummary], configs: Mapping[str, Mapping] | None = None
) -> dict[str, list[CaseSummary]]:
    """Cases that differ only in solver.step (>= 3 distinct steps), coarse to fine, keyed by the rest.

    "The rest" is the case's whole resolved configuration where its config.json is given
    (``configs``), else its summary parameters and solver record.
    """
    groups: dict[str, list[CaseSummary]] = {}
    for entry in entries:
        rest = {k: v for k, v in _settings(entry, configs).items() if k not in _STEP_KEYS}
        groups.setdefault(json.dumps(rest, sort_keys=True, default=str), []).append(entry)
    ladders = {}
    for members in groups.values():
        if len({_step_of(m) for m in members}) >= 3:
            label = _ladder_label(members, groups, configs)
            ladders[label if label not in ladders else f"{label} ({members[0].name})"] = sorted(
                members, key=_step_of, reverse=True
            )
    return ladders


#: the keys a step ladder varies (the step) or that do not make its cases different
_STEP_KEYS = ("solver.step", "solver.end_time", "solver.output_step")


def _settings(entry: CaseSummary, configs: Mapping[str, Mapping] | None) -> dict[str, Any]:
    """A case's resolved values: its config.json where given, else its summary parameters and solver record."""
    record = (configs or {}).get(entry.name)
    if record:
        return {k: (v.get("value") if isinstance(v, Mapping) else v) for k, v in record.items()}
    return {**(entry.parameters or {}), **{f"solver.{k}": v for k, v in (entry.solver or {}).items()}}


def _differs(a: Any, b: Any) -> bool:
    """Whether two settings differ; two NaN (a medium property a paper-driven case leaves unset) do not."""
    both_nan = isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)
    return not both_nan and a != b


def _ladder_label(
    members: Sequence[CaseSummary],
    groups: Mapping[str, list[CaseSummary]],
    configs: Mapping[str, Mapping] | None = None,
) -> str:
    """What sets a ladder apart: the settings in which its cases differ from the other cases."""
    first = _settings(members[0], configs)
    others = [_settings(m, configs) for group in groups.values() for m in group if m not in members]
    varied = [k for k in first if k not in _STEP_KEYS and any(_differs(o.get(k), first[k]) for o in others)]
    label = ", ".join(f"{k}={first[k]}" for k in varied)
    if not label:
        label = ", ".join(
            f"solver.{k}={v}" for k, v in (members[0].solver or {}).items() if k in ("type", "spectral_radius")
        )
    return label or members[0].name


def _ladder_orders(
    label: str, ladder: list[CaseSummary], series: Mapping[str, TimeSeries] | None
) -> list[ConvergenceOrder]:
    steps = tuple(_step_of(m) for m in ladder)
    pairs = list(zip(ladder, ladder[1:]))
    orders = []
    for metric in COMPARE_PEAKS:
        if values_known(ladder, metric):
            diffs = tuple(abs(a.peak(metric) - b.peak(metric)) for a, b in pairs)
            orders.append(ConvergenceOrder(label, steps, metric, diffs, observed_order(steps[:-1], diffs)))
    if series and all(m.name in series for m in ladder):
        for key in COMPARE_QUANTITIES:
            column = QUANTITY_BY_KEY[key].column
            # relative RMS of each solution against the next finer one, on the finer one's grid
            diffs = tuple(_rms_rel(series[b.name], series[a.name], column) for a, b in pairs)
            orders.append(ConvergenceOrder(label, steps, f"RMS {key}", diffs, observed_order(steps[:-1], diffs)))
    return orders


def compare_cases(
    entries: Sequence[CaseSummary],
    keys: Sequence[str],
    series: Mapping[str, TimeSeries] | None = None,
    *,
    reference: str | None = None,
    tolerance: float = 0.02,
    configs: Mapping[str, Mapping] | None = None,
) -> Comparison:
    """Compare each case with the reference case on the settings named by ``keys``.

    Parameters
    ----------
    entries : sequence of CaseSummary
        Summary case entries.
    keys : sequence of str
        The study's ``compare:`` dotted keys (e.g. ``solver.type``, ``solver.step``).
    series : mapping, optional
        Case name -> time series; without it RMS differences, spectral shifts and RMS orders are skipped.
    reference : str, optional
        Name of one reference case for every case; default per group (see the module), the ok case
        with the finest ``solver.step`` (first listed on ties).
    tolerance : float
        [-] largest relative peak difference of a recommended setting.
    configs : mapping, optional
        Case name -> config.json, for compare keys the summary does not list.

    Returns
    -------
    Comparison
        Rows per case, observed convergence orders of step ladders, the recommended case.
    """
    ok = [e for e in entries if e.ok]
    configs = configs or {}
    group_keys = () if reference is not None else tuple(_group_keys(ok, keys, configs))
    reference_of = {
        e.name: reference if reference is not None else min(members, key=_step_of).name
        for members in _groups(ok, group_keys, configs)
        for e in members
    }
    by_name = {e.name: e for e in ok}
    if not ok or any(r not in by_name for r in reference_of.values()):
        return Comparison(tuple(keys), reference, tolerance, [], [], None)
    series = series or {}
    ref_freq = {
        r: {q: _peak_frequency(series[r], QUANTITY_BY_KEY[q].column) for q in COMPARE_QUANTITIES}
        for r in set(reference_of.values())
        if r in series
    }
    first = reference_of[ok[0].name]
    rows = []
    for entry in entries:  # a failed case (no peaks) is listed against the first group's reference
        ref = reference_of.get(entry.name, first)
        rows.append(_compare_row(entry, by_name[ref], keys, series, ref_freq.get(ref, {}), configs))
    ladders = _ladders(ok, configs)
    orders = [o for label, ladder in ladders.items() for o in _ladder_orders(label, ladder, series)]
    verdicts = tuple(
        ladder_convergence(label, ladder, tolerance, _family(ladder[0], configs)) for label, ladder in ladders.items()
    )
    recommended = _recommended_case(verdicts, {r.name: r for r in rows})
    resolution = 1.0 / (series[first].time[-1] - series[first].time[0]) if first in series else math.nan
    distinct = set(reference_of.values())
    return Comparison(
        tuple(keys),
        first if len(distinct) == 1 else None,
        tolerance,
        rows,
        orders,
        recommended,
        resolution,
        verdicts,
        group_keys,
    )


#: settings that never make cases physically different (how long and how densely they are recorded)
_RECORD_KEYS = ("solver.end_time", "solver.output_step")


def _group_keys(ok: Sequence[CaseSummary], keys: Sequence[str], configs: Mapping[str, Mapping]) -> list[str]:
    """The varied settings not compared and not determined by the compared ones: what makes a group.

    A setting that moves with the compared keys (a ring's points per element chosen with its element
    count) belongs to the comparison; one that varies at fixed compared values (the speed of a
    trigger comparison) sets the groups.
    """
    settings = {e.name: _settings(e, configs) for e in ok}
    compared = {e.name: json.dumps([case_setting(e, k, configs.get(e.name)) for k in keys], default=str) for e in ok}
    names = sorted(set().union(*settings.values())) if settings else []
    found = []
    for key in names:
        if key in keys or key in _RECORD_KEYS:
            continue
        values = {n: json.dumps(s.get(key), sort_keys=True, default=str) for n, s in settings.items()}
        if len(set(values.values())) < 2:
            continue
        per_combination: dict[str, set[str]] = {}
        for name, combo in compared.items():
            per_combination.setdefault(combo, set()).add(values[name])
        if any(len(v) > 1 for v in per_combination.values()):
            found.append(key)
    return found


def _groups(
    ok: Sequence[CaseSummary], group_keys: Sequence[str], configs: Mapping[str, Mapping]
) -> list[list[CaseSummary]]:
    """The cases by their values of ``group_keys``, in the order first listed."""
    groups: dict[str, list[CaseSummary]] = {}
    for entry in ok:
        settings = _settings(entry, configs)
        label = json.dumps([settings.get(k) for k in group_keys], sort_keys=True, default=str)
        groups.setdefault(label, []).append(entry)
    return list(groups.values())


def ladder_convergence(
    label: str, ladder: Sequence[CaseSummary], tolerance: float, family: str = ""
) -> LadderConvergence:
    """Grid convergence of every known peak of a step ladder, and the step good for all of them."""
    fine_first = sorted(ladder, key=_step_of)
    steps = tuple(_step_of(m) for m in fine_first)
    peaks = {
        metric: grid_convergence(steps, [m.peak(metric) for m in fine_first], tolerance=tolerance)
        for metric in COMPARE_PEAKS
        if values_known(fine_first, metric)
    }
    chosen = [c.recommended_step for c in peaks.values()]
    step = min(chosen) if peaks and all(s is not None for s in chosen) else None
    case = fine_first[steps.index(step)].name if step is not None else None
    return LadderConvergence(label, tuple(m.name for m in fine_first), steps, peaks, step, case, family)


#: settings that make a numerical method (one family of ladders); the rest is the physical case
_METHOD_SECTIONS = ("solver.", "contact.")


def _family(entry: CaseSummary, configs: Mapping[str, Mapping] | None) -> str:
    """The solver and contact settings of a ladder apart from the step: ladders of one family differ
    only in the physical case (speed, centre of mass, ...), so one step must serve all of them."""
    method = {
        k: v for k, v in _settings(entry, configs).items() if k.startswith(_METHOD_SECTIONS) and k not in _STEP_KEYS
    }
    return json.dumps(method, sort_keys=True, default=str)


def _recommended_case(verdicts: Sequence[LadderConvergence], rows: Mapping[str, CompareRow]) -> str | None:
    """The recommended case: in each family of ladders (same method, different physical cases) the step
    that every ladder of the family accepts; of the families converged throughout, the one whose
    recommended runs were cheapest (wall time); named by its first ladder's case at that step."""
    families: dict[str, list[LadderConvergence]] = {}
    for verdict in verdicts:
        families.setdefault(verdict.family, []).append(verdict)
    candidates = []
    for members in families.values():
        if any(m.recommended_step is None for m in members):
            continue
        step = min(m.recommended_step for m in members)
        cases = [m.cases[m.steps_s.index(step)] for m in members]
        cost = sum(rows[name].wall_time_s or 0.0 for name in cases)
        candidates.append((cost, cases[0]))
    return min(candidates)[1] if candidates else None


def _compare_row(entry: CaseSummary, ref: CaseSummary, keys, series, ref_freq, configs) -> CompareRow:
    name = entry.name
    settings = {k: case_setting(entry, k, configs.get(name)) for k in keys}
    peaks, rms, shift = {}, {}, {}
    if entry.ok:
        for metric in COMPARE_PEAKS:
            if values_known([entry, ref], metric) and ref.peak(metric):
                peaks[metric] = (entry.peak(metric) - ref.peak(metric)) / abs(ref.peak(metric))
        if name in series and ref.name in series:
            for q in COMPARE_QUANTITIES:
                column = QUANTITY_BY_KEY[q].column
                rms[q] = _rms_rel(series[ref.name], series[name], column)
                shift[q] = _peak_frequency(series[name], column) - ref_freq[q]
    stats = entry.statistics
    return CompareRow(
        name,
        settings,
        entry.status,
        stats.wall_time_s if stats else None,
        stats.newton_iterations if stats else None,
        stats.steps if stats else None,
        peaks,
        rms,
        shift,
        ref.name,
    )
