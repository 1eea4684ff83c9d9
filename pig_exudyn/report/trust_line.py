"""The report's trust line per case: converged or not, the energy balance against the weld event, the drive, warnings.

The first table of the findings block. Each row is a case's ``trust`` record
(:class:`~pig_exudyn.results.trust.CaseTrust`, written when the case ran); a folder written before the
record gets it here from the case's configuration and, where the time series is there, from the series
(:func:`pig_exudyn.analysis.trust.case_trust`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from pig_exudyn.analysis.case_analysis import CaseAnalysis
from pig_exudyn.analysis.coverage import load_coverage
from pig_exudyn.analysis.trust import case_trust, measured_trust
from pig_exudyn.report.tables import Table
from pig_exudyn.results.formatting import format_value
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.trust import CaseTrust

TITLE = "How far to trust each case"
NOTE = (
    "Converged: inside the box the convergence studies covered (drive mode and speed, bead height, contact law "
    "and stiffness, the disc's springs and dampers, the fine step), else the nearest covered value of each "
    "setting outside and how far it lies. Energy: the energy balance's largest drift over the weld passage "
    "(5 ms before the front disc's contact to 50 ms after the rear disc's) against the weld event's energy, the "
    "kinetic-energy dip over it. Drive's share: the drive's own push at the instant of the raw axial peak, over "
    "that peak (it acts along the axis: no direct part in a vertical or pitch peak)."
)


def flat_config(config: Mapping[str, Mapping[str, Any]] | None) -> dict[str, Any] | None:
    """Dotted key -> SI value of a case's ``config.json``; None if it lacks a key of the coverage box."""
    flat = {key: item["value"] for key, item in (config or {}).items()}
    return flat if all(b.key in flat for b in load_coverage().bounds) else None


def report_trust(
    entry: CaseSummary, config: Mapping[str, Mapping[str, Any]] | None, case: CaseAnalysis | None
) -> CaseTrust:
    """The trust record of a case: its stored one, completed from its configuration and series where missing."""
    measured = None
    if case is not None and entry.ok and entry.trust.passage_window_s is None:  # a folder from before the record
        measured = measured_trust(case.series, entry)
    return case_trust(entry, flat_config(config), entry.extra.get("warnings") or (), measured)


def converged_text(trust: CaseTrust) -> str:
    """ "yes" or "no: <key> <value>, nearest <covered> (<distance> away)" per setting outside."""
    if trust.converged is None:
        return "not checked"
    if trust.converged:
        return "yes (inside the coverage)"
    coverage = load_coverage()
    parts = []
    for key, nearest in trust.coverage_nearest.items():
        distance = trust.coverage_distance_rel.get(key)
        if distance is None:
            parts.append(f"{key}: converged only for {nearest}")
        else:
            parts.append(f"{key}: nearest {coverage.bound(key).show(nearest)}, {100 * distance:.3g} % away")
    return "no: " + "; ".join(parts)


def energy_text(trust: CaseTrust) -> str:
    """ "2.9 mJ of a 0.92 J kinetic-energy dip (0.32 %)"; a dash without the energy sensors."""
    if trust.energy_drift_j is None or trust.weld_event_energy_j is None:
        return "—"
    ratio = trust.energy_residual_of_weld_event
    share = f" ({100 * ratio:.2g} %)" if ratio is not None else ""
    return (
        f"{format_value(1e3 * trust.energy_drift_j, 2)} mJ of a {format_value(trust.weld_event_energy_j, 2)} J "
        f"kinetic-energy dip{share}"
    )


def drive_text(trust: CaseTrust) -> str:
    """ "paper: 89 % of the axial peak" (the centre of mass's); the mode alone without the series."""
    mode = trust.drive_mode or "—"
    share = trust.drive_share_of_peak.get("peak_axial_acc_com_g")
    return mode if share is None else f"{mode}: {100 * share + 0.0:.3g} % of the raw axial peak"


def trust_table(
    entries: Sequence[CaseSummary], configs: Mapping[str, Mapping], cases: Sequence[CaseAnalysis]
) -> Table | None:
    """One row per case: converged, energy against the weld event, drive and its share, warnings."""
    if not entries:
        return None
    analysed = {c.name: c for c in cases}
    rows = []
    for entry in entries:
        trust = report_trust(entry, configs.get(entry.name), analysed.get(entry.name))
        rows.append(
            [
                entry.name,
                converged_text(trust),
                energy_text(trust),
                drive_text(trust),
                "; ".join(trust.warnings) or "none",
            ]
        )
    columns = ["case", "converged", "energy drift / weld event", "drive: its share", "warnings"]
    return Table(TITLE, columns, rows, NOTE)
