"""Signal analysis of sampled results: uniform-sampling check, spectra, PSD, energy bands, peaks.

Pure functions on numpy arrays; results are frozen dataclasses whose fields carry their units.
Conventions (the paper's, Sec. 5):

* accelerations are quoted in g, pitch accelerations in deg/s^2 (the constants and conversions:
  :mod:`pig_exudyn.analysis.metrics`);
* the amplitude spectrum is single-sided and scaled so that a sine of amplitude ``A`` shows ``A``;
* the power spectral density is Welch's one-sided density of the signal in m/s^2 (or deg/s^2),
  so its unit is m^2/(Hz s^4) (or deg^2/(Hz s^4));
* an FFT or PSD is only ever taken of uniformly sampled data (:func:`require_uniform` refuses the
  rest; :func:`pig_exudyn.results.timeseries.resample_signal`, the package's one resampler, makes it
  uniform on request).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import signal as sps

from pig_exudyn.errors import PigError
from pig_exudyn.results.timeseries import resample_signal


class SamplingError(PigError):
    """A signal is not uniformly sampled (or too short) for the requested analysis."""


# ---------------------------------------------------------------- sampling


def require_uniform(time: np.ndarray, rtol: float = 1e-6) -> float:
    """Return the sampling step of ``time`` [s]; raise if the samples are not uniformly spaced.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    rtol : float
        Largest allowed relative deviation of any step from the median step [-].

    Returns
    -------
    float
        The (median) sampling step [s].

    Raises
    ------
    SamplingError
        Fewer than two samples, a non-increasing time, or a step off the median by more than ``rtol``.

    Examples
    --------
    >>> import numpy as np
    >>> require_uniform(np.array([0.0, 0.5, 1.0, 1.5]))
    0.5
    """
    time = np.asarray(time, dtype=float)
    if time.size < 2:
        raise SamplingError(f"{time.size} sample(s): a spectrum needs at least two")
    steps = np.diff(time)
    step = float(np.median(steps))
    if step <= 0.0 or np.any(steps <= 0.0):
        raise SamplingError("sample times must increase strictly")
    worst = float(np.max(np.abs(steps - step))) / step
    if worst > rtol:
        raise SamplingError(
            f"non-uniform sampling: a step deviates {worst:.3g} (relative) from the median "
            f"{step:.6g} s (allowed {rtol:.1e}); resample first (resample_uniform)"
        )
    return step


def sample_at_rate(time: np.ndarray, values: np.ndarray, rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Read a signal at a coarser output rate, without filtering, as a solver's output does.

    The output times are ``time[0] + k / rate_hz``; a value is the (linearly interpolated) signal
    at that instant, so a spike between two output times is simply missed (and its energy aliases).

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    values : ndarray
        Samples [any unit].
    rate_hz : float
        Output rate [Hz], e.g. the paper's 250 steps per second (Sec. 4.2).

    Returns
    -------
    (ndarray, ndarray)
        Output times [s] and values [same unit].
    """
    if rate_hz <= 0.0:
        raise SamplingError(f"output rate {rate_hz} Hz must be positive")
    return resample_signal(time, values, step=1.0 / rate_hz)


# ---------------------------------------------------------------- channel frequency class filters

#: SAE J211-1 / ISO 6487 channel frequency classes [Hz] and their -3 dB frequency F_N [Hz] (J211-1 Table 1)
CFC_CLASSES: dict[int, float] = {60: 100.0, 180: 300.0, 600: 1000.0, 1000: 1650.0}
#: J211-1 Appendix C: the one-pass 2-pole Butterworth is designed at 2.0775 x CFC, so that the
#: forward-backward (4-pole, phaseless) cascade is 3 dB down at 1.6667 x CFC
CFC_DESIGN_FACTOR = 2.0775


