"""The findings block of a study report: the answer, first on the page.

Per case the peaks a test engineer quotes (raw at step resolution and through the stated low-pass
filter), the paper's peak values beside ours coloured by the stated tolerance, the claim verdicts
with a one-line reason, the ``compare:`` recommendation, and each case's change against a baseline
case. Everything is a :class:`~pig_exudyn.report.tables.Table` of raw values (or
:class:`~pig_exudyn.results.formatting.Cell` where a cell carries a colour), formatted by the templates.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from pig_exudyn.analysis.case_analysis import QUANTITY_BY_KEY, CaseAnalysis, ReportOptions, point_sampled_label
from pig_exudyn.analysis.claims import ClaimResult, ReadingVerdict
from pig_exudyn.analysis.comparison import Comparison
from pig_exudyn.analysis.paper_values import PaperComparison
from pig_exudyn.analysis.scoring import IN_BAND, NEAR_BAND, OUTSIDE, band_verdict
from pig_exudyn.report.tables import Table, tips_off_text
from pig_exudyn.results.formatting import Cell, format_value
from pig_exudyn.results.summary import DISCS, CaseSummary

#: the quantities of the findings block, in the order an engineer reads them
FINDINGS_QUANTITIES = (
    "axial_com",
    "vertical_com",
    "pitch_com",
    "axial_front",
    "vertical_front",
    "pitch_angle",
    "vertical_displacement",
)
#: short row labels of the findings tables
SHORT_LABELS = {
    "axial_com": "axial acc., CoM",
    "vertical_com": "vertical acc., CoM",
    "pitch_com": "pitch acc.",
    "axial_front": "axial acc., front mark",
    "vertical_front": "vertical acc., front mark",
    "pitch_front": "pitch acc., front mark",
    "pitch_angle": "pitch angle",
    "vertical_displacement": "vertical displacement, CoM",
}
PEAK_MEASURES = ("peak_abs", "max", "min")  #: paper values that are peaks (the spectral ones stay per case)
REASON_CHARS = 170  #: a claim's one-line reason is cut to this length


def _record_peak(case: CaseAnalysis, key: str, reading: str) -> float | None:
    analysis = {"raw": case.step, "filtered": case.filtered}[reading].get(key)
    if analysis is None:
        return None
    if reading == "raw":  # the summary's own number
        value = case.entry.peak(analysis.quantity.summary_key)
        if value is not None:
            return value
    event = analysis.events.get("record")
    return event.peak_abs if event else None


def short_label(key: str) -> str:
    """ "vertical acc., CoM [g]": the findings' row label of a quantity, with its unit."""
    q = QUANTITY_BY_KEY[key]
    return f"{SHORT_LABELS.get(key, q.title)} [{q.unit}]"


def key_peak_table(cases: Sequence[CaseAnalysis], max_cases: int = 4) -> Table:
    """|peak| raw and through the filter: rows = quantities, two columns per case; with more than
    ``max_cases`` cases rows = cases, two columns per quantity (the first five quantities)."""
    flt = cases[0].filter.short if cases else "filtered"
    note = (
        f"raw: step resolution; {cases[0].filter.label if cases else ''}: the phaseless low-pass filter of "
        "impact testing. CoM: centre of mass. Pitch angle and vertical displacement: largest change from the "
        "steady sliding state."
    )
    keys = [k for k in FINDINGS_QUANTITIES if any(k in c.step for c in cases)]
    if len(cases) > max_cases:
        keys = [k for k in keys if k not in ("axial_front", "vertical_front")]
        columns = ["case"] + [f"{short_label(k)}: {label}" for k in keys for label in ("raw", flt)]
        rows = [
            [c.name, *(Cell(_record_peak(c, k, r), digits=3) for k in keys for r in ("raw", "filtered"))] for c in cases
        ]
        return Table("Peaks, whole record", columns, rows, note, group=2)
    columns = ["|peak|, whole record"] + [f"{c.name}: {label}" for c in cases for label in ("raw", flt)]
    rows = [
        [short_label(k), *(Cell(_record_peak(c, k, r), digits=3) for c in cases for r in ("raw", "filtered"))]
        for k in keys
    ]
    return Table("Peaks", columns, rows, note, group=2)


