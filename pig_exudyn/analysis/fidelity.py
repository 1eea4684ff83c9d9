"""How faithfully a model reproduces the paper: its quoted numbers, its claims, and what decides them.

Three readings of the same question, all from result folders (no Exudyn):

* :func:`paper_rows` - every number the paper quotes (Sec. 5.1-5.2, :mod:`pig_exudyn.analysis.paper_values`)
  beside a parameter set's value at step resolution and at the paper's 250 Hz output.
* :func:`screen` - a sampled study (``design:`` with ``at: {drive.velocity: [...]}``) read point by
  point: the responses the paper quotes at each point of the design (peaks true and 250 Hz-sampled,
  the growth of the axial peak from the slowest to the fastest speed, spectral peak frequencies,
  Table 2's modes where the point's modes were computed), their Morris indices, and per claim the
  points where it holds and the part of each parameter's range those points prefer.
* :func:`claim_verdicts` - the paper's claims (:mod:`pig_exudyn.analysis.claims`) on a set's studies.

A paper value "holds" for a model value within :data:`DEFAULT_TOLERANCE` (relative, on magnitudes:
the paper prints some minima without their sign).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from pig_exudyn.analysis.case_analysis import CaseAnalysis, ReportOptions, com_position
from pig_exudyn.analysis.claims import FAILS, HOLDS, NOT_APPLICABLE, ClaimResult, claim_record, evaluate_claims
from pig_exudyn.analysis.paper_values import PaperComparison, PaperValue, compare_with_paper
from pig_exudyn.analysis.sensitivity import Sensitivity, sensitivity
from pig_exudyn.config.design import Design
from pig_exudyn.results.summary import CaseSummary

DEFAULT_TOLERANCE = 0.25  #: [-] relative: a model value within 25 % of the paper's "reproduces" it
READINGS = ("step", "paper_rate")  #: step resolution; point-sampled at the paper's 250 Hz output
READING_LABELS = {"step": "step resolution", "paper_rate": "250 Hz samples (the paper's output)"}
#: The trend claims a design point can decide on its own (its cases differ only in velocity)
POINT_CLAIMS = ("axial_grows_with_velocity", "pitch_falls_with_velocity", "vertical_falls_with_velocity")
GROWTH = "axial_growth_3.5/1.5"  #: the headline ratio: axial peak at the fastest over the slowest speed
CASE_NAME = re.compile(r"^(?P<method>[a-z]+)-(?P<point>\d+)(?:-a(?P<condition>\d+))?$")


def within(model: float, paper: float, tolerance: float = DEFAULT_TOLERANCE) -> bool:
    """Tell whether ``model`` reproduces ``paper``: magnitudes within ``tolerance`` (relative).

    Parameters
    ----------
    model : float
        The model's value [any unit].
    paper : float
        The paper's value [same unit]; zero or unknown never reproduces.
    tolerance : float
        Largest relative difference of magnitudes [-].

    Returns
    -------
    bool
        True if ``abs(abs(model) - abs(paper)) <= tolerance * abs(paper)``.
    """
    if not (math.isfinite(model) and math.isfinite(paper)) or paper == 0:
        return False
    return abs(abs(model) - abs(paper)) <= tolerance * abs(paper)


def relative_error(model: float, paper: float) -> float:
    """Return (abs(model) - abs(paper)) / abs(paper) [-]; NaN where either is unknown.

    Parameters
    ----------
    model : float
        The model's value [any unit].
    paper : float
        The paper's value [same unit]; zero gives NaN.

    Returns
    -------
    float
        The relative difference of magnitudes [-].
    """
    if not (math.isfinite(model) and math.isfinite(paper)) or paper == 0:
        return math.nan
    return (abs(model) - abs(paper)) / abs(paper)


# ---------------------------------------------------------------- the paper's numbers beside a set


#: One quoted number beside a model's (its ``key``: ``<paper value id>|<what>``)
PaperRow = PaperComparison


def paper_rows(cases: Sequence[CaseAnalysis], values: Sequence[PaperValue], options: ReportOptions) -> list[PaperRow]:
    """Collect every paper value matched by one of ``cases`` (by velocity and centre of mass), first match kept.

    Parameters
    ----------
    cases : sequence of CaseAnalysis
        The analysed cases.
    values : sequence of PaperValue
        The paper's numbers.
    options : ReportOptions
        The report options (event margins, filter).

    Returns
    -------
    list of PaperRow
        In the order of ``values``.
    """
    rows: dict[str, PaperRow] = {}
    for case in cases:
        for c in compare_with_paper(case, values, options):
            rows.setdefault(c.key, c)
    order = {v.id: i for i, v in enumerate(values)}
    return sorted(rows.values(), key=lambda r: order.get(r.value.id, len(order)))


def is_headline(row: PaperRow) -> bool:
    """Tell whether a row is a headline: peaks and spectral peak frequencies, the numbers a designer reads first.

    Amplitudes of spectra and band frequencies are not headlines.

    Parameters
    ----------
    row : PaperRow
        A compared paper value.

    Returns
    -------
    bool
        True for a peak, a maximum, a minimum or a peak frequency [Hz].
    """
    return row.value.measure in ("peak_abs", "max", "min") or row.unit == "Hz" and "band" not in row.value.measure


# ---------------------------------------------------------------- the screening, point by point


@dataclass(frozen=True)
class ScreenedOutput:
    """One response over the design's points, with its Morris indices."""

    key: str  #: ``<paper value id>|<what>|<reading>``, :data:`GROWTH`|<reading> or ``table2_modeN``
    label: str
    unit: str
    paper: float  #: the paper's value (NaN where the paper gives none)
    values: np.ndarray  #: shape (points,), NaN where a case failed or the output is unknown
    indices: Sensitivity

    def holds(self, tolerance: float = DEFAULT_TOLERANCE) -> np.ndarray:
        """Per point: whether the value reproduces the paper's (False where unknown)."""
        return np.array([within(float(v), self.paper, tolerance) for v in self.values])


