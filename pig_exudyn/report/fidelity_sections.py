"""The fidelity page's Markdown: the paper's values beside each set, the claims, the screening, the calibrations.

Text only, from the readings of :mod:`pig_exudyn.report.fidelity_readings`; :func:`fidelity_markdown`
assembles the page.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.claims import HOLDS
from pig_exudyn.analysis.fidelity import (
    GROWTH,
    PaperRow,
    Screening,
    is_headline,
    joint_holds,
    ranking,
    relative_error,
    within,
)
from pig_exudyn.analysis.mechanisms import Mechanism
from pig_exudyn.analysis.modal import load_table2
from pig_exudyn.analysis.scoring import IN_BAND, NEAR_BAND, OUTSIDE, Score, band_verdict, frequency_holds, row_holds
from pig_exudyn.config.fidelity_spec import FidelitySpec
from pig_exudyn.report.fidelity_readings import SetReading, set_scores
from pig_exudyn.results.formatting import format_value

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


def _cell(value: float, paper: float, tolerance: float) -> str:
    if value is None or not math.isfinite(value):
        return "-"
    mark = " ✓" if within(value, paper, tolerance) else ""
    return f"{format_value(value, 3)} ({relative_error(value, paper):+.0%}){mark}"


def _frequency_cell(value: float, row: PaperRow) -> str:
    if value is None or not math.isfinite(value):
        return "-"
    mark = " ✓" if frequency_holds(value, row.paper, row.resolution_hz) else ""
    return f"{format_value(value, 3)} ({value - row.paper:+.2g} Hz){mark}"


BAND_MARKS = {IN_BAND: " ✓ in", NEAR_BAND: " ~ near", OUTSIDE: ""}  #: the page's mark of a band verdict


def _row_cell(r: PaperRow, tolerance: float) -> str:
    """Step reading / 250 Hz reading: a peak's band over the sampling phase, a frequency against its bin."""
    if r.is_frequency:
        return f"{_frequency_cell(r.step, r)} / {_frequency_cell(r.paper_rate, r)}"
    if r.band is not None and math.isfinite(r.band.high):
        rate = f"{r.band.text()}{BAND_MARKS[band_verdict(r, tolerance)]}"
    else:
        rate = _cell(r.paper_rate, r.paper, tolerance)
    return f"{_cell(r.step, r.paper, tolerance)} / {rate}"


def _paper_table(values, sets: Sequence[SetReading], tolerance: float) -> list[str]:
    keys = list(dict.fromkeys(k for s in sets for k in s.rows))
    head = ["paper value", "where", "what", "unit", "paper"] + [f"{s.name} (step / 250 Hz)" for s in sets]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key in keys:
        row = next(s.rows[key] for s in sets if key in s.rows)
        cells = [f"`{row.value.id}`", row.value.where, _md(row.what), row.unit, format_value(row.paper, 4)]
        for s in sets:
            r = s.rows.get(key)
            cells.append("-" if r is None else _row_cell(r, tolerance))
        lines.append("| " + " | ".join(cells) + " |")
    table2 = load_table2()
    for mode in table2.modes:
        if mode.frequency_hz < 1e-3:
            continue
        cells = [f"Table 2 mode {mode.order}", "Table 2", "modal frequency", "Hz", format_value(mode.frequency_hz, 4)]
        cells += [_cell(s.table2.get(mode.order, math.nan), mode.frequency_hz, tolerance) for s in sets]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def score_line(name: str, sc: Score, tolerance: float) -> str:
    """One set's counts as the page's findings give them."""
    return (
        f"**{name}**: magnitudes {sc.magnitudes_step} of {sc.magnitudes} within {tolerance:.0%} at step "
        f"resolution ({sc.magnitudes_rate} at the 250 Hz output's phase 0); of its {sc.peaks} peaks, "
        f"{sc.peaks_in_band} inside our 250 Hz reading over the sampling phase and {sc.peaks_near_band} within "
        f"{tolerance:.0%} of it; frequencies {sc.frequencies_step} of {sc.frequencies} within one spectral bin "
        f"(1 Hz) at step resolution ({sc.frequencies_rate} at 250 Hz); Table 2 modes {sc.modes_within} of "
        f"{sc.modes} within {tolerance:.0%}"
    )