def lift_off_table(cases: Sequence[CaseAnalysis]) -> Table | None:
    """Per case and disc: when a tip first left the wall, its longest lift-off, how many and which tips lifted off."""
    rows = []
    for c in cases:
        metrics = c.entry.metrics
        values = [metrics.lift_off(d) if metrics is not None else (None, None, None) for d in DISCS]
        if all(v == (None, None, None) for v in values):
            continue
        cells = [c.name]
        for disc, (first, longest, tips) in zip(DISCS, values):
            named = tips_off_text(getattr(metrics, f"{disc}_disc_lift_off_by_tip"))
            cells += [Cell(first, digits=4), Cell(None if longest is None else 1e3 * longest, digits=3), tips, named]
        rows.append(cells)
    if not rows:
        return None
    what = ("first [s]", "longest [ms]", "tips", "which: tip (angle)")
    columns = ["case", *(f"{d} disc: {w}" for d in DISCS for w in what)]
    return Table(
        "Tips off the wall",
        columns,
        rows,
        "A tip is off the wall while its normal force (wall and bead) is zero: when the first tip of a disc "
        "left it, the longest single lift-off of any tip, how many of the disc's tips lifted off and which. "
        "Tip i of a disc of n sits at 360° i/n from the top, counted counter-clockwise as seen from behind the "
        "PIG looking along its motion (docs: The model, Tip numbering).",
        group=4,
    )


def tolerance_class(ours: float | None, paper: float, tolerance: float) -> str:
    """``tol-ok`` within ``tolerance`` of the paper, ``tol-warn`` within twice it, else ``tol-bad``."""
    if ours is None or not math.isfinite(ours) or not paper:
        return ""
    diff = abs(ours - paper) / abs(paper)
    return "tol-ok" if diff <= tolerance else "tol-warn" if diff <= 2 * tolerance else "tol-bad"


def _against(ours: float, paper: float, tolerance: float) -> Cell:
    rel = PaperComparison.relative(ours, paper)
    tip = "" if not math.isfinite(rel) else f"{100 * rel:+.0f} % against the paper"
    return Cell(ours, tolerance_class(ours, paper, tolerance), tip, digits=3)


BAND_CSS = {IN_BAND: "tol-ok", NEAR_BAND: "tol-warn", OUTSIDE: "tol-bad"}  #: a band verdict's colour


def _band_cell(m: PaperComparison, tolerance: float) -> Cell:
    """Our reading over every phase of the output clock, coloured by where the paper's number falls."""
    verdict = band_verdict(m, tolerance)
    text = m.band.text() if m.band is not None else "-"
    tip = f"the paper's {format_value(m.paper, 3)} is {verdict} this band" if verdict else ""
    return Cell(text, BAND_CSS.get(verdict, ""), tip)


def paper_peak_table(
    matches: Sequence[tuple[str, PaperComparison]], options: ReportOptions, filter_short: str
) -> Table | None:
    """The paper's peak values (not its spectra) beside ours: raw, filtered, point-sampled; coloured by tolerance."""
    rows = []
    for case, m in matches:
        if m.value.measure not in PEAK_MEASURES:
            continue
        label = SHORT_LABELS.get(m.value.quantity, m.value.quantity)
        what = f"{label}: {m.what.replace('peak |x|, ', '|peak|, ')} [{m.unit}] ({m.value.where})"
        rows.append(
            [
                case,
                what,
                Cell(m.paper, tip=m.value.text, digits=3),
                _against(m.step, m.paper, options.paper_tolerance),
                _against(m.filtered, m.paper, options.paper_tolerance),
                _against(m.paper_rate, m.paper, options.paper_tolerance),
                _band_cell(m, options.paper_tolerance),
            ]
        )
    if not rows:
        return None
    tol = options.paper_tolerance
    rate = options.paper_output_rate_hz
    return Table(
        "Against the paper",
        [
            "case",
            "what [unit] (where)",
            "paper",
            "ours raw",
            f"ours {filter_short}",
            f"ours @ {rate:g} Hz",
            f"@ {rate:g} Hz over phases",
        ],
        rows,
        f"Green: within ±{tol:.0%} of the paper's value, amber: within ±{2 * tol:.0%}, red: beyond (hover "
        f"for the difference and the paper's words). @ {rate:g} Hz: {point_sampled_label(rate)}, no filter. "
        f"Over phases: that reading at every phase of the output clock, lowest-highest (median); green where the "
        f"paper's number lies inside, amber within {tol:.0%} of an edge. The paper's values are ADAMS outputs at "
        "250 Hz, at one phase nothing fixes.",
        keys=2,
    )


