"""Spectra of sampled results: amplitude spectrum, PSD, spectral peaks, energy bands.

Pure functions on numpy arrays; results are frozen dataclasses whose fields carry their units.
Conventions (the paper's, Sec. 5):

* accelerations are quoted in g, pitch accelerations in deg/s^2 (the constants and conversions:
  :mod:`pig_exudyn.analysis.metrics`);
* the amplitude spectrum is single-sided and scaled so that a sine of amplitude ``A`` shows ``A``;
* the power spectral density is Welch's one-sided density of the signal in m/s^2 (or deg/s^2),
  so its unit is m^2/(Hz s^4) (or deg^2/(Hz s^4));
* an FFT or PSD is only ever taken of uniformly sampled data
  (:func:`pig_exudyn.analysis.filters.require_uniform` refuses the rest).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.analysis.filters import SamplingError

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
    from scipy import signal as sps  # imported on use: scipy.signal takes seconds to import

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
    from scipy import signal as sps  # imported on use (see amplitude_spectrum)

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
    from scipy import signal as sps  # imported on use (see amplitude_spectrum)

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
    from scipy import signal as sps  # imported on use (see amplitude_spectrum)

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
