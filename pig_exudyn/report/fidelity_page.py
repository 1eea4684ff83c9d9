"""The fidelity page: every number and claim of the paper beside each parameter set, and what decides them.

Reads result folders only (no Exudyn): the velocity and centre-of-mass studies and the modes of
each parameter set, the screening study (:func:`pig_exudyn.analysis.fidelity.screen`) and the
calibration folders. Writes ``fidelity.md``, ``fidelity.html``, ``fidelity.json`` (every number of the
page) and ``fidelity_figures/*.png``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import CaseAnalysis, ReportOptions, analyse_case, report_options
from pig_exudyn.analysis.claims import HOLDS, ClaimResult
from pig_exudyn.analysis.fidelity import (
    GROWTH,
    AxialShare,
    PaperRow,
    Screening,
    axial_share,
    claim_verdicts,
    is_headline,
    joint_holds,
    paper_rows,
    ranking,
    relative_error,
    screen,
    within,
)
from pig_exudyn.analysis.modal import load_table2
from pig_exudyn.analysis.paper_values import PaperComparison, load_paper_values
from pig_exudyn.config.design import Design, design_from_record
from pig_exudyn.config.fidelity_spec import FidelitySpec, SetEvidence
from pig_exudyn.report.plots import save_figure
from pig_exudyn.report.study_report import analyse_study, load_result
from pig_exudyn.report.text_reports import markdown_twin
from pig_exudyn.results.files import write_json_atomic, write_text_atomic
from pig_exudyn.results.formatting import format_value
from pig_exudyn.results.summary import read_study_summary

FIGURES = "fidelity_figures"
SCREENING_VALUES = "screening_values.json"  #: the paper rows of every screening case, kept beside the page
#: Groups of screened numbers the page counts as reproduced together (label, output keys)
JOINT_GROUPS = (
    (
        "the Sec. 5.1 axial peaks at 1.5, 2.5 and 3.5 m/s",
        tuple(f"axial_peak_v{v}|peak |x|, record|step" for v in ("1.5", "2.5", "3.5")),
    ),
    (
        "the axial peak's growth 1.5 -> 2.5 m/s and 2.5 -> 3.5 m/s",
        ("axial_growth_2.5/1.5|step", "axial_growth_3.5/2.5|step"),
    ),
    (
        "every Sec. 5.1 peak at 1.5 m/s (axial; vertical front, rear; pitch front, rear)",
        (
            "axial_peak_v1.5|peak |x|, record|step",
            "vertical_max_front_v1.5|maximum, front disc|step",
            "vertical_max_rear_v1.5|maximum, rear disc|step",
            "pitch_min_front_v1.5|minimum, front disc|step",
            "pitch_max_rear_v1.5|maximum, rear disc|step",
        ),
    ),
    ("Table 2's modes 4-8", tuple(f"table2_mode{n}" for n in range(4, 9))),
)
HEADLINE_SCREENED = (
    "axial_peak_v1.5",
    "axial_peak_v2.5",
    "axial_peak_v3.5",
    GROWTH,
    "vertical_max_front_v1.5",
    "pitch_max_rear_v1.5",
    "axial_fundamental_v1.5",
)  #: the outputs whose ranking the page shows


@dataclass
class SetReading:
    """A parameter set's numbers: the paper rows of its studies, its Table 2 match and its claims."""

    name: str
    rows: dict[str, PaperRow]
    table2: dict[int, float]  #: Table 2 order -> model frequency [Hz]
    claims: list[ClaimResult]
    notes: list[str] = field(default_factory=list)
    shares: list[AxialShare] = field(default_factory=list)  #: the axial peak of each case: drive or discs


def screening_design(folder: Path) -> Design | None:
    """Return the design of a screening study's summary, or None if it has none.

    Parameters
    ----------
    folder : Path
        The screening study's result folder.

    Returns
    -------
    Design or None
        The design of its ``summary.json`` record.
    """
    record = read_study_summary(folder).extra.get("design")
    return design_from_record(record) if isinstance(record, dict) else None


