"""Which number to quote: what each reading of a study report is and what it is for.

A report gives every peak three ways (raw, through its low-pass filter, point-sampled at the paper's
output rate) and the filter changes a weld peak 2-4 times. :func:`reading_guide` says per table
column which reading it is and what to quote it for, by the SAE J211-1 channel classes (SAE J211-1,
Instrumentation for Impact Test, Part 1 - Electronic Instrumentation, Appendix E); the report renders
it once (``_readings.html.j2`` / ``_readings.md.j2``). The reasoning at length:
``docs/user_guide/reports.rst`` ("Which number to quote").
"""

from __future__ import annotations

from dataclasses import dataclass

from pig_exudyn.analysis.filters import CFC_CLASSES, LowPassFilter

__all__ = ["CLASS_PURPOSE", "ReadingRow", "reading_guide"]

#: channel frequency class -> what a reading through it is for (after SAE J211-1 Appendix E)
CLASS_PURPOSE: dict[int, str] = {
    60: "the body's motion and the loads on it: the PIG's acceleration as a body-mounted sensor would give it "
    "(SAE J211-1: CFC 60 for structural accelerations compared as a whole vehicle, and for barrier and belt loads)",
    180: "velocity or displacement integrated from an acceleration (the SAE J211-1 class for that), and a first "
    "look at the impact",
    600: "the impact itself and the structural response of a part, a disc (SAE J211-1: component analysis)",
    1000: "the sharpest part of the impact: the contact spike and the disc's ringing (SAE J211-1's widest class)",
}


@dataclass(frozen=True)
class ReadingRow:
    """One reading of the report: the column that shows it, what it is, what to quote it for."""

    column: str  #: as the report's tables head it: "raw", "CFC 60", "@ 250 Hz"
    what: str  #: how the number is read
    quote_for: str  #: what the number is for


def reading_guide(flt: LowPassFilter | None, rate_hz: float) -> list[ReadingRow]:
    """The report's readings: raw, the filtered one (unless the filter is ``none``), the point-sampled one.

    Parameters
    ----------
    flt : LowPassFilter or None
        The report's low-pass filter; None or ``none``: no filtered reading.
    rate_hz : float
        The point-sampled reading's rate [Hz] (``paper_output_rate_hz``; 250 Hz: the paper's output).

    Returns
    -------
    list of ReadingRow
        One per column the report's peak tables and claim badges carry, in their order.
    """
    rows = [
        ReadingRow(
            "raw",
            "every solver step (step resolution), no filter; the summary's own peaks",
            "convergence checks: step, solver and model comparisons set raw peaks against each other. Not a "
            "measured value: a 1 ms contact spike reaches no sensor unfiltered",
        )
    ]
    if flt is not None and flt.cfc is not None:
        others = [f"CFC{c}" for c in CFC_CLASSES if c != flt.cfc]
        rows.append(
            ReadingRow(
                flt.short,
                f"through {flt.label}: the phaseless 4-pole Butterworth of SAE J211-1 Appendix C",
                f"{CLASS_PURPOSE[flt.cfc]}. Another purpose, another class: --option filter={others[0]} "
                f"(or {', '.join(others[1:])})",
            )
        )
    paper = " (the paper's output rate: 1 s in 250 steps, Sec. 4.2)" if abs(rate_hz - 250.0) < 1e-9 else ""
    rows.append(
        ReadingRow(
            f"@ {rate_hz:g} Hz",
            f"the raw signal read every {1e3 / rate_hz:g} ms without a filter{paper}",
            "setting a number beside the paper's (ADAMS output at that rate); a spike between two samples is missed",
        )
    )
    return rows