@dataclass(frozen=True)
class LowPassFilter:
    """A named low-pass filter of a reading: ``CFC60``, ``CFC180``, ``CFC600``, ``CFC1000`` or ``none``."""

    name: str

    @property
    def cfc(self) -> int | None:
        """The channel frequency class [Hz], None for ``none``."""
        return None if self.name == "none" else int(self.name[3:])

    @property
    def corner_hz(self) -> float | None:
        """-3 dB frequency of the phaseless cascade [Hz] (J211-1 F_N), None for ``none``."""
        return None if self.cfc is None else CFC_CLASSES[self.cfc]

    @property
    def label(self) -> str:
        """E.g. "CFC 60 (SAE J211 / ISO 6487, -3 dB at 100 Hz)"."""
        if self.cfc is None:
            return "no filter"
        return f"CFC {self.cfc} (SAE J211 / ISO 6487, -3 dB at {self.corner_hz:g} Hz)"

    @property
    def short(self) -> str:
        """E.g. "CFC 60"."""
        return "raw" if self.cfc is None else f"CFC {self.cfc}"


#: The filter of the quoted peaks unless a report says otherwise: SAE J211-1 names CFC 60 for vehicle
#: structural accelerations compared as a whole vehicle, and its 100 Hz corner lies closest to what
#: the paper's 250 Hz output (125 Hz Nyquist) can show.
DEFAULT_FILTER = "CFC60"


def low_pass_filter(name: str) -> LowPassFilter:
    """The filter called ``name`` (case and spaces ignored: "cfc 180" = "CFC180").

    Raises
    ------
    SamplingError
        An unknown name (the message lists the valid ones).
    """
    key = str(name).replace(" ", "").upper()
    if key == "NONE":
        return LowPassFilter("none")
    if key.startswith("CFC") and key[3:].isdigit() and int(key[3:]) in CFC_CLASSES:
        return LowPassFilter(f"CFC{int(key[3:])}")
    valid = ", ".join(["none", *(f"CFC{c}" for c in CFC_CLASSES)])
    raise SamplingError(f"unknown filter {name!r}; choose one of {valid}")


