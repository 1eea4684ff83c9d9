"""The paper's claims as a checklist: each claim checked against a study's cases.

:func:`evaluate_claims` takes summary entries (:class:`~pig_exudyn.results.summary.CaseSummary`,
or a :class:`ClaimRecord` that :func:`claim_record` builds from a case's analysis) and says per
claim whether it holds, does not hold, or cannot be checked here; :class:`ClaimThresholds` states
what the paper's words mean in numbers.

A claim is judged at each reading a record carries (:data:`READINGS`): raw at step resolution (the
summary's peaks), through the report's low-pass filter (CFC 60 unless the report says otherwise) and
point-sampled at the paper's output rate (250 Hz). The filter changes a weld peak 2-4 times, so a
verdict can flip between readings; :attr:`ClaimResult.readings` holds one verdict per reading and
:attr:`ClaimResult.disagreement` says where they differ. Which reading to quote for what:
``docs/user_guide/reports.rst`` ("Which number to quote").
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Sequence

import numpy as np

from pig_exudyn.analysis.case_analysis import QUANTITY_BY_KEY, ClaimThresholds, com_position, values_known
from pig_exudyn.analysis.claim_records import (
    FAILS,
    HOLDS,
    NOT_APPLICABLE,
    READINGS,
    ClaimRecord,
    ClaimResult,
    ReadingVerdict,
    claim_record,
)
from pig_exudyn.analysis.metrics import METRIC_BY_KEY
from pig_exudyn.results.formatting import format_evidence
from pig_exudyn.results.summary import CaseSummary

__all__ = [
    "FAILS",
    "HOLDS",
    "NOT_APPLICABLE",
    "READINGS",
    "ClaimRecord",
    "ClaimResult",
    "ReadingVerdict",
    "ClaimThresholds",
    "claim_record",
    "evaluate_claims",
    "vary_groups",
]


def _as_record(record: CaseSummary | ClaimRecord) -> ClaimRecord:
    return record if isinstance(record, ClaimRecord) else ClaimRecord(record)


def _ok(records: Sequence[CaseSummary | ClaimRecord]) -> list[ClaimRecord]:
    return [r for r in map(_as_record, records) if r.ok]


def vary_groups(records: Sequence[CaseSummary | ClaimRecord], key: str) -> list[list[ClaimRecord]]:
    """Groups of cases whose parameters differ only in ``key`` (and end time), with >= 2 values of ``key``."""
    groups: dict[str, list[ClaimRecord]] = {}
    for record in _ok(records):
        params = record.parameters
        if key not in params:
            continue
        rest = {k: v for k, v in params.items() if k not in (key, "solver.end_time")}
        groups.setdefault(json.dumps(rest, sort_keys=True, default=str), []).append(record)
    found = []
    for members in groups.values():
        if len({m.parameters[key] for m in members}) >= 2:
            found.append(sorted(members, key=lambda m: m.parameters[key]))
    return found


def _trend_claim(records, cid, claim, source, metric: str, rising: bool, th: ClaimThresholds) -> ClaimResult:
    unit = METRIC_BY_KEY[metric].unit
    word = "grows" if rising else "falls"
    threshold = (
        f"{word} = each higher velocity {'raises' if rising else 'lowers'} the whole-record peak "
        f"({metric}) by more than {th.trend_tolerance:.0%}"
    )
    groups = [g for g in vary_groups(records, "drive.velocity") if values_known(g, metric)]
    if not groups:
        velocities = sorted(
            {r.parameters.get("drive.velocity") for r in _ok(records) if r.entry.parameters is not None}
        )
        return ClaimResult(
            cid,
            claim,
            source,
            threshold,
            NOT_APPLICABLE,
            f"needs >= 2 cases differing only in drive.velocity; velocities here: "
            f"{', '.join(format_evidence(v, 'm/s') for v in velocities) or 'none'}",
        )
    verdicts, lines = [], []
    for group in groups:
        peaks = [g.peak(metric) for g in group]
        changes = [(b - a) / abs(a) if a else math.inf for a, b in zip(peaks, peaks[1:])]
        verdicts.append(all(c > th.trend_tolerance if rising else c < -th.trend_tolerance for c in changes))
        chain = " → ".join(
            f"{format_evidence(g.parameters['drive.velocity'], 'm/s')}: {format_evidence(p, unit)}"
            for g, p in zip(group, peaks)
        )
        lines.append(f"{chain} (changes {', '.join(f'{c:+.1%}' for c in changes)})")
    return ClaimResult(cid, claim, source, threshold, HOLDS if all(verdicts) else FAILS, "; ".join(lines))


def _spread_claim(
    records, cid, claim, source, metrics: Sequence[str], little: bool, th: ClaimThresholds
) -> ClaimResult:
    limit = th.little_spread if little else th.strong_spread
    threshold = (
        f"relative spread (max - min) / mean of the peaks over the centre-of-mass positions "
        f"{'below' if little else 'above'} {limit:.0%} for {', '.join(metrics)}"
    )
    groups = [g for g in vary_groups(records, "body.com_offset") if all(values_known(g, m) for m in metrics)]
    if not groups:
        return ClaimResult(
            cid, claim, source, threshold, NOT_APPLICABLE, "needs >= 2 cases differing only in body.com_offset"
        )
    verdicts, lines = [], []
    for group in groups:
        for metric in metrics:
            unit = METRIC_BY_KEY[metric].unit
            peaks = np.array([g.peak(metric) for g in group], dtype=float)
            spread = float((peaks.max() - peaks.min()) / np.mean(np.abs(peaks))) if np.any(peaks) else 0.0
            verdicts.append(spread < limit if little else spread > limit)
            offsets = ", ".join(
                f"{com_position(g.parameters['body.com_offset'])} "
                f"({1e3 * g.parameters['body.com_offset']:+.0f} mm): {format_evidence(p, unit)}"
                for g, p in zip(group, peaks)
            )
            lines.append(f"{metric}: {offsets}; spread {spread:.1%}")
    return ClaimResult(cid, claim, source, threshold, HOLDS if all(verdicts) else FAILS, "; ".join(lines))


def _extreme_claim(records, cid, claim, source, metrics: Sequence[str], position: str, largest: bool) -> ClaimResult:
    threshold = (
        f"the case with the centre of mass {position} has the {'largest' if largest else 'smallest'} "
        f"whole-record peak of {', '.join(metrics)} among cases differing only in body.com_offset"
    )
    groups = []
    for g in vary_groups(records, "body.com_offset"):
        if any(com_position(m.parameters["body.com_offset"]) == position for m in g) and all(
            values_known(g, m) for m in metrics
        ):
            groups.append(g)
    if not groups:
        return ClaimResult(
            cid,
            claim,
            source,
            threshold,
            NOT_APPLICABLE,
            f"needs cases differing only in body.com_offset, one of them with the centre of mass {position}",
        )
    verdicts, lines = [], []
    for group in groups:
        # the most extreme offset of that side stands for it (e.g. the most negative one for "rear")
        target = (
            group[-1]
            if position == "front"
            else group[0]
            if position == "rear"
            else min(group, key=lambda m: abs(m.parameters["body.com_offset"]))
        )
        for metric in metrics:
            unit = METRIC_BY_KEY[metric].unit
            pick = (max if largest else min)(group, key=lambda m: m.peak(metric))
            verdicts.append(pick is target)
            lines.append(
                f"{metric}: "
                + ", ".join(
                    f"{com_position(m.parameters['body.com_offset'])}: {format_evidence(m.peak(metric), unit)}"
                    for m in group
                )
            )
    return ClaimResult(cid, claim, source, threshold, HOLDS if all(verdicts) else FAILS, "; ".join(lines))


def _front_rear_claim(records, cid, claim, source, quantity: str) -> ClaimResult:
    unit = QUANTITY_BY_KEY[quantity].unit
    threshold = (
        f"in every case, the peak |x| of {quantity} in the front-disc event window is larger than in the "
        f"rear-disc window (windows: from each disc's weld contact to the next disc's)"
    )
    cases = [r for r in _ok(records) if {"front disc", "rear disc"} <= set(r.event_peaks.get(quantity, {}))]
    if not cases:
        return ClaimResult(
            cid,
            claim,
            source,
            threshold,
            NOT_APPLICABLE,
            "no case in which both discs passed the weld (or no event peaks)",
        )
    verdicts, lines = [], []
    for r in cases:
        front, rear = r.event_peaks[quantity]["front disc"], r.event_peaks[quantity]["rear disc"]
        verdicts.append(front > rear)
        lines.append(f"{r.name}: front {format_evidence(front, unit)}, rear {format_evidence(rear, unit)}")
    return ClaimResult(cid, claim, source, threshold, HOLDS if all(verdicts) else FAILS, "; ".join(lines))


def _content_claim(
    records, cid, claim, source, kind: str, fmax_hz: float, quantities: Sequence[str], th: ClaimThresholds
) -> ClaimResult:
    spectrum = "squared amplitude spectrum" if kind == "amplitude" else "PSD"
    threshold = (
        f"at least {th.content_share:.0%} of the {spectrum}"
        f" energy at <= {fmax_hz:g} Hz, for {', '.join(quantities)}, of the reading's own spectrum (at the "
        "paper's 250 Hz output everything lies below the 125 Hz Nyquist frequency, so the claim holds there "
        "trivially)"
    )
    keys = [f"{kind}/{q}/{fmax_hz:g}" for q in quantities]
    cases = [r for r in _ok(records) if all(k in r.spectral_share for k in keys)]
    if not cases:
        return ClaimResult(cid, claim, source, threshold, NOT_APPLICABLE, "no spectra available")
    verdicts, lines = [], []
    for r in cases:
        shares = [r.spectral_share[k] for k in keys]
        verdicts.extend(s >= th.content_share for s in shares)
        lines.append(f"{r.name}: " + ", ".join(f"{q} {s:.1%}" for q, s in zip(quantities, shares)))
    return ClaimResult(cid, claim, source, threshold, HOLDS if all(verdicts) else FAILS, "; ".join(lines))


def evaluate_claims(
    records: Sequence[CaseSummary | ClaimRecord], thresholds: ClaimThresholds | None = None
) -> list[ClaimResult]:
    """Check the paper's claims on a study's cases, at each reading the records carry.

    Parameters
    ----------
    records : sequence of CaseSummary or ClaimRecord
        Summary entries (name, status, parameters, peaks), or the records :func:`claim_record`
        builds, which add the event peaks (quantity -> {"front disc": peak, "rear disc": peak})
        and the spectral shares ("amplitude/axial_com/200" -> share).
    thresholds : ClaimThresholds, optional
        What "grows", "changes little", "mainly within" mean in numbers.

    Returns
    -------
    list of ClaimResult
        One per claim: holds, does not hold, or not applicable (with the reason) at the raw reading
        (``status``, ``evidence``) and at each reading the records carry (``readings``: raw, then the
        filtered and the point-sampled ones where :func:`claim_record` built them).
    """
    th = thresholds or ClaimThresholds()
    raw = _claims_at(records, th)
    labels = _reading_labels(records)
    judged = {reading: _claims_at([_as_record(r).at(reading) for r in records], th) for reading in labels}
    return [
        dataclasses.replace(
            claim,
            readings=(
                ReadingVerdict("raw", "raw", claim.status, claim.evidence),
                *(ReadingVerdict(k, labels[k], judged[k][i].status, judged[k][i].evidence) for k in labels),
            ),
        )
        for i, claim in enumerate(raw)
    ]


def _claims_at(records: Sequence[CaseSummary | ClaimRecord], th: ClaimThresholds) -> list[ClaimResult]:
    """Every claim judged on the records as given (one reading)."""
    return (
        _velocity_claims(records, th)
        + _com_spread_claims(records, th)
        + _com_extreme_claims(records)
        + _disc_and_spectrum_claims(records, th)
    )


def _reading_labels(records: Sequence[CaseSummary | ClaimRecord]) -> dict[str, str]:
    """The readings beyond raw that some ok record carries, in :data:`READINGS` order -> their labels."""
    labels: dict[str, str] = {}
    for reading in READINGS[1:]:
        for record in _ok(records):
            if reading in record.readings:
                labels.setdefault(reading, record.readings[reading].label)
    return labels


def _velocity_claims(records, th: ClaimThresholds) -> list[ClaimResult]:
    """The peaks' trends with the motion velocity (Sec. 5.1)."""
    return [
        _trend_claim(
            records,
            "axial_grows_with_velocity",
            "The axial acceleration peak grows with the motion velocity",
            "Abstract; Sec. 5.1 (1), Fig. 6a, d, g",
            "peak_axial_acc_com_g",
            True,
            th,
        ),
        _trend_claim(
            records,
            "pitch_falls_with_velocity",
            "The pitch acceleration peak falls as the velocity rises",
            "Abstract; Sec. 5.1 (2), Fig. 7a, d, g",
            "peak_pitch_acc_com_deg_s2",
            False,
            th,
        ),
        _trend_claim(
            records,
            "vertical_falls_with_velocity",
            "The vertical acceleration peak falls as the velocity rises",
            "Abstract; Sec. 5.1 (3), Fig. 8a, d, g",
            "peak_vertical_acc_com_g",
            False,
            th,
        ),
    ]