def read_set(evidence: SetEvidence, options: ReportOptions, kept: Mapping[str, Any] | None = None) -> SetReading:
    """Analyse a set's studies (every ok case) and read its Table 2 match.

    Where a study's time series are missing (they are not committed: a clean checkout has none) and
    ``kept`` holds this set's numbers from the page's last build (its ``fidelity.json`` entry), those
    are used, and the page says so.
    """
    studies: list[list[CaseAnalysis]] = []
    notes: list[str] = []
    for folder in evidence.studies:
        analysed, skipped = analyse_study(load_result(folder), options)
        studies.append(analysed)
        notes.extend(skipped)
    if notes and kept:
        return _kept_set(evidence, kept)
    cases = [case for study in studies for case in study]
    rows = {r.key: r for r in paper_rows(cases, load_paper_values(), options)}
    shares = [share for share in map(axial_share, cases) if share is not None]
    shares = list({(s.velocity, s.com): s for s in shares}.values())  # the shared 1.5 m/s middle case once
    return SetReading(evidence.name, rows, _table2(evidence.modes), claim_verdicts(studies), notes, shares)


def _kept_set(evidence: SetEvidence, kept: Mapping[str, Any]) -> SetReading:
    """A set's reading from the page's last build (``fidelity.json``), its Table 2 match read anew."""
    rows = {r.key: r for r in rows_from_record({"cases": {"kept": kept.get("values", [])}})["kept"]}
    claims = [
        ClaimResult(
            c["id"],
            c.get("claim", c["id"]),
            c.get("source", ""),
            c.get("threshold", ""),
            c["status"],
            c.get("evidence", ""),
        )
        for c in kept.get("claims", [])
    ]
    shares = [
        AxialShare(a["case"], a["velocity"], a["com"], a["peak_g"], a["time_s"], a["drive_g"], a["drive_max_g"])
        for a in kept.get("axial_peak_shares", [])
    ]
    note = (
        "numbers kept from this page's last build (fidelity.json): the studies' time series are not in this "
        "checkout; `pig-exudyn run` them again to read the numbers anew"
    )
    return SetReading(evidence.name, rows, _table2(evidence.modes), claims, [note], shares)


def _table2(folder: Path | None) -> dict[int, float]:
    if folder is None:
        return {}
    record = json.loads((folder / "modes.json").read_text(encoding="utf-8"))
    case = next((c for c in record.get("cases", []) if c.get("status") == "ok"), None)
    if case is None:
        return {}
    return {
        int(m["table2_order"]): float(m["model_hz"])
        for m in case.get("table2_match", [])
        if m.get("model_hz") is not None
    }


def read_calibration(folder: Path) -> dict[str, Any]:
    """A calibration folder's ``calibration.json`` (its record as ``pig-exudyn calibrate`` wrote it)."""
    record = json.loads((folder / "calibration.json").read_text(encoding="utf-8"))
    record["folder"] = folder.name
    return record


# ---------------------------------------------------------------- the page


def write_fidelity_page(
    spec: FidelitySpec,
    out_dir: Path,
    *,
    screening_modes: Mapping[int, Mapping[str, float]] | None = None,
    screening_values: Mapping[str, Any] | None = None,
    kept_page: Mapping[str, Any] | None = None,
    options: ReportOptions | None = None,
) -> dict[str, Path]:
    """Write the page's files into ``out_dir``; returns them by kind (md, html, json).

    ``screening_values`` is an earlier page's ``screening_values.json`` (the paper rows of every
    screening case), used for cases whose time series the screening folder no longer holds;
    ``kept_page`` its ``fidelity.json``, whose set entries stand in for studies without time series.

    Parameters
    ----------
    spec : FidelitySpec
        The fidelity file: the parameter sets' result folders, calibrations, screening study.
    out_dir : Path
        The page's folder.
    screening_modes : mapping, optional
        Screening point -> Table 2 target name -> frequency [Hz].
    screening_values : mapping, optional
        An earlier page's ``screening_values.json``.
    kept_page : mapping, optional
        An earlier page's ``fidelity.json``.
    options : ReportOptions, optional
        The report options; default the defaults.

    Returns
    -------
    dict of str to Path
        The files written, by kind.
    """
    out_dir = Path(out_dir)
    options = options or report_options(None)
    values = load_paper_values()
    kept_sets = (kept_page or {}).get("sets", {})
    sets = [read_set(evidence, options, kept_sets.get(evidence.name)) for evidence in spec.sets]
    cached = rows_from_record(screening_values or {})
    screening, case_rows, screening_notes = _screening(spec, options, screening_modes or {}, cached)
    if case_rows:
        write_json_atomic(out_dir / SCREENING_VALUES, rows_record(case_rows))

    calibrations = [read_calibration(folder) for folder in spec.calibrations]
    figures = _figures(out_dir / FIGURES, sets, screening, spec.tolerance)
    markdown = _markdown(spec, values, sets, screening, calibrations, figures, screening_notes)
    md = out_dir / "fidelity.md"
    write_text_atomic(md, markdown)
    html = markdown_twin(md, "Fidelity to the paper", provenance=[("fidelity file", Path(spec.source).name)])
    record = out_dir / "fidelity.json"
    write_json_atomic(record, _record(spec, sets, screening, calibrations))
    return {"md": md, "html": html, "json": record}