@dataclass(frozen=True)
class ClaimRegion:
    """Where in the design a claim holds: the points, and per key the half of its range they prefer."""

    id: str
    claim: str
    source: str
    holds: np.ndarray  #: bool per point
    known: np.ndarray  #: bool per point: the claim could be decided there
    preference: dict[str, tuple[float, float]] = field(default_factory=dict)
    """key -> (share of the holding points in the lower half of the key's range, in the upper half)"""

    @property
    def count(self) -> int:
        return int(self.holds.sum())

    def strongest(self, n: int = 3) -> list[tuple[str, float, float]]:
        """The ``n`` keys whose halves differ most in holding share: (key, lower share, upper share)."""
        ranked = sorted(self.preference.items(), key=lambda kv: -abs(kv[1][1] - kv[1][0]))
        return [(k, lo, hi) for k, (lo, hi) in ranked[:n]]


@dataclass(frozen=True)
class Screening:
    """A screening study read point by point."""

    design: Design
    unit_points: np.ndarray  #: (points, keys) in the unit cube
    outputs: list[ScreenedOutput]
    claims: list[ClaimRegion]
    failed_cases: int
    cases: int

    def output(self, key: str) -> ScreenedOutput | None:
        """Return the screened output of key ``key``; None if the screening has none.

        Parameters
        ----------
        key : str
            An output key (a paper value's key or a derived output).

        Returns
        -------
        ScreenedOutput or None
            The output.
        """
        return next((o for o in self.outputs if o.key == key), None)


def design_point(name: str) -> tuple[int, int] | None:
    """(point, condition) of a design case name (``morris-012-a1`` -> (12, 1)); None for other names."""
    match = CASE_NAME.match(name)
    if match is None:
        return None
    return int(match["point"]), int(match["condition"] or 0)


