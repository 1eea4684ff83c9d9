"""The records a claim is judged on and the verdicts it gives, at each reading of a case.

:func:`claim_record` turns a case's analysis into a :class:`ClaimRecord` per reading (:data:`READINGS`:
raw at step resolution, through the report's low-pass filter, point-sampled at the paper's output
rate); :mod:`pig_exudyn.analysis.claims` judges the paper's claims on them and returns a
:class:`ClaimResult` with a :class:`ReadingVerdict` per reading. Which reading to quote for what:
``docs/user_guide/reports.rst`` ("Which number to quote").
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import QUANTITY_OF_METRIC, CaseAnalysis, SignalAnalysis
from pig_exudyn.results.summary import CaseSummary

__all__ = [
    "FAILS",
    "HOLDS",
    "NOT_APPLICABLE",
    "READINGS",
    "ClaimRecord",
    "ClaimResult",
    "ReadingVerdict",
    "claim_record",
]

HOLDS, FAILS, NOT_APPLICABLE = "holds", "does not hold", "not applicable"
#: the readings a claim is judged at, in the report's order: step resolution (the summary's peaks),
#: through the report's low-pass filter, point-sampled at the paper's output rate (the names of
#: :class:`~pig_exudyn.analysis.case_analysis.CaseAnalysis`'s ``step``, ``filtered``, ``paper_rate``)
READINGS = ("raw", "filtered", "paper_rate")


@dataclass(frozen=True)
class ReadingVerdict:
    """A claim's verdict at one reading."""

    reading: str  #: one of :data:`READINGS`
    label: str  #: as the report's columns name it: "raw", "CFC 60", "250 Hz"
    status: str  #: HOLDS, FAILS or NOT_APPLICABLE
    evidence: str  #: the numbers at this reading


@dataclass(frozen=True)
class ClaimResult:
    """One claim of the paper, checked against a study at each reading."""

    id: str
    claim: str
    source: str  #: section / figure / conclusion
    threshold: str  #: what the words mean in numbers
    status: str  #: HOLDS, FAILS or NOT_APPLICABLE at the raw reading (step resolution), as before readings
    evidence: str  #: measured numbers at the raw reading, or why the claim cannot be checked here
    readings: tuple[ReadingVerdict, ...] = ()  #: the verdict at each reading the records carry, raw first

    def at(self, reading: str) -> ReadingVerdict | None:
        """The verdict at one reading.

        Parameters
        ----------
        reading : str
            One of :data:`READINGS`.

        Returns
        -------
        ReadingVerdict or None
            None if the claim was not judged at that reading (no record carried it).
        """
        return next((r for r in self.readings if r.reading == reading), None)

    @property
    def disagreement(self) -> str:
        """Where the readings' verdicts differ, e.g. "holds raw, does not hold at CFC 60: CFC 60: ..."; else "".

        Only decided verdicts count: a reading at which the claim is not applicable disagrees with none.
        """
        decided = [r for r in self.readings if r.status in (HOLDS, FAILS)]
        if len({r.status for r in decided}) < 2:
            return ""
        groups: dict[str, list[str]] = {}
        for r in decided:
            groups.setdefault(r.status, []).append("raw" if r.reading == "raw" else f"at {r.label}")
        verdict = ", ".join(f"{status} {' and '.join(where)}" for status, where in groups.items())
        first = decided[0].status
        numbers = "; ".join(f"{r.label}: {r.evidence}" for r in decided if r.status != first)
        return f"{verdict}: {numbers}"