def _mechanisms_section(mechanisms: Sequence[Mechanism]) -> list[str]:
    """Each tested hypothesis of what makes the paper's numbers, per set: verdict and evidence."""
    lines = []
    for name in dict.fromkeys(m.name for m in mechanisms):
        first = next(m for m in mechanisms if m.name == name)
        lines += [f"**{name}**: {first.hypothesis}.", "", "| set | verdict | evidence | studies |", "|---|---|---|---|"]
        lines += [f"| {m.set} | {m.verdict} | {_md(m.evidence)} | {m.study} |" for m in mechanisms if m.name == name]
        lines.append("")
        for m in (m for m in mechanisms if m.name == name and m.table):
            lines += _mechanism_table(m.table) + [""]
    return lines


def _mechanism_table(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """A mechanism's numbers, a row per condition (lists joined by " / ")."""
    head = list(rows[0])

    def cell(value: Any) -> str:
        if isinstance(value, (list, tuple)):
            return " / ".join(cell(v) for v in value) or "-"
        return _md(format_value(value, 4) if isinstance(value, float) else str(value))

    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + [
        "| " + " | ".join(cell(row.get(k)) for k in head) + " |" for row in rows
    ]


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
            r is not None and any(row_holds(r, reading, tolerance) for reading in ("step", "paper_rate", "band"))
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


def _shares_section(sets: Sequence[SetReading]) -> list[str]:
    """The axial peak of each set's cases split into the drive's push and what comes through the discs."""
    lines = [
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
    return lines


def fidelity_markdown(
    spec: FidelitySpec,
    values,
    sets: Sequence[SetReading],
    screening: Screening | None,
    calibrations: Sequence[Mapping[str, Any]],
    figures: Mapping[str, str],
    screening_notes: Sequence[str] = (),
    mechanisms: Sequence[Mechanism] = (),
) -> str:
    """The page's Markdown: findings, the paper's values and claims per set, screening, calibrations.

    ``values`` are the paper's quoted numbers, ``calibrations`` each calibration folder's record
    (:func:`pig_exudyn.report.fidelity_readings.read_calibration`), ``figures`` each figure's path
    relative to the page, ``screening_notes`` what the screening left out.

    Returns
    -------
    str
        The page's Markdown.
    """
    tol = spec.tolerance
    scores = set_scores(sets, tol)
    lines = ["# Fidelity to the paper", "", "## Findings", ""]
    for s in sets:
        held = sum(c.status == HOLDS for c in s.claims)
        decided = sum(c.status != "not applicable" for c in s.claims)
        lines.append(f"- {score_line(s.name, scores[s.name], tol)}; {held} of {decided} checkable claims hold.")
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
        f"Ours at step resolution / read at the paper's 250 Hz output. A magnitude: relative difference, ✓ within "
        f"{tol:.0%}; a peak at 250 Hz: our reading over every phase of the output clock, lowest-highest (median), "
        f"✓ in: some phase reads the paper's number, ~ near: within {tol:.0%} of the band (the paper's own reading "
        "uncertainty: one phase of a clock that nothing fixes). A frequency: difference in Hz, ✓ within one bin "
        "of the coarser spectrum (the paper's 1 s record: 1 Hz). Table 2's modes: ✓ within "
        f"{tol:.0%}.",
        "",
    ] + _paper_table(values, sets, tol)
    if "values" in figures:
        lines += ["", f"![Model over paper for every quoted peak]({figures['values']})"]
    lines += _shares_section(sets)
    lines += ["", "## Mechanisms", ""] + _mechanisms_section(mechanisms)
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
