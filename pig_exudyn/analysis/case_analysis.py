"""Shared pieces of the report: the reported quantities and the dataclasses of a case's analysis.

:mod:`pig_exudyn.report.study_report`, :mod:`pig_exudyn.analysis.claims` and :mod:`pig_exudyn.analysis.comparison` all use
these; this module imports none of them, so the dependencies point one way.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from pig_exudyn.analysis.signals import (DEG_PER_RAD, STANDARD_GRAVITY, EnergyBand, PeakEvent, PsdResult, SamplingError, SpectralPeak,
                      Spectrum, require_uniform, resample_uniform)
from pig_exudyn.results.timeseries import TimeSeries


# ---------------------------------------------------------------- quantities


@dataclass(frozen=True)
class Quantity:
    """A reported signal: its column, the unit the paper quotes it in, and its PSD unit."""

    key: str
    column: str             #: time series column (SI)
    title: str
    unit: str               #: unit of time histories, peaks and amplitude spectra
    scale: float            #: SI value * scale = value in ``unit``
    psd_unit: str           #: unit of the PSD
    psd_scale: float        #: SI value * psd_scale = the signal whose PSD is taken
    summary_key: str        #: the summary's whole-record peak of this quantity
    note: str = ""


_PSD_ACC, _PSD_PITCH = "m²/(Hz·s⁴)", "deg²/(Hz·s⁴)"
QUANTITIES: tuple[Quantity, ...] = (
    Quantity("axial_com", "axial_acc_com_m_s2", "Axial acceleration, centre of mass", "g", 1 / STANDARD_GRAVITY,
             _PSD_ACC, 1.0, "peak_axial_acc_com_g"),
    Quantity("vertical_com", "vertical_acc_com_m_s2", "Vertical acceleration, centre of mass", "g",
             1 / STANDARD_GRAVITY, _PSD_ACC, 1.0, "peak_vertical_acc_com_g"),
    Quantity("pitch_com", "pitch_acc_com_rad_s2", "Pitch acceleration, centre of mass", "deg/s²", DEG_PER_RAD,
             _PSD_PITCH, DEG_PER_RAD, "peak_pitch_acc_com_deg_s2"),
    Quantity("axial_front", "axial_acc_front_m_s2", "Axial acceleration, front mark point", "g",
             1 / STANDARD_GRAVITY, _PSD_ACC, 1.0, "peak_axial_acc_front_g"),
    Quantity("vertical_front", "vertical_acc_front_m_s2", "Vertical acceleration, front mark point", "g",
             1 / STANDARD_GRAVITY, _PSD_ACC, 1.0, "peak_vertical_acc_front_g"),
    Quantity("pitch_front", "pitch_acc_com_rad_s2", "Pitch acceleration, front mark point", "deg/s²", DEG_PER_RAD,
             _PSD_PITCH, DEG_PER_RAD, "peak_pitch_acc_com_deg_s2",
             note="a rigid body turns as a whole: equal to the centre-of-mass pitch acceleration (paper Sec. 5.2 (2))"),
)
QUANTITY_BY_KEY = {q.key: q for q in QUANTITIES}


def com_position(offset_m: float, atol: float = 1e-9) -> str:
    """'front', 'middle' or 'rear' for a centre-of-mass offset [m] (positive = ahead of the centre)."""
    return "front" if offset_m > atol else "rear" if offset_m < -atol else "middle"


# ---------------------------------------------------------------- analysis of one case


@dataclass(frozen=True)
class SignalAnalysis:
    """Peaks and spectra of one quantity of one case at one sampling."""

    quantity: Quantity
    sampling: str                  #: "step resolution" or "paper output rate"
    time_s: np.ndarray             #: [s]
    values: np.ndarray             #: [quantity.unit]
    events: dict[str, PeakEvent]   #: "record", "front disc", "rear disc"
    spectrum: Spectrum             #: [quantity.unit]
    fundamental_hz: float          #: [Hz]
    amplitude_peak: SpectralPeak   #: [Hz], [quantity.unit]
    amplitude_band: EnergyBand     #: of the squared amplitude spectrum
    psd: PsdResult                 #: [quantity.psd_unit]
    psd_peak: SpectralPeak
    psd_band: EnergyBand
    shares: dict[str, float]       #: "amplitude/200" -> share of energy at <= 200 Hz [-]


@dataclass(frozen=True)
class CaseAnalysis:
    """A case's summary entry, its series and the analysis of every quantity at both samplings."""

    entry: dict
    series: TimeSeries
    windows: dict[str, tuple[float, float]]   #: [s] disc event windows
    step: dict[str, SignalAnalysis]           #: quantity key -> at step resolution
    paper_rate: dict[str, SignalAnalysis]     #: quantity key -> at the paper's output rate
    notes: tuple[str, ...] = ()

    @property
    def name(self) -> str:
        return self.entry["name"]


def uniform_series(series: TimeSeries) -> tuple[TimeSeries, str]:
    """The series itself if uniformly sampled, else resampled onto its median step, with a note saying so."""
    try:
        require_uniform(series.time)
        return series, ""
    except SamplingError as exc:
        time = series.time
        columns = {name: resample_uniform(time, values)[1] for name, values in series.columns.items()}
        return TimeSeries(columns), f"time series resampled linearly before any FFT/PSD ({exc})"


def values_known(records: Sequence[Mapping], metric: str) -> bool:
    return all(isinstance(r.get(metric), (int, float)) and math.isfinite(r[metric]) for r in records)
