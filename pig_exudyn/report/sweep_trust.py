"""The sweep report's trust summary: the cases inside and outside the convergence coverage, the largest energy
drift against its weld event, the drive modes; and each case's verdict for the case table.

The study report gives every case its trust line (:mod:`pig_exudyn.report.trust_line`); a sweep of
dozens of cases gets it summed up on its first screen instead (:func:`trust_summary`) and the
verdict of each line (:func:`~pig_exudyn.report.trust_line.converged_text`) as a column of its case
table (:func:`trust_verdicts`). Both read the ``trust`` key of each case's summary entry
(:class:`~pig_exudyn.results.trust.CaseTrust`, written when the case ran); a summary written before
that key reads "not recorded" (the sweep report reads no time series to fill it in).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from typing import Any

from pig_exudyn.analysis.coverage import load_coverage
from pig_exudyn.report.tables import Table
from pig_exudyn.report.trust_line import converged_text, energy_text
from pig_exudyn.results.formatting import format_value
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.trust import CaseTrust

TITLE = "How far to trust the cases"
MAX_OUTSIDE_LINES = 3  #: settings (key and value) outside the coverage named one per line; the rest are counted
NOT_RECORDED = "not recorded"
VERDICT_COLUMN = "converged"  #: the case table's column of each case's verdict
AXIAL_PEAK = "peak_axial_acc_com_g"  #: the peak whose drive share the summary quotes (the trust line's)


def _show(key: str, value: Any) -> str:
    """A setting's value in the coverage bound's unit (``"0.5 m/s"``); a choice as it is."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    try:
        return load_coverage().bound(key).show(float(value))
    except StopIteration:  # a record from a coverage that had this key: its SI value
        return format_value(value, 4)


def _outside_label(key: str, value: Any, nearest: Any, distance: float | None) -> str:
    """ "drive.velocity 0.5 m/s (nearest covered 1.5 m/s)"; a choice: "contact.law kelvin (covered: impact)"."""
    if distance is None:
        return f"{key}{'' if value is None else ' ' + str(value)} (covered: {nearest})"
    where = f"nearest covered {_show(key, nearest)}"
    if value is None:  # the case's value neither in its config.json nor among its summarised parameters
        return f"{key} ({where}, {100 * distance:.3g} % away)"
    return f"{key} {_show(key, value)} ({where})"


def outside_lines(
    entries: Sequence[CaseSummary], values: Mapping[str, Mapping[str, Any]], limit: int = MAX_OUTSIDE_LINES
) -> list[str]:
    """One line per setting and value that takes cases out of the coverage (most cases first), then a count.

    ``values`` is case name -> dotted key -> SI value (the tidy table's rows); a key it lacks is read
    from the entry's summarised parameters, else the line names the distance only.
    """
    cases: dict[str, list[str]] = {}
    for entry in entries:
        trust = entry.trust
        for key, nearest in trust.coverage_nearest.items():
            value = values.get(entry.name, {}).get(key, entry.parameter(key))
            label = _outside_label(key, value, nearest, trust.coverage_distance_rel.get(key))
            cases.setdefault(label, []).append(entry.name)
    ranked = sorted(cases.items(), key=lambda item: (-len(item[1]), item[0]))
    lines = [f"{label}: {_count(len(names), 'case')}" for label, names in ranked[:limit]]
    rest = ranked[limit:]
    if rest:
        count = len({name for _, names in rest for name in names})
        lines.append(f"… and {_count(len(rest), 'more value')} outside, in {_count(count, 'case')}")
    return lines


def _count(n: int, what: str) -> str:
    """ "1 case", "3 cases"."""
    return f"{n} {what}{'s' * (n != 1)}"


def coverage_text(entries: Sequence[CaseSummary]) -> str:
    """ "12 of 32 cases outside the convergence coverage, 20 inside"; "...: not recorded" without trust records."""
    verdicts = Counter(e.trust.converged for e in entries)
    recorded = verdicts[True] + verdicts[False]
    if not recorded:
        return f"Convergence coverage: {NOT_RECORDED}"
    unknown = f", {len(entries) - recorded} not recorded" if recorded < len(entries) else ""
    if not verdicts[False]:
        return f"all {recorded} of {len(entries)} cases inside the convergence coverage{unknown}"
    return (
        f"{verdicts[False]} of {len(entries)} cases outside the convergence coverage, {verdicts[True]} inside{unknown}"
    )


def largest_drift_text(entries: Sequence[CaseSummary]) -> str:
    """The largest energy drift against its weld event's energy, with its case; "not recorded" if no case has one."""
    rated = [(e.trust.energy_residual_of_weld_event, e) for e in entries]
    rated = [(ratio, e) for ratio, e in rated if ratio is not None]
    if not rated:
        return NOT_RECORDED
    _, worst = max(rated, key=lambda item: item[0])
    return f"{energy_text(worst.trust)}, case {worst.name}"


def drive_modes_text(entries: Sequence[CaseSummary]) -> str:
    """ "paper (32 cases; its push 87-92 % of the raw axial peak)", one part per drive mode."""
    modes: dict[str, list[CaseTrust]] = {}
    for entry in entries:
        mode = entry.trust.drive_mode or entry.parameter("drive.mode")
        if mode is not None:
            modes.setdefault(str(mode), []).append(entry.trust)
    parts = []
    for mode, records in modes.items():
        shares = [100 * t.drive_share_of_peak[AXIAL_PEAK] for t in records if AXIAL_PEAK in t.drive_share_of_peak]
        share = ""
        if shares:
            low, high = min(shares), max(shares)
            span = f"{low:.3g}" if f"{low:.3g}" == f"{high:.3g}" else f"{low:.3g}-{high:.3g}"
            share = f"; its push {span} % of the raw axial peak"
        parts.append(f"{mode} ({_count(len(records), 'case')}{share})")
    return ", ".join(parts) or NOT_RECORDED


def trust_summary(entries: Sequence[CaseSummary], values: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    """What the sweep report's first screen says about trust: ``title``, ``coverage``, ``outside`` (lines),
    ``energy`` and ``drive`` (texts)."""
    return {
        "title": TITLE,
        "coverage": coverage_text(entries),
        "outside": outside_lines(entries, values),
        "energy": largest_drift_text(entries),
        "drive": drive_modes_text(entries),
    }


def trust_verdicts(entries: Sequence[CaseSummary]) -> dict[str, str]:
    """Case name -> its trust line's verdict ("yes (inside the coverage)", "no: <key>: nearest ...", "not recorded")."""
    return {e.name: converged_text(e.trust) if e.trust.converged is not None else NOT_RECORDED for e in entries}


def with_verdicts(cases: Table, entries: Sequence[CaseSummary]) -> Table:
    """The case table (first column: the case) with a ``converged`` column of each case's verdict after its status."""
    verdicts = trust_verdicts(entries)
    at = cases.columns.index("status") + 1 if "status" in cases.columns else 1
    rows = [[*row[:at], verdicts.get(row[0], NOT_RECORDED), *row[at:]] for row in cases.rows]
    return Table(cases.title, [*cases.columns[:at], VERDICT_COLUMN, *cases.columns[at:]], rows, cases.note)