def _screening(
    spec: FidelitySpec,
    options: ReportOptions,
    modes: Mapping[int, Mapping[str, float]],
    cached: Mapping[str, Sequence[PaperComparison]],
):
    """The screening read point by point, and the paper rows of each case (to keep beside the page).

    A case's rows come from its time series where the folder holds it, else from ``cached`` (the
    page's own ``screening_values.json``: the series are not committed, a clean checkout has none).
    """
    if spec.screening is None:
        return None, {}, []
    design = screening_design(spec.screening)
    if design is None:
        return None, {}, []
    result = load_result(spec.screening)
    values = load_paper_values()
    ok = [entry for entry in result.summary.cases if entry.ok]
    case_rows, missing = {}, []
    for entry in ok:
        if result.has_series(entry.name):
            case_rows[entry.name] = paper_rows(
                [analyse_case(entry, result.series(entry.name), options)], values, options
            )
        elif entry.name in cached:
            case_rows[entry.name] = list(cached[entry.name])
        else:
            missing.append(entry.name)
    notes = (
        [
            f"{len(missing)} screening case(s) without time series or kept values, left out: "
            + ", ".join(missing[:5])
            + (", ..." if len(missing) > 5 else "")
        ]
        if missing
        else []
    )
    failed = len(result.summary.cases) - len(ok)
    table2 = {f"table2_mode{m.order}": m.frequency_hz for m in load_table2().modes if m.fitted}
    screening = screen(design, ok, case_rows, failed_cases=failed, modes=modes, table2=table2, values=values)
    return screening, case_rows, notes


def _json_number(value: Any) -> float | None:
    """A number for JSON: None where it is unknown (NaN has no JSON form)."""
    return float(value) if value is not None and math.isfinite(float(value)) else None


def _from_json(value: Any) -> float:
    """The inverse of :func:`_json_number`: NaN where JSON holds None."""
    return math.nan if value is None else float(value)


def rows_record(case_rows: Mapping[str, Sequence[PaperComparison]]) -> dict[str, Any]:
    """``screening_values.json``: every screening case's paper rows, enough to rebuild the page without series."""
    return {
        "cases": {
            name: [
                {
                    "id": r.value.id,
                    "what": r.what,
                    "unit": r.unit,
                    "paper": r.paper,
                    "step": _json_number(r.step),
                    "paper_rate": _json_number(r.paper_rate),
                    "filtered": _json_number(r.filtered),
                }
                for r in rows
            ]
            for name, rows in case_rows.items()
        }
    }


def rows_from_record(record: Mapping[str, Any]) -> dict[str, list[PaperComparison]]:
    """The rows of :func:`rows_record` again (paper values looked up by id; unknown ids dropped)."""
    by_id = {v.id: v for v in load_paper_values()}
    return {
        name: [
            PaperComparison(
                by_id[r["id"]],
                r["what"],
                r["unit"],
                float(r["paper"]),
                _from_json(r["step"]),
                _from_json(r["paper_rate"]),
                _from_json(r.get("filtered")),
            )
            for r in rows
            if r.get("id") in by_id
        ]
        for name, rows in dict(record.get("cases", {})).items()
    }


def _cell(value: float, paper: float, tolerance: float) -> str:
    if value is None or not math.isfinite(value):
        return "-"
    mark = " ✓" if within(value, paper, tolerance) else ""
    return f"{format_value(value, 3)} ({relative_error(value, paper):+.0%}){mark}"