def _com_spread_claims(records, th: ClaimThresholds) -> list[ClaimResult]:
    """How much the centre-of-mass position changes each response (Sec. 5.2)."""
    return [
        _spread_claim(
            records,
            "com_axial_little",
            "The centre-of-mass position changes the axial response little",
            "Abstract; Sec. 5.2 (1), Fig. 9; Conclusion (3)",
            ("peak_axial_acc_front_g",),
            True,
            th,
        ),
        _spread_claim(
            records,
            "com_pitch_strong",
            "The centre-of-mass position changes the pitch response strongly",
            "Abstract; Sec. 5.2 (2), Fig. 10; Conclusion (3)",
            ("peak_pitch_acc_com_deg_s2",),
            False,
            th,
        ),
        _spread_claim(
            records,
            "com_vertical_strong",
            "The centre-of-mass position changes the vertical response strongly",
            "Abstract; Sec. 5.2 (3), Fig. 11; Conclusion (3)",
            ("peak_vertical_acc_front_g",),
            False,
            th,
        ),
    ]


def _com_extreme_claims(records) -> list[ClaimResult]:
    """Which centre-of-mass position gives the largest or weakest response (Sec. 5.2; Conclusion (3))."""
    return [
        _extreme_claim(
            records,
            "com_middle_pitch_largest",
            "With the centre of mass in the middle the pitch vibration is the most obvious",
            "Sec. 5.2 (2), Fig. 10; Conclusion (3)",
            ("peak_pitch_acc_com_deg_s2",),
            "middle",
            True,
        ),
        _extreme_claim(
            records,
            "com_rear_front_vertical_largest",
            "With the centre of mass in the rear the front-end vertical vibration is the most intense",
            "Conclusion (3)",
            ("peak_vertical_acc_front_g",),
            "rear",
            True,
        ),
        _extreme_claim(
            records,
            "com_front_weakest",
            "With the centre of mass in the front the axial, pitch and vertical vibrations are the weakest",
            "Conclusion (3)",
            ("peak_axial_acc_front_g", "peak_pitch_acc_com_deg_s2", "peak_vertical_acc_front_g"),
            "front",
            False,
        ),
    ]


def _disc_and_spectrum_claims(records, th: ClaimThresholds) -> list[ClaimResult]:
    """The front disc against the rear one, and where the spectra's content lies (Sec. 5.1; Conclusion (1), (2))."""
    spectral = ("axial_com", "vertical_com", "pitch_com")
    return [
        _front_rear_claim(
            records,
            "front_disc_vertical_larger",
            "The front disc's vertical acceleration peak is larger than the rear disc's",
            "Sec. 5.1 (3), Fig. 8a (6.06 g vs 4.27 g); Conclusion (1)",
            "vertical_com",
        ),
        _content_claim(
            records,
            "amplitude_within_200hz",
            "The main amplitude-spectrum content lies within 0–200 Hz",
            "Sec. 5.1 (1), Fig. 6b; Conclusion (2)",
            "amplitude",
            th.amplitude_fmax_hz,
            spectral,
            th,
        ),
        _content_claim(
            records,
            "psd_within_150hz",
            "The main power-spectrum content lies within 0–150 Hz",
            "Conclusion (2)",
            "psd",
            th.psd_fmax_hz,
            spectral,
            th,
        ),
    ]
