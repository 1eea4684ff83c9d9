"""How a compared number is judged and counted: magnitudes, frequencies and peaks against the phase band.

A magnitude holds within a relative tolerance (:func:`pig_exudyn.analysis.fidelity.within`); a
frequency within one spectral bin (:func:`frequency_holds`); a peak is also placed against our 250 Hz
reading over every phase of the output clock (:func:`band_verdict`). :func:`score` counts a set's
numbers by kind, so easy hits (frequencies at 1 Hz) and hard ones (magnitudes at 25 %) are not mixed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from pig_exudyn.analysis.fidelity import DEFAULT_TOLERANCE, within
from pig_exudyn.analysis.paper_values import PaperComparison

IN_BAND, NEAR_BAND, OUTSIDE = "inside", "near", "outside"  #: a paper magnitude against our 250 Hz phase band


def frequency_holds(model: float, paper: float, resolution_hz: float) -> bool:
    """Tell whether a frequency reproduces the paper's: within one spectral bin.

    A spectrum of a 1 s record (the paper's, Sec. 4.2) resolves 1 Hz; two peaks one bin apart cannot
    be told apart, and a relative tolerance would pass a 9.4 Hz fundamental read as 7 Hz (25 %).

    Parameters
    ----------
    model, paper : float
        The two frequencies [Hz].
    resolution_hz : float
        The coarser of the two spectra's bin spacings [Hz] (:attr:`PaperComparison.resolution_hz`).

    Returns
    -------
    bool
        True if ``abs(model - paper) <= resolution_hz``; False where any is unknown.
    """
    if not (math.isfinite(model) and math.isfinite(paper) and math.isfinite(resolution_hz)):
        return False
    return abs(model - paper) <= resolution_hz * (1.0 + 1e-9)


def band_verdict(row: PaperComparison, tolerance: float = DEFAULT_TOLERANCE) -> str:
    """Place the paper's magnitude against our 250 Hz reading over every sampling phase.

    Parameters
    ----------
    row : PaperComparison
        A peak row (its :attr:`~PaperComparison.band` set).
    tolerance : float
        Relative widening of the band's edges [-] for :data:`NEAR_BAND`.

    Returns
    -------
    str
        :data:`IN_BAND` (some phase of the output clock reads the paper's number), :data:`NEAR_BAND`
        (within ``tolerance`` of an edge), :data:`OUTSIDE`; ``""`` for a row without a band.
    """
    if row.band is None or not math.isfinite(row.band.high):
        return ""
    if row.band.contains(row.paper):
        return IN_BAND
    return NEAR_BAND if row.band.contains(row.paper, tolerance) else OUTSIDE


def row_holds(row: PaperComparison, reading: str, tolerance: float = DEFAULT_TOLERANCE) -> bool:
    """Tell whether one reading of a row reproduces the paper: a frequency within its bin, a magnitude within
    ``tolerance``, the phase band (``reading="band"``) holding the paper's number within ``tolerance``.

    Parameters
    ----------
    row : PaperComparison
        One compared number.
    reading : str
        ``"step"``, ``"paper_rate"``, ``"filtered"`` or ``"band"`` (magnitudes only).
    tolerance : float
        Relative tolerance on magnitudes [-].

    Returns
    -------
    bool
        The verdict.
    """
    if reading == "band":
        return band_verdict(row, tolerance) in (IN_BAND, NEAR_BAND)
    value = row.reading(reading)
    if row.is_frequency:
        return frequency_holds(value, row.paper, row.resolution_hz)
    return within(value, row.paper, tolerance)


@dataclass(frozen=True)
class Score:
    """A set's quoted numbers counted by kind: magnitudes, spectral frequencies, Table 2's modes apart."""

    magnitudes: int  #: peaks, maxima, minima and spectral amplitudes compared
    magnitudes_step: int  #: of those, within the tolerance at step resolution
    magnitudes_rate: int  #: within the tolerance at the phase-0 250 Hz reading
    peaks: int  #: the magnitudes with a phase band (peaks, maxima, minima)
    peaks_in_band: int  #: the paper's number inside our band over the sampling phases
    peaks_near_band: int  #: inside the band widened by the tolerance (the in-band ones included)
    frequencies: int  #: spectral frequencies compared (peaks, band edges, fundamentals)
    frequencies_step: int  #: within one spectral bin at step resolution
    frequencies_rate: int  #: within one bin at 250 Hz
    modes: int  #: Table 2 modes compared (rigid-body modes left out)
    modes_within: int  #: within the tolerance


def score(
    rows: Sequence[PaperComparison], modes: Sequence[tuple[float, float]], tolerance: float = DEFAULT_TOLERANCE
) -> Score:
    """Count a set's reproduced numbers by kind and reading.

    Parameters
    ----------
    rows : sequence of PaperComparison
        The set's compared numbers.
    modes : sequence of (float, float)
        Table 2's frequency and ours [Hz] per mode (ours NaN where the set has no match).
    tolerance : float
        Relative tolerance on magnitudes and modal frequencies [-].

    Returns
    -------
    Score
        The counts.
    """
    mags = [r for r in rows if not r.is_frequency]
    freqs = [r for r in rows if r.is_frequency]
    peaks = [r for r in mags if r.band is not None]
    verdicts = [band_verdict(r, tolerance) for r in peaks]
    return Score(
        len(mags),
        sum(row_holds(r, "step", tolerance) for r in mags),
        sum(row_holds(r, "paper_rate", tolerance) for r in mags),
        len(peaks),
        verdicts.count(IN_BAND),
        verdicts.count(IN_BAND) + verdicts.count(NEAR_BAND),
        len(freqs),
        sum(row_holds(r, "step", tolerance) for r in freqs),
        sum(row_holds(r, "paper_rate", tolerance) for r in freqs),
        len(modes),
        sum(within(ours, paper, tolerance) for paper, ours in modes),
    )