def _paper_table(values, sets: Sequence[SetReading], tolerance: float) -> list[str]:
    keys = list(dict.fromkeys(k for s in sets for k in s.rows))
    head = ["paper value", "where", "what", "unit", "paper"] + [f"{s.name} (step / 250 Hz)" for s in sets]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key in keys:
        row = next(s.rows[key] for s in sets if key in s.rows)
        cells = [f"`{row.value.id}`", row.value.where, _md(row.what), row.unit, format_value(row.paper, 4)]
        for s in sets:
            r = s.rows.get(key)
            cells.append(
                "-" if r is None else f"{_cell(r.step, r.paper, tolerance)} / {_cell(r.paper_rate, r.paper, tolerance)}"
            )
        lines.append("| " + " | ".join(cells) + " |")
    table2 = load_table2()
    for mode in table2.modes:
        if mode.frequency_hz < 1e-3:
            continue
        cells = [f"Table 2 mode {mode.order}", "Table 2", "modal frequency", "Hz", format_value(mode.frequency_hz, 4)]
        cells += [_cell(s.table2.get(mode.order, math.nan), mode.frequency_hz, tolerance) for s in sets]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _counts(sets: Sequence[SetReading], tolerance: float) -> dict[str, tuple[int, int, int]]:
    """Per set: (quoted numbers within tolerance at step resolution, at 250 Hz, numbers compared)."""
    table2 = [m for m in load_table2().modes if m.frequency_hz > 1e-3]
    counts = {}
    for s in sets:
        step = sum(within(r.step, r.paper, tolerance) for r in s.rows.values())
        rate = sum(within(r.paper_rate, r.paper, tolerance) for r in s.rows.values())
        modes = sum(within(s.table2.get(m.order, math.nan), m.frequency_hz, tolerance) for m in table2)
        counts[s.name] = (step + modes, rate + modes, len(s.rows) + len(table2))
    return counts


