"""The paper's numbers (package data ``reference/paper_values.yaml``) beside a case's analysis.

Each :class:`PaperValue` names the section and figure it comes from; :func:`compare_with_paper`
sets every value matching a case (by ``drive.velocity`` and ``body.com_offset``) beside ours at
step resolution and at the paper's output rate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources

from pig_exudyn.analysis.case_analysis import CaseAnalysis, ReportOptions, SignalAnalysis, com_position, summary_peak
from pig_exudyn.analysis.sampling_phase import PhaseBand
from pig_exudyn.analysis.spectra import SpectralPeak, spectral_peaks
from pig_exudyn.config._yaml import parse_yaml
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.summary import CaseSummary

PAPER_VALUES = "reference/paper_values.yaml"  #: package data file of the paper's numbers
#: [s] the paper's record: 1 s simulated (Sec. 4.2), so no spectrum of it resolves finer than 1 Hz
PAPER_RECORD_S = 1.0
PEAK_MEASURES = ("peak_abs", "max", "min")  #: the measures of a magnitude read in an event's window


@dataclass(frozen=True)
class PaperValue:
    """One number (or band) the paper quotes for one of its cases."""

    id: str
    velocity: float  #: [m/s]
    com: str  #: "front", "middle" or "rear"
    quantity: str  #: a key of :data:`pig_exudyn.analysis.case_analysis.QUANTITY_BY_KEY`
    measure: str
    unit: str
    where: str  #: section and figure
    text: str  #: the paper's words
    value: float | None = None
    frequency_hz: float | None = None
    low_hz: float | None = None
    high_hz: float | None = None
    event: str = "record"
    rank: int = 1
    of: int = 1
    note: str = ""


def load_paper_values() -> list[PaperValue]:
    """Load the paper's numbers shipped as package data (``reference/paper_values.yaml``).

    Returns
    -------
    list of PaperValue
        In file order.
    """
    text = resources.files("pig_exudyn").joinpath(PAPER_VALUES).read_text(encoding="utf-8")
    numeric = ("velocity", "value", "frequency_hz", "low_hz", "high_hz")
    return [
        PaperValue(**{k: float(v) if k in numeric else v for k, v in entry.items()})
        for entry in parse_yaml(text, PAPER_VALUES)["values"]
    ]


def paper_values_for(entry: CaseSummary, values: Sequence[PaperValue]) -> list[PaperValue]:
    """The paper values whose case matches ``entry`` (by drive.velocity and body.com_offset)."""
    velocity, offset = entry.parameter("drive.velocity"), entry.parameter("body.com_offset")
    if velocity is None or offset is None:
        return []
    position = com_position(offset)
    return [v for v in values if math.isclose(v.velocity, velocity, rel_tol=1e-3) and v.com == position]


@dataclass(frozen=True)
class PaperComparison:
    """One paper number beside ours at step resolution and at the paper's output rate."""

    value: PaperValue
    what: str
    unit: str
    paper: float
    step: float
    paper_rate: float
    filtered: float = math.nan  #: ours through the report's low-pass filter (CaseAnalysis.filter)
    #: a peak's 250 Hz reading over every phase of the output clock (None for a spectral number)
    band: PhaseBand | None = None
    #: [Hz] a frequency's spectral resolution: the coarser of ours and the paper's 1 s record (NaN otherwise)
    resolution_hz: float = math.nan

    @property
    def is_frequency(self) -> bool:
        """True for a frequency [Hz] (a spectral peak's, a band edge, a fundamental), judged at its resolution."""
        return self.unit == "Hz"

    @property
    def key(self) -> str:
        """``<paper value id>|<what>``: one number of one paper value (a spectral peak has two)."""
        return f"{self.value.id}|{self.what}"

    def reading(self, name: str) -> float:
        """Return ours at ``step`` resolution, at the ``paper_rate`` or ``filtered``.

        Parameters
        ----------
        name : str
            ``"step"``, ``"paper_rate"`` or ``"filtered"``.

        Returns
        -------
        float
            Our value in that reading [unit of the row].
        """
        return {"step": self.step, "paper_rate": self.paper_rate, "filtered": self.filtered}[name]

    @staticmethod
    def relative(ours: float, paper: float) -> float:
        """Return the relative difference (ours - paper) / abs(paper) [-]; NaN if unknown.

        Parameters
        ----------
        ours : float
            Our value [unit of the row].
        paper : float
            The paper's value [unit of the row].

        Returns
        -------
        float
            The relative difference [-].
        """
        return (ours - paper) / abs(paper) if paper and math.isfinite(ours) else math.nan