def screen(
    design: Design,
    entries: Sequence[CaseSummary],
    case_rows: Mapping[str, Sequence[PaperComparison]],
    *,
    failed_cases: int = 0,
    modes: Mapping[int, Mapping[str, float]] | None = None,
    table2: Mapping[str, float] | None = None,
    values: Sequence[PaperValue] = (),
    seed: int = 0,
) -> Screening:
    """Read a screening study point by point (see the module docstring).

    Parameters
    ----------
    design : Design
        The study's design (``summary.json``'s record); its ``at:`` must vary ``drive.velocity``
        for the growth ratio and the trend claims.
    entries : sequence of CaseSummary
        The study's ok cases, any order (their names give point and condition); the trend claims
        read their summary peaks.
    case_rows : mapping
        Case name -> the paper values matched by that case (:func:`paper_rows` of its analysis).
    failed_cases : int
        Cases of the study that did not run (reported).
    modes : mapping, optional
        Point -> Table 2 target name -> frequency [Hz], where the point's modes were computed.
    table2 : mapping, optional
        Table 2 target name -> the paper's frequency [Hz].
    values : sequence of PaperValue
        The paper's numbers (for the growth ratio's paper value).
    seed : int
        Seed of the sensitivity analysis' resampling.

    Returns
    -------
    Screening
        Every output per design point, with its sensitivity indices.
    """
    n = design.point_count
    by_point: dict[int, list[CaseSummary]] = {}
    for entry in entries:
        where = design_point(entry.name)
        if where is not None and where[0] < n:
            by_point.setdefault(where[0], []).append(entry)
    rows = {p: {r.key: r for e in es for r in case_rows.get(e.name, ())} for p, es in by_point.items()}
    template = {k: r for p in sorted(rows) for k, r in rows[p].items()}
    outputs = []
    for key, row in template.items():
        if not is_headline(row):
            continue
        for reading in READINGS:
            series = np.array(
                [rows.get(p, {}).get(key).reading(reading) if key in rows.get(p, {}) else math.nan for p in range(n)],
                dtype=float,
            )
            name = f"{key}|{reading}"
            outputs.append(
                ScreenedOutput(
                    name,
                    f"{row.value.id}: {row.what} ({READING_LABELS[reading]})",
                    row.unit,
                    row.paper,
                    series,
                    sensitivity(design, series, name, seed=seed),
                )
            )
    outputs.extend(_growth_outputs(design, outputs, values, seed))
    outputs.extend(_mode_outputs(design, modes or {}, table2 or {}, seed))
    claims = _claim_regions(design, by_point, outputs)
    return Screening(design, design.unit_points(), outputs, claims, failed_cases, design.case_count)


def _growth_outputs(
    design: Design, outputs: Sequence[ScreenedOutput], values: Sequence[PaperValue], seed: int
) -> list[ScreenedOutput]:
    """Axial peak at the fastest speed over the slowest, and from each speed to the next, per reading.

    The step ratios say where the paper's growth happens (9.09 -> 19.63 g, then -> 20.06 g): a model
    can match the overall ratio and still grow at the wrong place.
    """
    axial = {
        v.velocity: v for v in values if v.quantity == "axial_com" and v.measure == "peak_abs" and v.com == "middle"
    }
    if len(axial) < 2:
        return []
    speeds = sorted(axial)
    pairs = [(axial[speeds[0]], axial[speeds[-1]], GROWTH)]
    if len(speeds) > 2:
        pairs += [(axial[a], axial[b], f"axial_growth_{b:g}/{a:g}") for a, b in zip(speeds, speeds[1:])]
    return [o for slow, fast, name in pairs for o in _ratio_outputs(design, outputs, slow, fast, name, seed)]


def _ratio_outputs(
    design: Design, outputs: Sequence[ScreenedOutput], slow: PaperValue, fast: PaperValue, name_stem: str, seed: int
) -> list[ScreenedOutput]:
    found = []
    for reading in READINGS:
        low = next((o for o in outputs if o.key.startswith(f"{slow.id}|") and o.key.endswith(f"|{reading}")), None)
        high = next((o for o in outputs if o.key.startswith(f"{fast.id}|") and o.key.endswith(f"|{reading}")), None)
        if low is None or high is None:
            continue
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.abs(high.values) / np.abs(low.values)
        name = f"{name_stem}|{reading}"
        found.append(
            ScreenedOutput(
                name,
                f"axial peak {fast.velocity:g} / {slow.velocity:g} m/s ({READING_LABELS[reading]})",
                "-",
                fast.value / slow.value,
                ratio,
                sensitivity(design, ratio, name, seed=seed),
            )
        )
    return found