def _claims_table(sets: Sequence[SetReading]) -> list[str]:
    ids = list(dict.fromkeys(c.id for s in sets for c in s.claims))
    head = ["claim", "source"] + [s.name for s in sets] + [f"evidence ({sets[-1].name})"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for cid in ids:
        found = [next((c for c in s.claims if c.id == cid), None) for s in sets]
        first = next(c for c in found if c is not None)
        last = found[-1]
        lines.append(
            "| "
            + " | ".join(
                [_md(first.claim), _md(first.source)]
                + [c.status if c else "-" for c in found]
                + [_md(last.evidence) if last else "-"]
            )
            + " |"
        )
    return lines


def _screening_section(screening: Screening, figures: Mapping[str, str], tolerance: float) -> list[str]:
    d = screening.design
    at = f", each at {d.at.key} = {', '.join(map(str, d.at.raw))}" if d.at is not None else ""
    lines = [
        f"{d.method} design: {d.trajectories} trajectories over {len(d.keys)} keys, {d.point_count} points{at}; "
        f"{screening.cases} cases, {screening.failed_cases} failed. Morris mu* is the mean absolute change "
        "of the response when one key moves over its whole range (in the response's unit), sigma its spread "
        "(interaction or non-linearity).",
        "",
    ]
    lines += [
        "### Ranking: the three keys that move each response most",
        "",
        "| response | unit | paper | screened range | 1st (mu*) | 2nd | 3rd |",
        "|---|---|---|---|---|---|---|",
    ]
    for output in screening.outputs:
        if not output.key.endswith("|step") and not output.key.startswith("table2_"):
            continue
        ranked = ranking(output)
        finite = output.values[np.isfinite(output.values)]
        spread = f"{format_value(finite.min(), 3)} - {format_value(finite.max(), 3)}" if finite.size else "-"
        top = [f"`{k}` ({format_value(m, 3)})" for k, m, _ in ranked[:3]] + ["-"] * 3
        lines.append(
            f"| {_md(output.label)} | {output.unit} | {format_value(output.paper, 4)} | {spread} | "
            + " | ".join(top[:3])
            + " |"
        )
    if "morris" in figures:
        lines += ["", f"![Morris mu* and sigma of the headline responses]({figures['morris']})"]
    if "growth" in figures:
        lines += ["", f"![Screening points: axial peak at 1.5 m/s against its growth to 3.5 m/s]({figures['growth']})"]
    lines += [
        "",
        "### Reproduced together",
        "",
        f"Points of the screening where every number of a group is within {tolerance:.0%} of the paper's at once "
        "(step resolution).",
        "",
        "| numbers | points |",
        "|---|---|",
    ]
    for label, keys in JOINT_GROUPS:
        holds = joint_holds(screening, keys, tolerance)
        lines.append(f"| {label} | {int(holds.sum())} of {screening.design.point_count} |")
    lines += [
        "",
        "### Where each claim holds in the screened ranges",
        "",
        f"A paper value holds where the point's value is within {tolerance:.0%} of it (step resolution). "
        "The preference columns give the share of points where it holds in the lower and upper half of the "
        "key's range, for the three keys whose halves differ most.",
        "",
        "| claim | source | holds at | keys that decide it (share lower half -> upper half) |",
        "|---|---|---|---|",
    ]
    for region in screening.claims:
        known = int(region.known.sum())
        keys = ", ".join(
            f"`{k}` {lo:.0%} -> {hi:.0%}"
            for k, lo, hi in region.strongest(3)
            if math.isfinite(lo) and math.isfinite(hi)
        )
        lines.append(f"| {_md(region.claim)} | {region.source} | {region.count} of {known} points | {keys or '-'} |")
    return lines


def _calibration_section(calibrations: Sequence[Mapping[str, Any]], tolerance: float) -> list[str]:
    """Per calibration: its fitted parameters (bounds, at a bound?) and its residuals, fitted and held out."""
    lines = []
    for record in calibrations:
        lines += [f"### {record.get('name', record['folder'])} (`{record['folder']}`)", ""]
        params = record.get("parameters") or []
        if params:
            lines += ["| fitted parameter | value | bounds | start | at a bound |", "|---|---|---|---|---|"]
            for p in params:
                unit = p.get("unit", "")
                lines.append(
                    f"| `{p['key']}` | {format_value(p['fitted'], 4)} {unit} | {format_value(p['min'], 3)} - "
                    f"{format_value(p['max'], 3)} {unit} | {format_value(p['start'], 3)} | "
                    f"{'**yes**' if p.get('at_bound') else 'no'} |"
                )
        rows = [*(record.get("targets") or []), *(record.get("held_out") or [])]
        if rows:
            lines += [
                "",
                "| target | role | reading | paper | start | fitted | residual | within |",
                "|---|---|---|---|---|---|---|---|",
            ]
            for t in rows:
                paper = t.get("paper") or {}
                residual = t.get("residual_fitted")
                lines.append(
                    f"| {t['name']} | {t.get('role', '-')} | {paper.get('reading', '-')} | "
                    f"{format_value(t.get('target'), 4)} {t.get('unit', '')} | "
                    f"{format_value(t.get('model_start'), 4)} | {format_value(t.get('model_fitted'), 4)} | "
                    f"{f'{100 * residual:+.1f} %' if isinstance(residual, (int, float)) else '-'} | "
                    f"{'yes' if t.get('within_tolerance') else 'no'} |"
                )
        rms = record.get("weighted_rms_relative_residual")
        rms_text = f"{100 * rms:.1f} %" if isinstance(rms, (int, float)) else "-"
        lines += [
            "",
            f"Weighted rms relative residual of the fitted targets {rms_text}; "
            f"{record.get('evaluations', '-')} model evaluations; wall time "
            f"{format_value(record.get('wall_time_s'), 3)} s; optimizer status "
            f"{record.get('status', '')}",
            "",
        ]
    return lines


def _unreproduced(sets: Sequence[SetReading], screening: Screening | None, tolerance: float) -> list[str]:
    """Claims and headline numbers no set reproduces, each with the evidence of why."""
    lines = []
    regions = {r.id: r for r in screening.claims} if screening is not None else {}
    for cid in dict.fromkeys(c.id for s in sets for c in s.claims):
        found = [next((c for c in s.claims if c.id == cid), None) for s in sets]
        if any(c is not None and c.status == HOLDS for c in found):
            continue
        first = next(c for c in found if c is not None)
        if first.status == "not applicable":
            continue
        region = regions.get(cid)
        if region is not None:
            where = f"it holds at {region.count} of {int(region.known.sum())} screening points"
            if region.count and region.strongest(1):
                key, low, high = region.strongest(1)[0]
                where += f" (more often in the {'upper' if high > low else 'lower'} half of `{key}`)"
        else:
            where = (
                "the screening cannot decide it: its cases keep the centre of mass in the middle and "
                "differ in velocity only"
                if "centre" in first.claim or "com" in cid
                else "the screening does not decide it"
            )
        last = found[-1] or first
        lines.append(
            f"- **{first.claim}** ({first.source}): no set reproduces it; {where}. "
            f"Evidence ({sets[-1].name}, {last.threshold or 'as stated'}): {_clip(last.evidence)}"
        )
    for key in dict.fromkeys(k for s in sets for k in s.rows):
        rows = [s.rows.get(key) for s in sets]
        if any(
            r is not None and (within(r.step, r.paper, tolerance) or within(r.paper_rate, r.paper, tolerance))
            for r in rows
        ):
            continue
        row = next(r for r in rows if r is not None)
        if not is_headline(row):
            continue
        here = ", ".join(f"{s.name} {format_value(r.step, 3)}" for s, r in zip(sets, rows) if r is not None)
        lines.append(
            f"- `{row.value.id}` {row.what} ({row.value.where}): paper {format_value(row.paper, 4)} "
            f"{row.unit}, here {here}; {_screened_evidence(screening, key, row.paper, tolerance)}."
        )
    return lines or ["- every claim and quoted peak is reproduced by at least one set."]


def _screened_evidence(screening: Screening | None, key: str, paper: float, tolerance: float) -> str:
    """What the screening says of one number: its range there, and how many points reproduce it."""
    output = screening.output(f"{key}|step") if screening is not None else None
    if output is None:
        return "not screened (the screening's cases keep the centre of mass in the middle)"
    finite = np.abs(output.values[np.isfinite(output.values)])
    if not finite.size:
        return "no screening value"
    inside = finite.min() <= abs(paper) <= finite.max()
    count = int(output.holds(tolerance).sum())
    top = ", ".join(f"`{k}`" for k, _, _ in ranking(output)[:2])
    together = [
        f"{int(joint_holds(screening, keys, tolerance).sum())} of {screening.design.point_count} points "
        f"reproduce {label} at once"
        for label, keys in JOINT_GROUPS
        if f"{key}|step" in keys
    ]
    return (
        f"the screening spans {format_value(finite.min(), 3)}-{format_value(finite.max(), 3)} "
        f"({'the paper inside' if inside else 'the paper outside'}), {count} of {finite.size} points within "
        f"{tolerance:.0%}; moved most by {top}" + "".join(f"; {t}" for t in together)
    )


def _md(text: str) -> str:
    """A table cell's text with its pipes escaped ("peak |x|" would split the cell)."""
    return str(text).replace("|", "\\|")


def _clip(text: str, limit: int = 240) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _markdown(
    spec: FidelitySpec,
    values,
    sets: Sequence[SetReading],
    screening: Screening | None,
    calibrations: Sequence[Mapping[str, Any]],
    figures: Mapping[str, str],
    screening_notes: Sequence[str] = (),
) -> str:
    tol = spec.tolerance
    counts = _counts(sets, tol)
    lines = ["# Fidelity to the paper", "", "## Findings", ""]
    for s in sets:
        step, rate, total = counts[s.name]
        held = sum(c.status == HOLDS for c in s.claims)
        decided = sum(c.status != "not applicable" for c in s.claims)
        lines.append(
            f"- **{s.name}**: {step} of {total} quoted numbers within {tol:.0%} at step resolution "
            f"({rate} read at the paper's 250 Hz output); {held} of {decided} checkable claims hold."
        )
    if screening is not None:
        for key in ("axial_peak_v1.5|peak |x|, record|step", f"{GROWTH}|step"):
            output = screening.output(key)
            if output is not None and ranking(output):
                top = ", ".join(f"`{k}`" for k, _, _ in ranking(output)[:3])
                lines.append(f"- {output.label}: decided most by {top} (Morris screening).")
        label, keys = JOINT_GROUPS[0]
        count = int(joint_holds(screening, keys, tol).sum())
        lines.append(
            f"- {count} of {screening.design.point_count} screening points reproduce {label} at once "
            f"(within {tol:.0%})."
        )
    lines += [
        "",
        f"Generated {datetime.now(timezone.utc).isoformat(timespec='seconds')} by `pig-exudyn fidelity` "
        f"from `{Path(spec.source).name}`. {spec.description.strip()}",
        "",
    ]
    lines += [
        "## Every number the paper quotes",
        "",
        f"Ours at step resolution / read at the paper's 250 Hz output (relative difference; ✓ within {tol:.0%}).",
        "",
    ] + _paper_table(values, sets, tol)
    if "values" in figures:
        lines += ["", f"![Model over paper for every quoted peak]({figures['values']})"]
    lines += [
        "",
        "## The axial peak: the drive's push or the weld's",
        "",
        "The drive acts on the body; its force over the steady one, divided by the body mass, is its own part of "
        "the body's axial acceleration. The rest reaches the body through the disc joints: the bead's contact "
        "forces and the discs' ringing. Read at the instant of the peak (step resolution).",
        "",
        "| set | case | velocity [m/s] | centre of mass | axial peak [g] | at [s] | drive's part [g] | "
        "through the discs [g] | drive's largest [g] |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for s in sets:
        for share in sorted(s.shares, key=lambda x: (x.com != "middle", x.com, x.velocity)):
            lines.append(
                f"| {s.name} | {share.case} | {share.velocity:g} | {share.com} | "
                f"{format_value(share.peak_g, 3)} | {share.peak_time_s:.4f} | "
                f"{format_value(share.drive_g, 3)} | {format_value(share.through_discs_g, 3)} | "
                f"{format_value(share.drive_max_g, 3)} |"
            )
    lines += ["", "## The paper's claims", ""] + _claims_table(sets)
    if screening is not None:
        lines += ["", "## What decides them: Morris screening", ""] + _screening_section(screening, figures, tol)
        lines += [f"\n{note}" for note in screening_notes]
    if calibrations:
        lines += ["", "## Fits to the paper's responses", ""] + _calibration_section(calibrations, tol)
    lines += ["", "## What is not reproduced, and why", ""] + _unreproduced(sets, screening, tol)
    for s in sets:
        if s.notes:
            lines += ["", f"Notes ({s.name}): " + "; ".join(s.notes)]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- figures


def _figures(folder: Path, sets: Sequence[SetReading], screening: Screening | None, tolerance: float) -> dict[str, str]:
    folder.mkdir(parents=True, exist_ok=True)
    figures = {"values": _values_figure(sets, tolerance)}
    if screening is not None:
        figures["morris"] = _morris_figure(screening)
        figures["growth"] = _growth_figure(screening, tolerance)
    written = {}
    for name, fig in figures.items():
        if fig is not None:
            path = save_figure(fig, folder / f"{name}.png", dpi=110)
            written[name] = f"{FIGURES}/{path.name}"
    return written


def _values_figure(sets: Sequence[SetReading], tolerance: float):
    from matplotlib.figure import Figure

    keys = [
        k
        for k in dict.fromkeys(k for s in sets for k in s.rows)
        if any(s.rows.get(k) is not None and s.rows[k].value.measure in ("peak_abs", "max", "min") for s in sets)
    ]
    if not keys:
        return None
    fig = Figure(figsize=(9, 3.6), layout="constrained")
    ax = fig.subplots()
    width = 0.8 / len(sets)
    for i, s in enumerate(sets):
        ratios = [abs(s.rows[k].step) / abs(s.rows[k].paper) if k in s.rows else np.nan for k in keys]
        ax.bar(np.arange(len(keys)) + (i - (len(sets) - 1) / 2) * width, ratios, width, label=s.name)
    ax.axhspan(1 - tolerance, 1 + tolerance, color="0.85", zorder=0, label=f"within {tolerance:.0%}")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_yscale("log")
    ax.set_xticks(np.arange(len(keys)), [k.split("|")[0] for k in keys], rotation=35, ha="right", fontsize=7)
    ax.set_ylabel("model / paper (step resolution)")
    ax.legend(fontsize=7, ncols=len(sets) + 1)
    ax.set_title("Every quoted peak: model over paper", fontsize=9)
    return fig


def _morris_figure(screening: Screening):
    from matplotlib.figure import Figure

    shown = [
        o
        for o in screening.outputs
        if o.key.endswith("|step") and o.key.split("|")[0] in HEADLINE_SCREENED and o.indices.indices
    ]
    if not shown:
        return None
    columns = min(3, len(shown))
    rows = math.ceil(len(shown) / columns)
    fig = Figure(figsize=(3.4 * columns, 2.8 * rows + 0.6), layout="constrained")
    axs = np.atleast_1d(fig.subplots(rows, columns, squeeze=False)).ravel()
    for ax in axs[len(shown) :]:
        ax.set_visible(False)
    keys = list(screening.design.keys)
    for ax, output in zip(axs, shown):
        for j, key in enumerate(keys):
            idx = output.indices.indices[key]
            ax.plot(idx["mu_star"], idx["sigma"], "o" if j < 10 else "s", ms=4, color=f"C{j % 10}", label=key)
        ax.set_title(output.label.split(" (")[0], fontsize=7)
        ax.set_xlabel(f"mu* [{output.unit}]", fontsize=7)
        ax.set_ylabel("sigma", fontsize=7)
        ax.tick_params(labelsize=6)
    fig.legend(*axs[0].get_legend_handles_labels(), loc="outside lower center", ncols=4, fontsize=6)
    fig.suptitle("Morris screening of the unstated parameters", fontsize=9)
    return fig


def _growth_figure(screening: Screening, tolerance: float):
    from matplotlib.figure import Figure

    slow = next(
        (o for o in screening.outputs if o.key.startswith("axial_peak_v1.5|") and o.key.endswith("|step")), None
    )
    growth = screening.output(f"{GROWTH}|step")
    if slow is None or growth is None:
        return None
    fig = Figure(figsize=(5.2, 3.6), layout="constrained")
    ax = fig.subplots()
    keys = list(screening.design.keys)
    colour = screening.unit_points[:, keys.index("drive.pulse_amplitude")] if "drive.pulse_amplitude" in keys else None
    points = ax.scatter(slow.values, growth.values, c=colour, cmap="viridis", s=14)
    if colour is not None:
        fig.colorbar(points, ax=ax, label="drive.pulse_amplitude (share of its range)")
    ax.plot([slow.paper], [growth.paper], "r*", ms=14, label="paper")
    ax.axvspan(slow.paper * (1 - tolerance), slow.paper * (1 + tolerance), color="r", alpha=0.08)
    ax.axhspan(growth.paper * (1 - tolerance), growth.paper * (1 + tolerance), color="r", alpha=0.08)
    ax.set_xlabel("axial peak at 1.5 m/s [g]")
    ax.set_ylabel("axial peak 3.5 m/s / 1.5 m/s")
    ax.legend(fontsize=7)
    ax.set_title("Screening points: size and growth of the axial peak", fontsize=9)
    return fig


# ---------------------------------------------------------------- record


def _record(
    spec: FidelitySpec,
    sets: Sequence[SetReading],
    screening: Screening | None,
    calibrations: Sequence[Mapping[str, Any]],
) -> dict[str, Any]:
    record: dict[str, Any] = {"name": spec.name, "tolerance": spec.tolerance, "sets": {}}
    for s in sets:
        record["sets"][s.name] = {
            "values": [
                {
                    "key": r.key,
                    "id": r.value.id,
                    "what": r.what,
                    "unit": r.unit,
                    "paper": r.paper,
                    "step": _json_number(r.step),
                    "paper_rate": _json_number(r.paper_rate),
                }
                for r in s.rows.values()
            ],
            "table2_hz": {str(k): v for k, v in s.table2.items()},
            "claims": [
                {
                    "id": c.id,
                    "claim": c.claim,
                    "source": c.source,
                    "threshold": c.threshold,
                    "status": c.status,
                    "evidence": c.evidence,
                }
                for c in s.claims
            ],
            "axial_peak_shares": [
                {
                    "case": a.case,
                    "velocity": a.velocity,
                    "com": a.com,
                    "peak_g": a.peak_g,
                    "time_s": a.peak_time_s,
                    "drive_g": a.drive_g,
                    "drive_max_g": a.drive_max_g,
                }
                for a in s.shares
            ],
        }
    if screening is not None:
        record["screening"] = {
            "points": screening.design.point_count,
            "cases": screening.cases,
            "failed_cases": screening.failed_cases,
            "outputs": [
                {
                    "key": o.key,
                    "unit": o.unit,
                    "paper": _json_number(o.paper),
                    "ranking": [
                        {"key": k, "mu_star": _json_number(m), "sigma": _json_number(sg)} for k, m, sg in ranking(o)
                    ],
                }
                for o in screening.outputs
            ],
            "claims": [
                {
                    "id": r.id,
                    "holds": r.count,
                    "known": int(r.known.sum()),
                    "preference": {k: list(v) for k, v in r.preference.items()},
                }
                for r in screening.claims
            ],
        }
    record["calibrations"] = [c.get("folder") for c in calibrations]
    return record