def cfc_coefficients(cfc: float, sample_rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """One pass of the SAE J211-1 (Appendix C) digital channel filter: ``(b, a)`` of a 2-pole Butterworth.

    ``wd = 2 pi CFC 2.0775``, ``wa = tan(wd T / 2)`` (pre-warped), and with ``D = 1 + sqrt(2) wa + wa^2``:
    ``a0 = wa^2 / D``, ``a1 = 2 a0``, ``a2 = a0``, ``b1 = -2 (wa^2 - 1) / D``, ``b2 = (-1 + sqrt(2) wa - wa^2) / D``
    for ``Y[t] = a0 X[t] + a1 X[t-1] + a2 X[t-2] + b1 Y[t-1] + b2 Y[t-2]``. Returned in scipy's
    convention: ``b = (a0, a1, a2)``, ``a = (1, -b1, -b2)``.

    Parameters
    ----------
    cfc : float
        Channel frequency class [Hz] (60, 180, 600, 1000).
    sample_rate_hz : float
        Sampling rate [Hz]; the design frequency 2.0775 CFC must lie below the Nyquist frequency.

    Raises
    ------
    SamplingError
        The sampling is too coarse for the class.
    """
    design_hz = CFC_DESIGN_FACTOR * cfc
    if not 0.0 < design_hz < 0.5 * sample_rate_hz:
        raise SamplingError(
            f"CFC {cfc:g} needs a sampling rate above {2 * design_hz:.0f} Hz "
            f"(2 x 2.0775 x CFC), not {sample_rate_hz:.6g} Hz"
        )
    wa = math.tan(math.pi * design_hz / sample_rate_hz)  # = tan(wd T / 2)
    d = 1.0 + math.sqrt(2.0) * wa + wa**2
    a0 = wa**2 / d
    b1 = -2.0 * (wa**2 - 1.0) / d
    b2 = (-1.0 + math.sqrt(2.0) * wa - wa**2) / d
    return np.array([a0, 2.0 * a0, a0]), np.array([1.0, -b1, -b2])


def cfc_filter(values: np.ndarray, sample_rate_hz: float, cfc: float) -> np.ndarray:
    """Filter a uniformly sampled signal with the phaseless SAE J211-1 / ISO 6487 channel filter.

    The 2-pole J211 filter (:func:`cfc_coefficients`) runs forward and then backward
    (``scipy.signal.filtfilt``): a 4-pole Butterworth response without phase shift, 3 dB down at
    1.6667 x CFC (100, 300, 1000, 1650 Hz for CFC 60, 180, 600, 1000). The record is extended at
    both ends by its odd reflection over one period of the design frequency x 10, which keeps the
    start-up transient out of the record.

    Parameters
    ----------
    values : ndarray
        Uniformly sampled signal [any unit].
    sample_rate_hz : float
        Sampling rate [Hz].
    cfc : float
        Channel frequency class [Hz].

    Returns
    -------
    ndarray
        The filtered signal [same unit], same length.
    """
    values = np.asarray(values, dtype=float)
    b, a = cfc_coefficients(cfc, sample_rate_hz)
    pad = int(min(values.size - 1, max(9, round(10 * sample_rate_hz / (CFC_DESIGN_FACTOR * cfc)))))
    if values.size < 4:
        return values.copy()
    return sps.filtfilt(b, a, values, padtype="odd", padlen=pad)


def cfc_gain(frequency_hz: np.ndarray, cfc: float, sample_rate_hz: float) -> np.ndarray:
    """Magnitude response of :func:`cfc_filter` at ``frequency_hz`` [-]: ``1 / (1 + (tan(pi f T) / wa)^4)``.

    The squared magnitude of one pass of the pre-warped 2-pole digital Butterworth, since the
    forward-backward cascade multiplies the magnitudes.
    """
    wa = math.tan(math.pi * CFC_DESIGN_FACTOR * cfc / sample_rate_hz)
    ratio = np.tan(np.pi * np.asarray(frequency_hz, dtype=float) / sample_rate_hz) / wa
    return 1.0 / (1.0 + ratio**4)


def apply_filter(values: np.ndarray, sample_rate_hz: float, flt: LowPassFilter) -> np.ndarray:
    """``values`` read through ``flt`` (unchanged copy for ``none``)."""
    return np.array(values, dtype=float) if flt.cfc is None else cfc_filter(values, sample_rate_hz, flt.cfc)


# ---------------------------------------------------------------- results


@dataclass(frozen=True)
class SpectralPeak:
    """One peak of a spectrum."""

    frequency_hz: float  #: [Hz]
    value: float  #: [unit of the spectrum]


@dataclass(frozen=True)
class EnergyBand:
    """The frequency band that holds a share of a spectrum's energy."""

    low_hz: float  #: [Hz]
    high_hz: float  #: [Hz]
    share: float  #: [-] requested share of the energy (the band holds at least this)
    method: str  #: "narrowest" (shortest band) or "central" (equal tails)


@dataclass(frozen=True)
class Spectrum:
    """Single-sided amplitude spectrum of a uniformly sampled signal."""

    frequency_hz: np.ndarray  #: [Hz] 0 ... Nyquist
    amplitude: np.ndarray  #: [unit] a sine of amplitude A shows A
    unit: str  #: unit of ``amplitude`` (the signal's unit)
    sample_rate_hz: float  #: [Hz]
    resolution_hz: float  #: [Hz] bin spacing, sample_rate / samples
    samples: int  #: signal length [-]
    window: str  #: scipy window name

    @property
    def nyquist_hz(self) -> float:
        """Half the sampling rate [Hz]."""
        return 0.5 * self.sample_rate_hz


@dataclass(frozen=True)
class PsdResult:
    """One-sided power spectral density (Welch)."""

    frequency_hz: np.ndarray  #: [Hz]
    density: np.ndarray  #: [unit^2/Hz]
    unit: str  #: unit of ``density``, e.g. "m^2/(Hz s^4)"
    sample_rate_hz: float  #: [Hz]
    resolution_hz: float  #: [Hz] sample_rate / segment_samples
    samples: int  #: signal length [-]
    window: str  #: scipy window name
    segment_samples: int  #: Welch segment length [-]
    overlap_samples: int  #: Welch segment overlap [-]


@dataclass(frozen=True)
class PeakEvent:
    """Extreme values of a signal inside one time window (a disc's weld passage or the whole record)."""

    event: str  #: "record", "front disc" or "rear disc"
    start_s: float  #: [s] window start
    end_s: float  #: [s] window end
    max_value: float  #: [unit]
    max_time_s: float  #: [s]
    min_value: float  #: [unit]
    min_time_s: float  #: [s]
    unit: str

    @property
    def peak_abs(self) -> float:
        """Largest magnitude in the window [unit]."""
        return max(abs(self.max_value), abs(self.min_value))

    @property
    def peak_abs_time_s(self) -> float:
        """Time of the largest magnitude [s]."""
        return self.max_time_s if abs(self.max_value) >= abs(self.min_value) else self.min_time_s


# ---------------------------------------------------------------- spectra


def amplitude_spectrum(
    values: np.ndarray, sample_rate_hz: float, *, unit: str = "", window: str = "boxcar", detrend: bool = True
) -> Spectrum:
    """Single-sided amplitude spectrum, scaled so that a sine of amplitude ``A`` shows ``A``.

    Parameters
    ----------
    values : ndarray
        Uniformly sampled signal [unit].
    sample_rate_hz : float
        Sampling rate [Hz].
    unit : str
        Unit of the signal (and of the amplitudes).
    window : str
        scipy window name; the amplitude is divided by the window's coherent gain.
    detrend : bool
        Remove the mean first (the DC bin then holds no offset).

    Returns
    -------
    Spectrum
    """
    values = np.asarray(values, dtype=float)
    n = values.size
    if n < 2:
        raise SamplingError(f"{n} sample(s): a spectrum needs at least two")
    if detrend:
        values = values - np.mean(values)
    weights = sps.get_window(window, n, fftbins=True)
    amplitude = np.abs(np.fft.rfft(values * weights)) / np.sum(weights)
    amplitude[1:] *= 2.0
    if n % 2 == 0:
        amplitude[-1] /= 2.0  # the Nyquist bin has no mirror image
    frequency = np.fft.rfftfreq(n, d=1.0 / sample_rate_hz)
    return Spectrum(frequency, amplitude, unit, float(sample_rate_hz), float(sample_rate_hz) / n, n, window)


def power_spectral_density(
    values: np.ndarray,
    sample_rate_hz: float,
    *,
    unit: str = "",
    window: str = "hann",
    segment_s: float = 0.25,
    overlap: float = 0.5,
) -> PsdResult:
    """One-sided PSD by Welch's method (``scipy.signal.welch``, mean removed per segment).

    Parameters
    ----------
    values : ndarray
        Uniformly sampled signal [u].
    sample_rate_hz : float
        Sampling rate [Hz].
    unit : str
        Unit of the density, e.g. ``"m^2/(Hz s^4)"`` for an acceleration in m/s^2.
    window : str
        scipy window name.
    segment_s : float
        Segment length [s]; cut to the signal length if longer.
    overlap : float
        Overlap of consecutive segments as a fraction of the segment [-], 0 <= overlap < 1.

    Returns
    -------
    PsdResult
        Density in [u^2/Hz].
    """
    values = np.asarray(values, dtype=float)
    if not 0.0 <= overlap < 1.0:
        raise SamplingError(f"overlap {overlap} must be in [0, 1)")
    nperseg = int(min(values.size, max(2, round(segment_s * sample_rate_hz))))
    noverlap = int(min(nperseg - 1, round(overlap * nperseg)))
    frequency, density = sps.welch(
        values,
        fs=sample_rate_hz,
        window=window,
        nperseg=nperseg,
        noverlap=noverlap,
        detrend="constant",
        scaling="density",
        return_onesided=True,
    )
    return PsdResult(
        frequency,
        density,
        unit,
        float(sample_rate_hz),
        float(sample_rate_hz) / nperseg,
        values.size,
        window,
        nperseg,
        noverlap,
    )


def spectral_peak(
    frequency_hz: np.ndarray, values: np.ndarray, *, fmin_hz: float = 0.0, fmax_hz: float = math.inf
) -> SpectralPeak:
    """Largest value of a spectrum in ``[fmin_hz, fmax_hz]`` and its frequency [Hz]."""
    mask = (frequency_hz >= fmin_hz) & (frequency_hz <= fmax_hz)
    if not mask.any():
        return SpectralPeak(math.nan, math.nan)
    i = int(np.argmax(np.where(mask, values, -np.inf)))
    return SpectralPeak(float(frequency_hz[i]), float(values[i]))


def spectral_peaks(
    frequency_hz: np.ndarray, values: np.ndarray, count: int, *, min_separation_hz: float = 10.0
) -> list[SpectralPeak]:
    """The ``count`` highest local maxima at least ``min_separation_hz`` apart, in order of frequency.

    Parameters
    ----------
    frequency_hz : ndarray
        Uniform frequency axis [Hz].
    values : ndarray
        Spectrum [unit].
    count : int
        Number of peaks wanted; fewer are returned if the spectrum has fewer.
    min_separation_hz : float
        Smallest distance between two reported peaks [Hz].

    Returns
    -------
    list of SpectralPeak
        Sorted by increasing frequency (the paper's "first peak", "second peak").
    """
    step = float(frequency_hz[1] - frequency_hz[0]) if frequency_hz.size > 1 else 1.0
    distance = max(1, int(round(min_separation_hz / step)))
    index, _ = sps.find_peaks(values, distance=distance)
    best = sorted(index, key=lambda i: values[i], reverse=True)[:count]
    return [SpectralPeak(float(frequency_hz[i]), float(values[i])) for i in sorted(best)]


def fundamental_frequency(spectrum: Spectrum, rel_height: float = 0.1) -> float:
    """Lowest local maximum of the amplitude spectrum above DC reaching ``rel_height`` of its maximum [Hz].

    For a pulse train (two discs passing the weld) this is the repetition frequency; for a sine its
    frequency. NaN if there is no such peak.
    """
    if spectrum.amplitude.size < 3:
        return math.nan
    amplitude = spectrum.amplitude.copy()
    amplitude[0] = amplitude[1]  # the first bin above DC is a peak only if it rises from its neighbours
    top = float(np.max(amplitude[1:]))
    if top <= 0.0:
        return math.nan
    index, _ = sps.find_peaks(np.concatenate([amplitude, [0.0]]), height=rel_height * top)
    return float(spectrum.frequency_hz[index[0]]) if index.size else math.nan


def energy_band(
    frequency_hz: np.ndarray, power: np.ndarray, share: float = 0.8, method: str = "narrowest"
) -> EnergyBand:
    """The frequency band that holds ``share`` of the energy of a spectrum.

    Parameters
    ----------
    frequency_hz : ndarray
        Uniform frequency axis [Hz].
    power : ndarray
        Energy per bin: a PSD, or the squared amplitude spectrum [any unit].
    share : float
        Share of the total energy the band must hold, 0 < share <= 1 [-].
    method : str
        ``"narrowest"``: the shortest run of bins holding the share (where the energy is "mainly
        distributed"); ``"central"``: cut ``(1 - share) / 2`` of the energy off each end.

    Returns
    -------
    EnergyBand
        Edges at bin centres [Hz]; NaN edges for a spectrum without energy.
    """
    if not 0.0 < share <= 1.0:
        raise SamplingError(f"energy share {share} must be in (0, 1]")
    cumulative = np.cumsum(np.clip(np.asarray(power, dtype=float), 0.0, None))
    total = cumulative[-1] if cumulative.size else 0.0
    if total <= 0.0:
        return EnergyBand(math.nan, math.nan, share, method)
    target = share * total * (1.0 - 1e-12)  # a share of 1 must not fail on rounding
    if method == "central":
        tail = 0.5 * (total - target)
        low = int(np.searchsorted(cumulative, tail, side="right"))
        high = int(np.searchsorted(cumulative, total - tail, side="left"))
    elif method == "narrowest":
        before = np.concatenate([[0.0], cumulative[:-1]])  # energy below each start bin
        ends = np.searchsorted(cumulative, before + target, side="left")
        valid = ends < cumulative.size
        widths = np.where(valid, ends - np.arange(cumulative.size), np.iinfo(np.int64).max)
        ties = np.flatnonzero(widths == widths.min())  # on a smooth peak many starts give the same width:
        held = cumulative[ends[ties]] - before[ties]  # take the one that holds the most energy
        low = int(ties[np.argmax(held)])
        high = int(ends[low])
    else:
        raise SamplingError(f"unknown energy band method {method!r}; use 'narrowest' or 'central'")
    high = min(high, cumulative.size - 1)
    return EnergyBand(float(frequency_hz[low]), float(frequency_hz[high]), share, method)


def energy_share_below(frequency_hz: np.ndarray, power: np.ndarray, fmax_hz: float) -> float:
    """Return the share of a spectrum's energy at frequencies up to ``fmax_hz`` [-] (NaN without energy).

    Parameters
    ----------
    frequency_hz : ndarray
        Frequencies of the spectrum's bins [Hz].
    power : ndarray
        Power of each bin [any unit]; negative values count as zero.
    fmax_hz : float
        Upper frequency [Hz], included.

    Returns
    -------
    float
        The share in [0, 1] [-].

    Examples
    --------
    >>> import numpy as np
    >>> energy_share_below(np.array([0.0, 10.0, 20.0, 30.0]), np.ones(4), 15.0)
    0.5
    """
    power = np.clip(np.asarray(power, dtype=float), 0.0, None)
    total = float(np.sum(power))
    return float(np.sum(power[frequency_hz <= fmax_hz])) / total if total > 0.0 else math.nan


# ---------------------------------------------------------------- peaks


def peak_event(
    time: np.ndarray, values: np.ndarray, start_s: float, end_s: float, *, event: str = "record", unit: str = ""
) -> PeakEvent | None:
    """Maximum and minimum of ``values`` for ``start_s <= time <= end_s`` and their times.

    Returns
    -------
    PeakEvent or None
        None if no sample lies in the window.
    """
    mask = (time >= start_s) & (time <= end_s)
    if not mask.any():
        return None
    t, v = time[mask], values[mask]
    i, j = int(np.argmax(v)), int(np.argmin(v))
    return PeakEvent(event, float(start_s), float(end_s), float(v[i]), float(t[i]), float(v[j]), float(t[j]), unit)


def disc_event_windows(
    end_s: float, front_start_s: float | None, rear_start_s: float | None, margin_s: float = 0.005
) -> dict[str, tuple[float, float]]:
    """Time windows that attribute the response to the disc that caused it.

    The front-disc window runs from ``margin_s`` before the front disc reaches the weld to
    ``margin_s`` before the rear disc does (it holds the front pulse and its ringing); the
    rear-disc window from there to the end of the record.

    Parameters
    ----------
    end_s : float
        End of the record [s].
    front_start_s, rear_start_s : float or None
        When each disc first touches the weld [s]; None if it never does.
    margin_s : float
        Lead before each contact [s].

    Returns
    -------
    dict
        ``{"front disc": (start, end), "rear disc": (start, end)}`` [s], only the discs that touch.
    """
    windows: dict[str, tuple[float, float]] = {}
    rear = None if rear_start_s is None else max(0.0, rear_start_s - margin_s)
    if front_start_s is not None:
        front = max(0.0, front_start_s - margin_s)
        windows["front disc"] = (front, end_s if rear is None else rear)
    if rear is not None:
        windows["rear disc"] = (rear, end_s)
    return windows


# ---------------------------------------------------------------- contact loss


@dataclass(frozen=True)
class LiftOff:
    """When a contact force is zero: the intervals [s] of a record in which it carries nothing."""

    intervals: tuple[tuple[float, float], ...]  #: [s] (start, end) of each lift-off

    @property
    def first_s(self) -> float | None:
        """[s] start of the first lift-off; None if the contact never opened."""
        return self.intervals[0][0] if self.intervals else None

    @property
    def longest_s(self) -> float | None:
        """[s] duration of the longest lift-off; None if the contact never opened."""
        return max(end - start for start, end in self.intervals) if self.intervals else None


def lift_off(time: np.ndarray, force: np.ndarray, threshold_n: float = 0.0) -> LiftOff:
    """Find the intervals in which a normal force is at most ``threshold_n`` (the tip has left the wall).

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing.
    force : ndarray
        Normal force of one contact [N] (zero when the tip touches nothing).
    threshold_n : float
        Largest force counted as "no contact" [N].

    Returns
    -------
    LiftOff
        An interval starts at the first sample without force and ends at the next sample with
        force (or at the end of the record); step resolution.

    Examples
    --------
    >>> import numpy as np
    >>> lift_off(np.arange(6.0), np.array([1.0, 0.0, 0.0, 2.0, 2.0, 0.0])).intervals
    ((1.0, 3.0), (5.0, 5.0))
    """
    time, force = np.asarray(time, dtype=float), np.asarray(force, dtype=float)
    off = force <= threshold_n
    if not off.any():
        return LiftOff(())
    edges = np.diff(off.astype(np.int8))
    starts = list(np.flatnonzero(edges == 1) + 1)
    ends = list(np.flatnonzero(edges == -1) + 1)
    if off[0]:
        starts.insert(0, 0)
    if off[-1]:
        ends.append(time.size - 1)
    return LiftOff(tuple((float(time[a]), float(time[b])) for a, b in zip(starts, ends)))