@dataclass(frozen=True)
class ClaimRecord:
    """A case's summary entry and what the claims need beyond it, from its analysis at step resolution."""

    entry: CaseSummary
    event_peaks: dict[str, dict[str, float]] = field(default_factory=dict)  #: quantity -> disc event -> |peak|
    spectral_share: dict[str, float] = field(default_factory=dict)  #: "amplitude/axial_com/200" -> share [-]
    #: summary peak key -> whole-record peak at this reading; None: the summary's own (the raw reading)
    peaks: dict[str, float] | None = None
    reading: str = "raw"  #: one of :data:`READINGS`
    label: str = "raw"  #: the reading as the report names it ("raw", "CFC 60", "250 Hz")
    readings: dict[str, ClaimRecord] = field(default_factory=dict)  #: the same case at the other readings

    def at(self, reading: str) -> ClaimRecord:
        """The same case at another reading; without it, a record with no peaks there (judged as missing).

        Parameters
        ----------
        reading : str
            One of :data:`READINGS`.

        Returns
        -------
        ClaimRecord
            The record at that reading.
        """
        if reading == self.reading:
            return self
        return self.readings.get(reading) or ClaimRecord(self.entry, peaks={}, reading=reading, label=reading)

    @property
    def name(self) -> str:
        """The case name (of its summary entry)."""
        return self.entry.name

    @property
    def ok(self) -> bool:
        """Whether the case solved (its summary entry's status is ``"ok"``)."""
        return self.entry.ok

    @property
    def parameters(self) -> dict[str, Any]:
        """The case's parameters (of its summary entry); empty if it records none."""
        return self.entry.parameters or {}

    def peak(self, key: str) -> float | None:
        """A summary peak of the case (see :meth:`CaseSummary.peak <pig_exudyn.results.summary.CaseSummary.peak>`).

        Parameters
        ----------
        key : str
            A peak key of ``summary.json``, e.g. ``"peak_axial_acc_com_g"``.

        Returns
        -------
        float or None
            The whole-record peak at this record's reading in the unit its key names, or None if the
            case has none there.
        """
        return self.entry.peak(key) if self.peaks is None else self.peaks.get(key)


def claim_record(case: CaseAnalysis) -> ClaimRecord:
    """The summary entry plus what the claims need beyond it (event peaks, spectral shares), at each reading.

    Parameters
    ----------
    case : CaseAnalysis
        A case's analysis; its step-resolution readings (``case.step``) make the raw record, its
        filtered (``case.filtered``, unless the filter is ``none``) and point-sampled
        (``case.paper_rate``) readings the records at the other :data:`READINGS`.

    Returns
    -------
    ClaimRecord
        The case's summary entry; per quantity the absolute peak of each disc event (the whole-record
        event left out); and each spectral share keyed ``"<kind>/<quantity>/<limit>"``
        (e.g. ``"amplitude/axial_com/200"``) [-]; the same at the other readings in ``readings``.
    """
    others = {}
    if case.filter.cfc is not None and case.filtered:
        others["filtered"] = _reading_record(case.entry, case.filtered, "filtered", case.filter.short)
    if case.paper_rate:
        others["paper_rate"] = _reading_record(case.entry, case.paper_rate, "paper_rate", _rate_label(case.paper_rate))
    raw = _reading_record(case.entry, case.step, "raw", "raw", summary_peaks=True)
    return dataclasses.replace(raw, readings=others)


def _rate_label(analyses: dict[str, SignalAnalysis]) -> str:
    """ "250 Hz": the rate of a point-sampled reading, read from its sample times."""
    time = next(iter(analyses.values())).time_s
    return f"{1.0 / float(np.median(np.diff(time))):.4g} Hz" if time.size > 1 else "point-sampled"


def _reading_record(
    entry: CaseSummary, analyses: dict[str, SignalAnalysis], reading: str, label: str, summary_peaks: bool = False
) -> ClaimRecord:
    """A case's claim record at one reading: its event peaks, spectral shares and (unless the summary's) peaks."""
    event_peaks = {
        key: {name: ev.peak_abs for name, ev in sa.events.items() if name != "record"} for key, sa in analyses.items()
    }
    spectral_share = {
        f"{kind}/{key}/{limit}": share
        for key, sa in analyses.items()
        for name, share in sa.shares.items()
        for kind, limit in [name.split("/")]
    }
    peaks = None
    if not summary_peaks:
        peaks = {
            metric: analyses[q.key].events["record"].peak_abs
            for metric, q in QUANTITY_OF_METRIC.items()
            if q.key in analyses and "record" in analyses[q.key].events
        }
    return ClaimRecord(entry, event_peaks, spectral_share, peaks, reading, label)