def _spectral_measure(pv: PaperValue, sa: SignalAnalysis, options: ReportOptions) -> tuple[float, float]:
    """(frequency [Hz], value) of the spectral peak a paper value refers to."""
    kind = "amplitude" if pv.measure.startswith("amplitude") else "psd"
    freq, vals = (
        (sa.spectrum.frequency_hz, sa.spectrum.amplitude)
        if kind == "amplitude"
        else (sa.psd.frequency_hz, sa.psd.density)
    )
    if pv.measure.endswith("_peaks"):
        found = spectral_peaks(freq, vals, pv.of, min_separation_hz=options.peak_separation_hz)
        peak = found[pv.rank - 1] if len(found) >= pv.rank else SpectralPeak(math.nan, math.nan)
    else:
        peak = sa.amplitude_peak if kind == "amplitude" else sa.psd_peak
    return peak.frequency_hz, peak.value


def measured_values(pv: PaperValue, sa: SignalAnalysis, options: ReportOptions) -> list[tuple[str, str, float, float]]:
    """(what, unit, paper value, our value) rows for one paper value and one signal analysis."""
    m = pv.measure
    if m in PEAK_MEASURES:
        event = sa.events.get(pv.event)
        ours = (
            math.nan
            if event is None
            else {"peak_abs": event.peak_abs, "max": event.max_value, "min": event.min_value}[m]
        )
        label = {"peak_abs": "peak |x|", "max": "maximum", "min": "minimum"}[m]
        return [(f"{label}, {pv.event}", pv.unit, pv.value, ours)]
    if m == "fundamental":
        return [("fundamental frequency", "Hz", pv.frequency_hz, sa.fundamental_hz)]
    if m in ("amplitude_peak", "psd_peak", "amplitude_peaks", "psd_peaks"):
        f, v = _spectral_measure(pv, sa, options)
        kind = "amplitude" if m.startswith("amplitude") else "PSD"
        rank = f" #{pv.rank} of {pv.of}" if m.endswith("_peaks") else ""
        return [
            (f"{kind} peak{rank}: frequency", "Hz", pv.frequency_hz, f),
            (f"{kind} peak{rank}: value", pv.unit, pv.value, v),
        ]
    if m in ("amplitude_band", "psd_band"):
        band = sa.amplitude_band if m == "amplitude_band" else sa.psd_band
        kind = "amplitude" if m == "amplitude_band" else "PSD"
        return [
            (f"{kind} band: low edge", "Hz", pv.low_hz, band.low_hz),
            (f"{kind} band: high edge", "Hz", pv.high_hz, band.high_hz),
        ]
    raise ConfigError(f"unknown measure {m!r} in paper value {pv.id}", source=PAPER_VALUES)


def compare_with_paper(
    case: CaseAnalysis, values: Sequence[PaperValue], options: ReportOptions
) -> list[PaperComparison]:
    """Set every paper value matching this case beside our value at both samplings.

    Parameters
    ----------
    case : CaseAnalysis
        The analysed case.
    values : sequence of PaperValue
        The paper's numbers.
    options : ReportOptions
        The report options.

    Returns
    -------
    list of PaperComparison
        One row per matching paper value and measured item.
    """
    rows = []
    for pv in paper_values_for(case.entry, values):
        band = case.phase_band(pv.quantity, pv.event, pv.measure) if pv.measure in PEAK_MEASURES else None
        resolution = max(spectral_resolution(pv, case.step[pv.quantity]), 1.0 / PAPER_RECORD_S)
        step = measured_values(pv, case.step[pv.quantity], options)
        coarse = measured_values(pv, case.paper_rate[pv.quantity], options)
        smooth = case.filtered.get(pv.quantity)
        filtered = measured_values(pv, smooth, options) if smooth is not None else [(0, 0, 0, math.nan)] * len(step)
        for (what, unit, paper, ours), (_, _, _, ours_coarse), (_, _, _, ours_filtered) in zip(step, coarse, filtered):
            if pv.measure == "peak_abs" and pv.event == "record":  # the summary's number, not a re-read one
                ours = summary_peak(case, pv.quantity, ours)
            frequency = unit == "Hz"
            rows.append(
                PaperComparison(
                    pv,
                    what,
                    unit,
                    paper,
                    ours,
                    ours_coarse,
                    ours_filtered,
                    None if frequency else band,
                    resolution if frequency else math.nan,
                )
            )
    return rows


def spectral_resolution(pv: PaperValue, sa: SignalAnalysis) -> float:
    """Our spectral resolution [Hz] for a paper value: the PSD's for a PSD number, else the amplitude spectrum's.

    Parameters
    ----------
    pv : PaperValue
        The paper's number.
    sa : SignalAnalysis
        Our reading of its quantity.

    Returns
    -------
    float
        The frequency step of the spectrum that number is read from [Hz].
    """
    return float(sa.psd.resolution_hz if pv.measure.startswith("psd") else sa.spectrum.resolution_hz)