def _mode_outputs(
    design: Design, modes: Mapping[int, Mapping[str, float]], table2: Mapping[str, float], seed: int
) -> list[ScreenedOutput]:
    found = []
    for target, paper in table2.items():
        series = np.array([modes.get(p, {}).get(target, math.nan) for p in range(design.point_count)], dtype=float)
        if not np.isfinite(series).any():
            continue
        found.append(
            ScreenedOutput(
                target,
                f"Table 2 {target.replace('table2_', '')}",
                "Hz",
                paper,
                series,
                sensitivity(design, series, target, seed=seed),
            )
        )
    return found


def _claim_regions(
    design: Design, by_point: Mapping[int, Sequence[CaseSummary]], outputs: Sequence[ScreenedOutput]
) -> list[ClaimRegion]:
    n = design.point_count
    unit = design.unit_points()
    regions = []
    verdicts: dict[str, list[ClaimResult | None]] = {cid: [None] * n for cid in POINT_CLAIMS}
    for p, point_entries in by_point.items():
        for result in evaluate_claims(point_entries):  # the trend claims need the summary peaks only
            if result.id in verdicts:
                verdicts[result.id][p] = result
    for cid, results in verdicts.items():
        first = next((r for r in results if r is not None), None)
        if first is None:
            continue
        known = np.array([r is not None and r.status in (HOLDS, FAILS) for r in results])
        holds = np.array([r is not None and r.status == HOLDS for r in results])
        regions.append(ClaimRegion(cid, first.claim, first.source, holds, known, _preference(design, unit, holds)))
    for output in outputs:
        if not output.key.endswith("|step") or not math.isfinite(output.paper):
            continue
        holds = output.holds()
        regions.append(
            ClaimRegion(
                output.key.removesuffix("|step"),
                f"{output.label.split(' (')[0]} within {DEFAULT_TOLERANCE:.0%} of the paper's "
                f"{output.paper:.4g} {output.unit}",
                "paper value",
                holds,
                np.isfinite(output.values),
                _preference(design, unit, holds),
            )
        )
    return regions


def _preference(design: Design, unit: np.ndarray, holds: np.ndarray) -> dict[str, tuple[float, float]]:
    """Per key: the share of points holding in the lower and in the upper half of its range."""
    preference = {}
    for j, key in enumerate(design.keys):
        lower, upper = unit[:, j] < 0.5, unit[:, j] >= 0.5
        share = [float(holds[m].mean()) if m.any() else math.nan for m in (lower, upper)]
        preference[key] = (share[0], share[1])
    return preference


def joint_holds(screening: Screening, keys: Sequence[str], tolerance: float = DEFAULT_TOLERANCE) -> np.ndarray:
    """Per point: whether every output of ``keys`` reproduces its paper value at once.

    Parameters
    ----------
    screening : Screening
        The screening read point by point.
    keys : sequence of str
        Output keys.
    tolerance : float
        Largest relative difference of magnitudes counted as reproduced [-].

    Returns
    -------
    numpy.ndarray
        One bool per design point; all False if an output is missing.
    """
    found = [screening.output(k) for k in keys]
    if any(o is None for o in found):
        return np.zeros(screening.design.point_count, dtype=bool)
    return np.logical_and.reduce([o.holds(tolerance) for o in found])


