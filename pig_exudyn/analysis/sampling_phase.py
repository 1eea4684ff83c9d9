"""The paper's 250 Hz reading as a band over the sampling phase, not one accidental phase.

The paper's solver writes 250 outputs per second (1 s in 250 steps, Sec. 4.2): it reads a signal at
``t0 + phase + k / 250`` s, and where ``phase`` falls is an accident of the clock. A rod tip crosses
the 10 mm bead in 2.9-6.7 ms at 3.5-1.5 m/s, so a weld spike lies between two outputs or on one of
them by that accident alone. :func:`phase_band` reads the signal at every phase of one output
period and gives the smallest, the median and the largest of the readings: the spread a reader of
the paper's figures must allow before a difference means anything. The phase-0 member is the
point-sampled reading of :func:`pig_exudyn.analysis.filters.sample_at_rate`.

The phases are spaced by the record's own step (at most :data:`MAX_PHASES` of them), so the largest
reading over the phases is the record's own peak where the output period is a whole number of steps
(linear interpolation between samples elsewhere).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pig_exudyn.analysis.filters import SamplingError
from pig_exudyn.results.formatting import format_value

__all__ = ["MAX_PHASES", "MEASURES", "PhaseBand", "phase_band"]

MAX_PHASES = 400  #: [-] phases per output period at most (4 ms at 10 us steps)
MEASURES = ("peak_abs", "max", "min")  #: what a reading of a window takes: its largest magnitude, maximum, minimum


@dataclass(frozen=True)
class PhaseBand:
    """The magnitude of one measure point-sampled at every phase of the output period.

    Magnitudes, as the paper's values are compared (:func:`pig_exudyn.analysis.fidelity.within`):
    the paper prints some minima without their sign.
    """

    low: float  #: [unit of the signal] the smallest reading over the phases
    median: float  #: [unit of the signal]
    high: float  #: [unit of the signal] the largest reading over the phases
    phase0: float  #: [unit of the signal] the reading at phase 0 (the report's point-sampled column)
    phases: int  #: [-] phases read
    rate_hz: float  #: [Hz] the output rate
    #: [unit of the signal] the reading at each phase (empty where the band was read back from a record)
    readings: tuple[float, ...] = field(default=(), repr=False, compare=False)

    def share_within(self, value: float, tolerance: float) -> float:
        """The share of the phases whose reading lies within ``tolerance`` (relative) of ``abs(value)`` [-].

        How likely one clock - the paper's - is to read ``value``: a band can reach a number at a few
        phases only. NaN where the per-phase readings are not kept or ``value`` is unknown.

        Parameters
        ----------
        value : float
            The number to read, e.g. the paper's [unit of the signal].
        tolerance : float
            Relative tolerance [-].

        Returns
        -------
        float
            Between 0 and 1.
        """
        if not self.readings or not math.isfinite(value) or value == 0:
            return math.nan
        readings = np.asarray(self.readings)
        return float(np.mean(np.abs(readings - abs(value)) <= tolerance * abs(value)))

    def contains(self, value: float, tolerance: float = 0.0) -> bool:
        """Tell whether ``abs(value)`` lies in the band, each edge widened by ``tolerance`` (relative).

        Parameters
        ----------
        value : float
            A number to place, e.g. the paper's [unit of the signal].
        tolerance : float
            Relative widening of the band's edges [-]: ``low * (1 - tolerance)`` to ``high * (1 + tolerance)``.

        Returns
        -------
        bool
            False where ``value`` or the band is unknown.
        """
        if not (math.isfinite(value) and math.isfinite(self.low) and math.isfinite(self.high)):
            return False
        return self.low * (1.0 - tolerance) <= abs(value) <= self.high * (1.0 + tolerance)

    @property
    def spread(self) -> float:
        """The ratio high / low [-]: how far the phase alone moves the reading (inf where low is 0, NaN unknown)."""
        if not (math.isfinite(self.low) and math.isfinite(self.high)):
            return math.nan
        return self.high / self.low if self.low > 0 else math.inf

    def text(self, digits: int = 3) -> str:
        """The band as a report cell, e.g. ``"4.6-11 (median 7.1)"``.

        Parameters
        ----------
        digits : int
            Significant digits of each number.

        Returns
        -------
        str
            Lowest-highest (median); ``"-"`` for an unknown band.
        """
        if not math.isfinite(self.high):
            return "-"
        low, high, median = (format_value(v, digits) for v in (self.low, self.high, self.median))
        return f"{low}-{high} (median {median})"


def _phase_count(time: np.ndarray, period: float, phases: int | None) -> int:
    if phases is not None:
        if phases < 1:
            raise SamplingError(f"phases must be at least 1, got {phases}")
        return int(phases)
    step = float(np.median(np.diff(time))) if time.size > 1 else period
    return int(min(MAX_PHASES, max(1, round(period / step))))


def phase_band(
    time: np.ndarray,
    values: np.ndarray,
    rate_hz: float,
    start_s: float | None = None,
    end_s: float | None = None,
    measure: str = "peak_abs",
    phases: int | None = None,
) -> PhaseBand:
    """Read a signal point-sampled at ``rate_hz`` at every phase of the output period; the band of the readings.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    values : ndarray
        Samples [any unit].
    rate_hz : float
        Output rate [Hz], e.g. the paper's 250 Hz.
    start_s, end_s : float, optional
        The window a reading takes its measure over [s] (an event's window); the whole record by default.
        The output clock starts at ``time[0]`` whatever the window.
    measure : str
        ``"peak_abs"`` (largest magnitude), ``"max"`` or ``"min"`` of the samples in the window.
    phases : int, optional
        Phases read, evenly over one period; default one per record step, at most :data:`MAX_PHASES`.

    Returns
    -------
    PhaseBand
        Magnitudes of the measure over the phases at which the window holds a sample; NaN throughout
        if none does.

    Raises
    ------
    SamplingError
        A rate or a phase count that is not positive, or an unknown measure.
    """
    if rate_hz <= 0.0:
        raise SamplingError(f"output rate {rate_hz} Hz must be positive")
    if measure not in MEASURES:
        raise SamplingError(f"unknown measure {measure!r}: one of {', '.join(MEASURES)}")
    time = np.asarray(time, dtype=float)
    values = np.asarray(values, dtype=float)
    period = 1.0 / rate_hz
    count = _phase_count(time, period, phases)
    start = time[0] if start_s is None else max(float(start_s), time[0])
    end = time[-1] if end_s is None else min(float(end_s), time[-1])
    # output instants t0 + phase + k*period, one row per phase; the clock starts with the record
    offsets = period * np.arange(count) / count
    first = max(0, int(np.floor((start - time[0]) / period)) - 1)  # only the ticks near the window
    last = int(np.floor((end - time[0]) / period + 1e-9)) + 1
    ticks = period * np.arange(first, last)
    grid = time[0] + offsets[:, None] + ticks[None, :]
    inside = (grid >= start - 1e-12) & (grid <= end + 1e-12)
    read = np.where(inside, np.interp(grid, time, values), np.nan)
    has = inside.any(axis=1)
    if not has.any():
        return PhaseBand(math.nan, math.nan, math.nan, math.nan, count, rate_hz)
    read = read[has]
    with np.errstate(invalid="ignore"):
        if measure == "peak_abs":
            per_phase = np.nanmax(np.abs(read), axis=1)
        else:
            per_phase = np.abs(np.nanmax(read, axis=1) if measure == "max" else np.nanmin(read, axis=1))
    phase0 = float(per_phase[0]) if has[0] else math.nan
    return PhaseBand(
        float(per_phase.min()),
        float(np.median(per_phase)),
        float(per_phase.max()),
        phase0,
        int(has.sum()),
        rate_hz,
        tuple(float(v) for v in per_phase),
    )