@dataclass(frozen=True)
class ClaimBadge:
    """A claim verdict as the findings block shows it: a badge per reading, a line where they disagree."""

    status: str  #: at the raw reading
    claim: str
    source: str
    reason: str  #: one line
    evidence: str  #: all of it
    readings: tuple[ReadingVerdict, ...] = ()  #: the verdict at each reading, raw first
    disagreement: str = ""  #: one line where the readings' verdicts differ, else ""


def one_line(text: str, limit: int = REASON_CHARS) -> str:
    """The first clause of ``text`` (up to the first "; "), cut to ``limit`` characters."""
    first = text.split("; ")[0]
    more = first != text
    if len(first) > limit:
        first, more = first[: limit - 1].rstrip(), True
    return first + (" …" if more else "")


def claim_badges(claims: Sequence[ClaimResult]) -> list[ClaimBadge]:
    """The findings block's claim lines: per claim its badges (one per reading) and reason, and where the
    readings disagree, the line that says so."""
    return [
        ClaimBadge(
            c.status,
            c.claim,
            c.source,
            one_line(c.evidence),
            c.evidence,
            c.readings,
            one_line(c.disagreement, 2 * REASON_CHARS) if c.disagreement else "",
        )
        for c in claims
    ]


def recommendation(comp: Comparison | None) -> str | None:
    """One sentence: the recommended setting of a ``compare:`` study and why, or why there is none."""
    if comp is None or not comp.steps_compared:
        return None  # nothing numerical compared: a physical comparison recommends nothing
    verdicts = "; ".join(f"{ladder.group}: {ladder.verdict}" for ladder in getattr(comp, "ladders", ()))
    if comp.recommended:
        return f"Recommended: {comp.recommended}" + (f" ({verdicts})" if verdicts else "") + "."
    return "No recommendation" + (f": {verdicts}" if verdicts else ": no converged ladder of solver steps") + "."


# ---------------------------------------------------------------- change against a baseline


def varied_keys(entries: Sequence[CaseSummary]) -> list[str]:
    """The summary parameters whose values differ between the ok cases (the study's varied keys)."""
    ok = [e for e in entries if e.ok and e.parameters]
    keys = sorted(set().union(*(e.parameters for e in ok))) if ok else []
    return [k for k in keys if len({json.dumps(e.parameter(k), default=str) for e in ok}) > 1]


def _with_change(value: float | None, base: float | None) -> Any:
    if value is None or base is None or not math.isfinite(value):
        return Cell(value, digits=3)
    change = (value - base) / abs(base) if base else math.nan
    percent = round(100 * change) if math.isfinite(change) else None
    shown = "" if percent is None else "±0" if percent == 0 else f"{percent:+d}"
    text = f"{format_value(value, 3)} ({shown} %)" if shown else format_value(value, 3)
    return Cell(text, "num")


def baseline_table(cases: Sequence[CaseAnalysis], baseline: str | None, keys: Sequence[str]) -> Table | None:
    """Each case's peaks beside the baseline case's, with the change in percent; None with fewer than 2 cases."""
    if len(cases) < 2:
        return None
    base = next((c for c in cases if c.name == baseline), cases[0])
    order = [base, *(c for c in cases if c is not base)]
    flt = base.filter.short
    rows = [[f"{k}", *(Cell(c.entry.parameter(k), digits=4) for c in order)] for k in keys]
    for key in FINDINGS_QUANTITIES:
        if key not in base.step:
            continue
        q = QUANTITY_BY_KEY[key]
        for reading, label in (("raw", "raw"), ("filtered", flt)):
            ref = _record_peak(base, key, reading)
            rows.append(
                [
                    f"{SHORT_LABELS.get(key, q.title)} |peak| {label} [{q.unit}]",
                    Cell(ref, digits=3),
                    *(_with_change(_record_peak(c, key, reading), ref) for c in order[1:]),
                ]
            )
    return Table(
        f"Change against the baseline case {base.name}",
        ["", f"{base.name} (baseline)", *(c.name for c in order[1:])],
        rows,
        "Whole-record |peak| of each case, and in brackets its change against the baseline, "
        "(case - baseline) / |baseline|. The first rows are the keys the study varies.",
    )