def ranking(output: ScreenedOutput) -> list[tuple[str, float, float]]:
    """Rank the design's keys by Morris mu* of ``output``, largest first: (key, mu*, sigma).

    Parameters
    ----------
    output : ScreenedOutput
        A screened output with its sensitivity indices.

    Returns
    -------
    list of tuple of (str, float, float)
        Key, mu* and sigma [unit of the output]; NaN indices last; empty without indices.
    """
    if not output.indices.indices:
        return []
    items = [(k, v.get("mu_star", math.nan), v.get("sigma", math.nan)) for k, v in output.indices.indices.items()]
    return sorted(items, key=lambda kv: -kv[1] if math.isfinite(kv[1]) else math.inf)


# ---------------------------------------------------------------- the axial peak: drive or weld?


@dataclass(frozen=True)
class AxialShare:
    """A case's axial peak split into what the drive pushes directly and what the discs transmit.

    The drive acts on the body; its change over the steady force, divided by the body mass, is the
    drive's own acceleration. The rest of the body's acceleration comes through the disc joints: the
    bead's contact forces (and the discs' ringing). Read at the instant of the peak.
    """

    case: str
    velocity: float  #: [m/s]
    com: str
    peak_g: float  #: [g] body axial acceleration, |peak|, step resolution
    peak_time_s: float  #: [s]
    drive_g: float  #: [g] the drive's own part at that instant
    drive_max_g: float  #: [g] the drive's own acceleration, its largest over the record

    @property
    def through_discs_g(self) -> float:
        """[g] the part of the axial peak not pushed by the drive: what the discs pass on."""
        return self.peak_g - self.drive_g


def axial_share(case: CaseAnalysis) -> AxialShare | None:
    """Split a case's axial peak into the drive's and the discs' share; None if its record lacks the columns.

    Parameters
    ----------
    case : CaseAnalysis
        The analysed case (its series needs ``drive_force_n``, its summary the steady drive force).

    Returns
    -------
    AxialShare or None
        Peak, time of the peak and the drive's part of it, in g.
    """
    from pig_exudyn.analysis.metrics import STANDARD_GRAVITY
    from pig_exudyn.analysis.trust import NO_PUSH, drive_g_at_peak

    series, entry = case.series, case.entry
    steady = entry.metrics.steady_drive_force_n if entry.metrics is not None else None
    mass = entry.parameter("body.mass")
    if steady is None or not mass or "drive_force_n" not in series.columns:
        return None
    at, peak_g, drive_g = drive_g_at_peak(series, steady, mass)  # the split the trust line quotes too
    drive = np.abs(np.asarray(series["drive_force_n"], dtype=float) - steady) / mass
    drive[drive < NO_PUSH] = 0.0
    return AxialShare(
        entry.name,
        float(entry.parameter("drive.velocity") or math.nan),
        com_of(case),
        peak_g,
        float(series.time[at]),
        drive_g,
        float(np.nanmax(drive)) / STANDARD_GRAVITY,
    )


# ---------------------------------------------------------------- claims on a set's studies


def claim_verdicts(studies: Sequence[Sequence[CaseAnalysis]]) -> list[ClaimResult]:
    """Check the paper's claims on a parameter set's studies, each study on its own, then merge them.

    A velocity study and a centre-of-mass study share their 1.5 m/s middle case; checked together, that
    case would stand twice in a velocity chain. Per claim, the studies where it can be checked decide:
    it holds where it holds in every one of them.

    Parameters
    ----------
    studies : sequence of sequence of CaseAnalysis
        The analysed cases of each study; empty studies are skipped.

    Returns
    -------
    list of ClaimResult
        One result per claim, with the evidence of every study that decided it.
    """
    per_study = [evaluate_claims([claim_record(c) for c in cases]) for cases in studies if cases]
    merged = []
    for results in zip(*per_study):
        decided = [r for r in results if r.status != NOT_APPLICABLE]
        if not decided:
            merged.append(results[0])
            continue
        status = HOLDS if all(r.status == HOLDS for r in decided) else FAILS
        merged.append(replace(decided[0], status=status, evidence="; ".join(r.evidence for r in decided)))
    return merged


def com_of(case: CaseAnalysis) -> str:
    """front / middle / rear of a case (by body.com_offset)."""
    offset = case.entry.parameter("body.com_offset")
    return com_position(offset) if offset is not None else "middle"
