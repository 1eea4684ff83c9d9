"""The report of a study: load a result folder, analyse, compare with the paper, plot, render.

``write_report(result_dir)`` reads ``summary.json``, ``study.yaml`` and every case's
``config.json`` and ``timeseries.csv`` (nothing is re-simulated and Exudyn is not imported) and
writes ``report.md``, ``report.html`` and ``report_figures/*.png`` into the result folder.

Every peak is read at step resolution and, beside it, at the paper's output rate (250 Hz by
default: 1 s with 250 calculation steps, Sec. 4.2), sampled without filtering as a solver's output
does; spectra state their sampling rate and resolution. The paper's numbers are package data
(``reference/paper_values.yaml``) with the section and figure they come from.

The paper's claim checklist is :mod:`pig_exudyn.analysis.claims`, the comparison of settings
(``compare:``) :mod:`pig_exudyn.analysis.comparison`; the quantities and the analysis dataclasses they
share with this module are in :mod:`pig_exudyn.analysis.case_analysis`.
"""
from __future__ import annotations

import dataclasses
import json
import logging
import math
from dataclasses import dataclass, field
from datetime import datetime, timezone
from importlib import resources
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from pig_exudyn.report import plots
from pig_exudyn.analysis.claims import ClaimResult, ClaimThresholds, claim_record, evaluate_claims
from pig_exudyn.analysis.comparison import COMPARE_PEAKS, COMPARE_QUANTITIES, Comparison, compare_cases
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.files import write_text_atomic
from pig_exudyn.analysis.case_analysis import QUANTITIES, CaseAnalysis, Quantity, SignalAnalysis, com_position, uniform_series
from pig_exudyn.analysis.signals import (EnergyBand, SpectralPeak, amplitude_spectrum, disc_event_windows, energy_band, energy_share_below,
                      fundamental_frequency, peak_event, power_spectral_density, require_uniform, sample_at_rate,
                      spectral_peak, spectral_peaks)
from pig_exudyn.results.timeseries import TimeSeries

log = logging.getLogger("pig_exudyn")

FIGURE_DIR = "report_figures"
FORCE_COLUMNS = {"drive force": "drive_force_n", "normal force, front disc": "normal_force_front_disc_n",
                 "normal force, rear disc": "normal_force_rear_disc_n"}


# ---------------------------------------------------------------- options


@dataclass(frozen=True)
class ReportOptions:
    """Analysis and figure settings of a report (all stated in the report)."""

    paper_output_rate_hz: float = 250.0  #: [Hz] the paper's 250 steps in 1 s (Sec. 4.2)
    spectrum_window: str = "boxcar"      #: amplitude spectrum window (coherent gain corrected)
    psd_window: str = "hann"             #: Welch window
    psd_segment_s: float = 0.25          #: [s] Welch segment length (cut to the record length)
    psd_overlap: float = 0.5             #: [-] Welch segment overlap
    energy_share: float = 0.8            #: [-] share of the energy the reported band holds
    band_method: str = "narrowest"       #: "narrowest" or "central" (see signals.energy_band)
    fundamental_rel_height: float = 0.1  #: [-] lowest peak reaching this share of the maximum amplitude
    peak_separation_hz: float = 10.0     #: [Hz] least distance of the paper's "first" and "second" peaks
    event_margin_s: float = 0.005        #: [s] a disc's event window opens this long before its weld contact
    plot_fmax_hz: float = 300.0          #: [Hz] frequency axis of the figures
    dpi: int = 100
    claims: ClaimThresholds = field(default_factory=ClaimThresholds)
    compare_keys: tuple[str, ...] | None = None  #: None: the study's ``compare:`` list
    compare_reference: str | None = None         #: None: the case with the finest solver step
    compare_tolerance: float = 0.02              #: [-] "within 2 % of the reference on the peaks"


def report_options(options: ReportOptions | Mapping[str, Any] | None) -> ReportOptions:
    """Options from a :class:`ReportOptions`, a mapping of its field names, or None (defaults).

    Raises
    ------
    ConfigError
        An unknown option name (the message lists the valid ones).
    """
    if options is None or isinstance(options, ReportOptions):
        return options or ReportOptions()
    values = dict(options)
    names = {f.name for f in dataclasses.fields(ReportOptions)}
    unknown = sorted(set(values) - names)
    if unknown:
        raise ConfigError(f"unknown report option; allowed: {', '.join(sorted(names))}", key=unknown[0])
    if isinstance(values.get("claims"), Mapping):
        values["claims"] = ClaimThresholds(**values["claims"])
    if values.get("compare_keys") is not None:
        values["compare_keys"] = tuple(values["compare_keys"])
    return ReportOptions(**values)


# ---------------------------------------------------------------- loading


@dataclass(frozen=True)
class StudyResult:
    """The files of a result folder (see :mod:`pig_exudyn.workflows.study`)."""

    folder: Path
    summary: dict
    study: dict                      #: the copied study YAML ({} if absent)
    configs: dict[str, dict]         #: case name -> config.json (dotted key -> {value, source})

    def series(self, name: str) -> TimeSeries:
        """The time series of case ``name`` (SI)."""
        return TimeSeries.from_csv(self.folder / name / "timeseries.csv")

    def has_series(self, name: str) -> bool:
        return (self.folder / name / "timeseries.csv").is_file()


def load_result(result_dir: Path) -> StudyResult:
    """Read a result folder (not the time series: those on demand).

    Raises
    ------
    ConfigError
        No ``summary.json`` in ``result_dir``.
    """
    folder = Path(result_dir)
    path = folder / "summary.json"
    if not path.is_file():
        raise ConfigError("no summary.json: not a result folder of pig-exudyn run", source=str(folder))
    summary = json.loads(path.read_text())
    study_path = folder / "study.yaml"
    study = (yaml.safe_load(study_path.read_text()) or {}) if study_path.is_file() else {}
    configs = {}
    for case in summary.get("cases", []):
        config_path = folder / case["name"] / "config.json"
        configs[case["name"]] = json.loads(config_path.read_text()) if config_path.is_file() else {}
    return StudyResult(folder, summary, study, configs)


# ---------------------------------------------------------------- the paper's numbers


@dataclass(frozen=True)
class PaperValue:
    """One number (or band) the paper quotes for one of its cases."""

    id: str
    velocity: float          #: [m/s]
    com: str                 #: "front", "middle" or "rear"
    quantity: str            #: a key of :data:`pig_exudyn.analysis.case_analysis.QUANTITY_BY_KEY`
    measure: str
    unit: str
    where: str               #: section and figure
    text: str                #: the paper's words
    value: float | None = None
    frequency_hz: float | None = None
    low_hz: float | None = None
    high_hz: float | None = None
    event: str = "record"
    rank: int = 1
    of: int = 1
    note: str = ""


def load_paper_values() -> list[PaperValue]:
    """The paper's numbers shipped as package data (``reference/paper_values.yaml``)."""
    text = resources.files("pig_exudyn").joinpath("reference/paper_values.yaml").read_text(encoding="utf-8")
    numeric = ("velocity", "value", "frequency_hz", "low_hz", "high_hz")
    # PyYAML reads 7.01e4 (no exponent sign) as a string: convert the numbers deliberately
    return [PaperValue(**{k: float(v) if k in numeric else v for k, v in entry.items()})
            for entry in yaml.safe_load(text)["values"]]


def paper_values_for(entry: Mapping[str, Any], values: Sequence[PaperValue]) -> list[PaperValue]:
    """The paper values whose case matches ``entry`` (by drive.velocity and body.com_offset)."""
    params = entry.get("parameters", {})
    velocity, offset = params.get("drive.velocity"), params.get("body.com_offset")
    if velocity is None or offset is None:
        return []
    position = com_position(offset)
    return [v for v in values if math.isclose(v.velocity, velocity, rel_tol=1e-3) and v.com == position]


# ---------------------------------------------------------------- analysis of one case


def analyse_signal(time: np.ndarray, si_values: np.ndarray, quantity: Quantity, windows: Mapping[str, tuple],
                   options: ReportOptions, sampling: str) -> SignalAnalysis:
    """Peaks per event, amplitude spectrum and PSD of one uniformly sampled signal (SI input)."""
    rate = 1.0 / require_uniform(time)
    values = si_values * quantity.scale
    events = {"record": peak_event(time, values, time[0], time[-1], unit=quantity.unit)}
    for name, (start, end) in windows.items():
        event = peak_event(time, values, start, end, event=name, unit=quantity.unit)
        if event is not None:
            events[name] = event
    spectrum = amplitude_spectrum(values, rate, unit=quantity.unit, window=options.spectrum_window)
    psd = power_spectral_density(si_values * quantity.psd_scale, rate, unit=quantity.psd_unit,
                                 window=options.psd_window, segment_s=options.psd_segment_s,
                                 overlap=options.psd_overlap)
    power = spectrum.amplitude**2
    th = options.claims
    shares = {f"amplitude/{th.amplitude_fmax_hz:g}": energy_share_below(spectrum.frequency_hz, power, th.amplitude_fmax_hz),
              f"psd/{th.psd_fmax_hz:g}": energy_share_below(psd.frequency_hz, psd.density, th.psd_fmax_hz)}
    return SignalAnalysis(
        quantity, sampling, time, values, events, spectrum,
        fundamental_frequency(spectrum, options.fundamental_rel_height),
        spectral_peak(spectrum.frequency_hz, spectrum.amplitude),
        energy_band(spectrum.frequency_hz, power, options.energy_share, options.band_method),
        psd, spectral_peak(psd.frequency_hz, psd.density),
        energy_band(psd.frequency_hz, psd.density, options.energy_share, options.band_method), shares)


def event_windows(entry: Mapping[str, Any], end_s: float, margin_s: float) -> dict[str, tuple[float, float]]:
    """Disc event windows from the summary's weld contact times and predicted weld windows [s]."""
    starts = []
    for disc in ("front", "rear"):
        hit = entry.get(f"{disc}_disc_weld_time_s")
        window = entry.get(f"predicted_{disc}_weld_window_s") or [hit, hit]
        starts.append(None if hit is None else min(hit, window[0] if window[0] is not None else hit))
    return disc_event_windows(end_s, starts[0], starts[1], margin_s)


def analyse_case(entry: dict, series: TimeSeries, options: ReportOptions) -> CaseAnalysis:
    """Analyse every quantity of one case at step resolution and at the paper's output rate."""
    series, note = uniform_series(series)
    time = series.time
    windows = event_windows(entry, float(time[-1]), options.event_margin_s)
    step, coarse = {}, {}
    for q in QUANTITIES:
        step[q.key] = analyse_signal(time, series[q.column], q, windows, options, "step resolution")
        t_out, v_out = sample_at_rate(time, series[q.column], options.paper_output_rate_hz)
        coarse[q.key] = analyse_signal(t_out, v_out, q, windows, options, "paper output rate")
    return CaseAnalysis(entry, series, windows, step, coarse, (note,) if note else ())


# ---------------------------------------------------------------- comparison with the paper


@dataclass(frozen=True)
class PaperComparison:
    """One paper number beside ours at step resolution and at the paper's output rate."""

    value: PaperValue
    what: str
    unit: str
    paper: float
    step: float
    paper_rate: float

    @staticmethod
    def relative(ours: float, paper: float) -> float:
        return (ours - paper) / abs(paper) if paper and math.isfinite(ours) else math.nan


def _spectral_measure(pv: PaperValue, sa: SignalAnalysis, options: ReportOptions) -> tuple[float, float]:
    """(frequency [Hz], value) of the spectral peak a paper value refers to."""
    kind = "amplitude" if pv.measure.startswith("amplitude") else "psd"
    freq, vals = ((sa.spectrum.frequency_hz, sa.spectrum.amplitude) if kind == "amplitude"
                  else (sa.psd.frequency_hz, sa.psd.density))
    if pv.measure.endswith("_peaks"):
        found = spectral_peaks(freq, vals, pv.of, min_separation_hz=options.peak_separation_hz)
        peak = found[pv.rank - 1] if len(found) >= pv.rank else SpectralPeak(math.nan, math.nan)
    else:
        peak = sa.amplitude_peak if kind == "amplitude" else sa.psd_peak
    return peak.frequency_hz, peak.value


def measured_values(pv: PaperValue, sa: SignalAnalysis, options: ReportOptions) -> list[tuple[str, str, float, float]]:
    """(what, unit, paper value, our value) rows for one paper value and one signal analysis."""
    m = pv.measure
    if m in ("peak_abs", "max", "min"):
        event = sa.events.get(pv.event)
        ours = math.nan if event is None else {"peak_abs": event.peak_abs, "max": event.max_value,
                                               "min": event.min_value}[m]
        label = {"peak_abs": "peak |x|", "max": "maximum", "min": "minimum"}[m]
        return [(f"{label}, {pv.event}", pv.unit, pv.value, ours)]
    if m == "fundamental":
        return [("fundamental frequency", "Hz", pv.frequency_hz, sa.fundamental_hz)]
    if m in ("amplitude_peak", "psd_peak", "amplitude_peaks", "psd_peaks"):
        f, v = _spectral_measure(pv, sa, options)
        kind = "amplitude" if m.startswith("amplitude") else "PSD"
        rank = f" #{pv.rank} of {pv.of}" if m.endswith("_peaks") else ""
        return [(f"{kind} peak{rank}: frequency", "Hz", pv.frequency_hz, f),
                (f"{kind} peak{rank}: value", pv.unit, pv.value, v)]
    if m in ("amplitude_band", "psd_band"):
        band = sa.amplitude_band if m == "amplitude_band" else sa.psd_band
        kind = "amplitude" if m == "amplitude_band" else "PSD"
        return [(f"{kind} band: low edge", "Hz", pv.low_hz, band.low_hz),
                (f"{kind} band: high edge", "Hz", pv.high_hz, band.high_hz)]
    raise ConfigError(f"unknown measure {m!r} in paper value {pv.id}", source="reference/paper_values.yaml")


def compare_with_paper(case: CaseAnalysis, values: Sequence[PaperValue], options: ReportOptions) -> list[PaperComparison]:
    """Every paper value matching this case, beside our value at both samplings."""
    rows = []
    for pv in paper_values_for(case.entry, values):
        step = measured_values(pv, case.step[pv.quantity], options)
        coarse = measured_values(pv, case.paper_rate[pv.quantity], options)
        for (what, unit, paper, ours), (_, _, _, ours_coarse) in zip(step, coarse):
            if pv.measure == "peak_abs" and pv.event == "record":  # the summary's number, not a re-read one
                ours = case.entry.get(case.step[pv.quantity].quantity.summary_key, ours)
            rows.append(PaperComparison(pv, what, unit, paper, ours, ours_coarse))
    return rows


# ---------------------------------------------------------------- tables


class Percent(float):
    """A relative value [-] shown as a signed percentage."""


@dataclass
class Table:
    """A table of raw values; the templates format them (see :func:`format_value`)."""

    title: str
    columns: list[str]
    rows: list[list[Any]]
    note: str = ""


def format_value(value: Any) -> str:
    """Cell text: 4 significant digits, percentages signed, missing values as a dash."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, Percent):
        return "—" if not math.isfinite(value) else f"{100 * value:+.3g} %"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(value):
            return "—"
        whole = round(value)
        if 1.0 <= abs(value) < 1e7 and abs(value - whole) <= 1e-9 * abs(value):  # 20000 Hz, not 2e+04
            return str(whole)
        return "0" if value == 0 else f"{value:.4g}"
    return str(value)


def _unit(key: str) -> str:
    from pig_exudyn.config.specs import PARAMETER_SPECS  # pint is loaded only here
    spec = PARAMETER_SPECS.get(key)
    return spec.unit if spec is not None else ""


def header_tables(result: StudyResult) -> list[Table]:
    """Study, versions, resolved parameters with sources, solver settings."""
    s = result.summary
    info = Table("Study", ["item", "value"], [
        ["study", s.get("study")], ["description", s.get("description")], ["parameter set", s.get("parameter_set")],
        ["config hash", s.get("config_hash")], ["created", s.get("created")], ["wall time [s]", s.get("wall_time_s")],
        *[[f"version {k}", v] for k, v in (s.get("versions") or {}).items()],
        ["compare keys", ", ".join(s.get("compare") or result.study.get("compare") or []) or None]])
    return [info, *parameter_tables(result.configs), solver_table(s.get("cases", []))]


def parameter_tables(configs: Mapping[str, Mapping[str, Mapping]]) -> list[Table]:
    """Common resolved parameters (value, unit, source) and the ones that differ between cases."""
    names = [n for n, c in configs.items() if c]
    if not names:
        return []
    keys = sorted(set().union(*(configs[n] for n in names)))
    common, varying = [], []
    for key in keys:
        items = [configs[n].get(key, {}) for n in names]
        if all(json.dumps(i, sort_keys=True) == json.dumps(items[0], sort_keys=True) for i in items):
            common.append([key, _param(items[0].get("value")), _unit(key), items[0].get("source")])
        else:
            varying.extend([key, n, _param(i.get("value")), _unit(key), i.get("source")] for n, i in zip(names, items))
    tables = [Table("Resolved parameters (common to all cases, SI)", ["key", "value", "unit", "source"], common)]
    if varying:
        tables.append(Table("Parameters that differ between cases (SI)", ["key", "case", "value", "unit", "source"], varying))
    return tables


def _param(value: Any) -> Any:
    return f"{value:.6g}" if isinstance(value, float) else value


def solver_table(cases: Sequence[Mapping]) -> Table:
    names = sorted({k for c in cases for k in (c.get("solver") or {})})
    return Table("Solver settings", ["case", *names], [[c["name"], *[(c.get("solver") or {}).get(k) for k in names]]
                                                        for c in cases])


RUN_KEYS = (("status", ""), ("wall_time_s", "s"), ("steps", ""), ("newton_iterations", ""), ("jacobian_updates", ""),
            ("rejected_steps", ""), ("energy_balance_residual", "-"), ("front_disc_weld_time_s", "s"),
            ("rear_disc_weld_time_s", "s"), ("steady_drive_force_n", "N"), ("steady_friction_force_n", "N"),
            *((q.summary_key, q.unit) for q in QUANTITIES[:5]))


def overview_table(cases: Sequence[Mapping]) -> Table:
    """One row per case: velocity, centre of mass, status, the summary's peaks and run counters."""
    columns = ["case", "drive.velocity [m/s]", "body.com_offset [m]", *(f"{k} [{u}]" if u else k for k, u in RUN_KEYS)]
    rows = [[c["name"], c.get("parameters", {}).get("drive.velocity"), c.get("parameters", {}).get("body.com_offset"),
             *(c.get(k) for k, _ in RUN_KEYS)] for c in cases]
    return Table("Cases (values from summary.json)", columns, rows)


def run_table(entry: Mapping) -> Table:
    return Table("Run", ["item", "value", "unit"], [[k, entry.get(k), u] for k, u in RUN_KEYS])


def peak_table(case: CaseAnalysis, rate_hz: float) -> Table:
    """Max / min and their times per quantity and event, |peak| at step resolution and at the paper's rate."""
    rows = []
    for key, sa in case.step.items():
        coarse = case.paper_rate[key]
        for name, ev in sa.events.items():
            peak = case.entry.get(sa.quantity.summary_key, ev.peak_abs) if name == "record" else ev.peak_abs
            other = coarse.events.get(name)
            rows.append([key, sa.quantity.unit, name, f"{ev.start_s:.4g}–{ev.end_s:.4g}", ev.max_value, ev.max_time_s,
                         ev.min_value, ev.min_time_s, peak, other.peak_abs if other else None])
    note = (f"Step resolution: every solver step ({case.step['axial_com'].spectrum.sample_rate_hz:.6g} Hz). "
            f"Last column: the same signal read at the paper's output rate ({rate_hz:g} Hz, no filtering), which can miss "
            f"the ~0.2 ms weld spike. 'record' |peak| is the summary's value. Pitch at the front mark = pitch at the "
            f"centre of mass (rigid body).")
    return Table("Peaks", ["quantity", "unit", "event", "window [s]", "max", "t max [s]", "min", "t min [s]", "|peak|",
                           f"|peak| @ {rate_hz:g} Hz"], rows, note)


def spectral_table(case: CaseAnalysis, options: ReportOptions) -> Table:
    rows = []
    for key in case.step:
        for sa in (case.step[key], case.paper_rate[key]):
            sp, ps = sa.spectrum, sa.psd
            rows.append([key, sa.sampling, sp.sample_rate_hz, sp.resolution_hz, sa.fundamental_hz,
                         sa.amplitude_peak.frequency_hz, sa.amplitude_peak.value, sp.unit,
                         _band_text(sa.amplitude_band), ps.resolution_hz, sa.psd_peak.frequency_hz, sa.psd_peak.value,
                         ps.unit, _band_text(sa.psd_band)])
    note = (f"Amplitude spectrum: single-sided FFT of the whole record, mean removed, {options.spectrum_window} window. "
            f"PSD: scipy.signal.welch, {options.psd_window} window, {options.psd_segment_s:g} s segments, "
            f"{options.psd_overlap:.0%} overlap. Bands: the {options.band_method} band holding "
            f"{options.energy_share:.0%} of the energy (squared amplitudes / PSD). Fundamental: lowest spectral peak "
            f"reaching {options.fundamental_rel_height:.0%} of the maximum amplitude.")
    return Table("Spectra", ["quantity", "sampling", "fs [Hz]", "Δf amp [Hz]", "fundamental [Hz]", "amp peak f [Hz]",
                             "amp peak", "amp unit", "amp band [Hz]", "Δf PSD [Hz]", "PSD peak f [Hz]", "PSD peak",
                             "PSD unit", "PSD band [Hz]"], rows, note)


def _band_text(band: EnergyBand) -> str:
    return "—" if not math.isfinite(band.low_hz) else f"{band.low_hz:.4g}–{band.high_hz:.4g}"


def paper_table(rows: Sequence[PaperComparison], rate_hz: float) -> Table:
    body = [[r.value.where, r.value.quantity, r.what, r.unit, r.paper, r.step, Percent(r.relative(r.step, r.paper)),
             r.paper_rate, Percent(r.relative(r.paper_rate, r.paper)), r.value.note] for r in rows]
    return Table("Comparison with the paper", ["where", "quantity", "what", "unit", "paper", "ours (step)",
                                               "diff (step)", f"ours @ {rate_hz:g} Hz", f"diff @ {rate_hz:g} Hz", "note"],
                 body, "diff = (ours - paper) / |paper|. Case matched by drive.velocity and body.com_offset only.")


def claims_table(claims: Sequence[ClaimResult]) -> Table:
    return Table("The paper's claims", ["claim", "source", "status", "threshold", "evidence"],
                 [[c.claim, c.source, c.status, c.threshold, c.evidence] for c in claims])


def comparison_tables(comp: Comparison) -> list[Table]:
    """Peak differences, RMS differences, spectral shifts, convergence orders, recommendation."""
    keys = list(comp.keys)
    peaks = Table(f"Compare {', '.join(keys)}: peaks vs reference {comp.reference}",
                  ["case", *keys, "status", *COMPARE_PEAKS, "wall time [s]", "Newton iterations", "steps"],
                  [[r.name, *r.settings.values(), r.status, *(Percent(r.peak_rel_diff.get(m, math.nan)) for m in COMPARE_PEAKS),
                    r.wall_time_s, r.newton_iterations, r.steps] for r in comp.rows],
                  "Relative difference of the summary's whole-record peaks, (case - reference) / |reference|.")
    rms = Table("Compare: time histories vs reference", ["case", *(f"RMS diff {q}" for q in COMPARE_QUANTITIES),
                                                         *(f"Δf peak {q} [Hz]" for q in COMPARE_QUANTITIES)],
                [[r.name, *(Percent(r.rms_rel_diff.get(q, math.nan)) for q in COMPARE_QUANTITIES),
                  *(r.frequency_shift_hz.get(q) for q in COMPARE_QUANTITIES)] for r in comp.rows],
                "RMS of the difference, interpolated onto the reference's time grid, over the RMS of the reference; "
                f"Δf: shift of the amplitude-spectrum peak frequency (step resolution; the spectra resolve "
                f"{comp.resolution_hz:.3g} Hz, so shifts below that are the same bin on a slightly different record).")
    orders = Table("Compare: observed convergence order", ["ladder", "steps [s]", "metric",
                                                           "differences of consecutive steps", "order"],
                   [[o.group, ", ".join(f"{h:.3g}" for h in o.steps_s), o.metric,
                     ", ".join(f"{e:.3g}" for e in o.differences), o.order] for o in comp.orders],
                   "Least-squares slope of log|f(h_i) - f(h_i+1)| over log(h_i); exact for f = f0 + C h^p with a "
                   "constant step ratio. RMS metrics: relative RMS difference to the next finer solution.")
    ranked = sorted((r for r in comp.rows if r.status == "ok"), key=lambda r: (r.wall_time_s is None, r.wall_time_s or 0))
    recommend = Table("Compare: recommendation", ["case", *keys, "max |peak diff|", f"within {comp.tolerance:.0%}",
                                                  "wall time [s]", "Newton iterations", "recommended"],
                      [[r.name, *r.settings.values(), Percent(r.max_peak_rel_diff),
                        bool(r.max_peak_rel_diff <= comp.tolerance), r.wall_time_s, r.newton_iterations,
                        r.name == comp.recommended] for r in ranked],
                      f"Recommended: the cheapest (wall time) setting within {comp.tolerance:.0%} of the reference on "
                      f"every peak: {comp.recommended or 'none'}.")
    return [peaks, rms, *([orders] if comp.orders else []), recommend]


def options_table(options: ReportOptions) -> Table:
    rows = [[f.name, getattr(options, f.name)] for f in dataclasses.fields(options) if f.name != "claims"]
    rows += [[f"claims.{f.name}", getattr(options.claims, f.name)] for f in dataclasses.fields(options.claims)]
    return Table("Report options", ["option", "value"], [[k, v if not isinstance(v, tuple) else ", ".join(v)]
                                                         for k, v in rows])


# ---------------------------------------------------------------- figures


def _trace(case: CaseAnalysis, key: str, rate_hz: float) -> plots.Trace:
    sa, coarse = case.step[key], case.paper_rate[key]
    markers = tuple(t for t in (case.entry.get("front_disc_weld_time_s"), case.entry.get("rear_disc_weld_time_s"))
                    if t is not None)
    low = plots.Trace(case.name, coarse.time_s, coarse.values, coarse.spectrum, coarse.psd)
    return plots.Trace(case.name, sa.time_s, sa.values, sa.spectrum, sa.psd, markers, low,
                       f"paper output rate ({rate_hz:g} Hz)")


def write_figures(cases: Sequence[CaseAnalysis], folder: Path, options: ReportOptions) -> list[dict[str, str]]:
    """All figures of the report as PNG in ``folder``; returns [{path, caption}] (paths relative to its parent)."""
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.png"):
        old.unlink()
    written = []
    if not cases:
        return written
    rate = options.paper_output_rate_hz
    for q in QUANTITIES:
        traces = [_trace(c, q.key, rate) for c in cases]
        title = q.title + (f" ({q.note})" if q.note else "")
        ylabel = f"{q.title.split(',')[0].lower()} [{q.unit}]"
        for kind, build in (("grid", plots.quantity_grid_figure), ("overlay", plots.quantity_overlay_figure)):
            path = plots.save_figure(build(traces, title, ylabel, fmax_hz=options.plot_fmax_hz),
                                     folder / f"{kind}_{q.key}.png", options.dpi)
            caption = (f"{q.title}: rows = cases; time history, amplitude spectrum, PSD; blue at step resolution, "
                       f"red at the paper's output rate ({rate:g} Hz); dotted lines: weld contact times."
                       if kind == "grid" else f"{q.title}: all cases overlaid (step resolution).")
            written.append({"path": f"{folder.name}/{path.name}", "caption": caption})
    forces = [plots.ForceTrace(c.name, c.series.time, {k: c.series[col] for k, col in FORCE_COLUMNS.items()})
              for c in cases]
    path = plots.save_figure(plots.forces_figure(forces), folder / "forces.png", options.dpi)
    written.append({"path": f"{folder.name}/{path.name}", "caption": "Drive force and disc normal forces over time."})
    return written


# ---------------------------------------------------------------- the report


def _environment():
    import jinja2

    env = jinja2.Environment(loader=jinja2.PackageLoader("pig_exudyn.report", "templates"),
                             autoescape=jinja2.select_autoescape(["html"]), trim_blocks=True, lstrip_blocks=True,
                             undefined=jinja2.StrictUndefined)
    env.filters["fmt"] = format_value
    env.filters["md"] = lambda v: format_value(v).replace("|", "\\|").replace("\n", " ")
    return env


def analyse_study(result: StudyResult, options: ReportOptions) -> tuple[list[CaseAnalysis], list[str]]:
    """Analyse every ok case that has a time series; notes for the ones skipped."""
    cases, notes = [], []
    for entry in result.summary.get("cases", []):
        if entry.get("status") != "ok":
            notes.append(f"case {entry['name']}: {entry.get('status')}: {entry.get('error')}")
        elif not result.has_series(entry["name"]):
            notes.append(f"case {entry['name']}: no timeseries.csv, left out of figures and spectra")
        else:
            cases.append(analyse_case(entry, result.series(entry["name"]), options))
    return cases, notes


def compare_keys(result: StudyResult, options: ReportOptions) -> tuple[str, ...]:
    """The keys to compare: the option, else the summary's ``compare``, else the study file's."""
    if options.compare_keys is not None:
        return tuple(options.compare_keys)
    return tuple(result.summary.get("compare") or result.study.get("compare") or ())


def case_animations(folder: Path, case: str) -> list[str]:
    """Relative paths of the GIFs that ``pig-exudyn animate`` left in a case folder."""
    return sorted(f"{case}/{p.name}" for p in (Path(folder) / case).glob("*.gif"))


def build_context(result: StudyResult, cases: Sequence[CaseAnalysis], notes: Sequence[str],
                  figures: list[dict[str, str]], options: ReportOptions) -> dict[str, Any]:
    """Everything the templates render."""
    values = load_paper_values()
    rate = options.paper_output_rate_hz
    case_sections = []
    for case in cases:
        tables = [run_table(case.entry), peak_table(case, rate), spectral_table(case, options)]
        matches = compare_with_paper(case, values, options)
        if matches:
            tables.append(paper_table(matches, rate))
        case_sections.append({"name": case.name, "tables": tables, "notes": list(case.notes),
                              "animations": case_animations(result.folder, case.name)})
    claims = evaluate_claims([claim_record(c) for c in cases] +
                             [e for e in result.summary.get("cases", []) if e.get("status") != "ok"], options.claims)
    keys = compare_keys(result, options)
    comparison = None
    if keys:
        comparison = compare_cases(result.summary.get("cases", []), keys, {c.name: c.series for c in cases},
                                   reference=options.compare_reference, tolerance=options.compare_tolerance,
                                   configs=result.configs)
    return {
        "title": f"Study {result.summary.get('study')}", "summary": result.summary,
        "generated": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "header_tables": [*header_tables(result), options_table(options)],
        "overview": overview_table(result.summary.get("cases", [])), "notes": list(notes), "figures": figures,
        "cases": case_sections, "claims": claims, "claims_table": claims_table(claims),
        "comparison": comparison, "comparison_tables": comparison_tables(comparison) if comparison else [],
    }


def write_report(result_dir: Path, options: ReportOptions | Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Write ``report.md``, ``report.html`` and ``report_figures/*.png`` for a saved study result.

    Parameters
    ----------
    result_dir : Path
        A folder written by ``pig-exudyn run`` (``summary.json``, ``study.yaml``, one folder per case).
    options : ReportOptions or mapping, optional
        Analysis and figure settings; defaults are stated in the report.

    Returns
    -------
    dict
        ``markdown`` and ``html`` (paths), ``figures`` (paths of the PNGs), ``context`` (the
        rendered tables, claims and comparison).

    Raises
    ------
    ConfigError
        Not a result folder, or an unknown option.
    """
    options = report_options(options)
    result = load_result(result_dir)
    cases, notes = analyse_study(result, options)
    figures = write_figures(cases, result.folder / FIGURE_DIR, options)
    context = build_context(result, cases, notes, figures, options)
    env = _environment()
    paths = {"markdown": result.folder / "report.md", "html": result.folder / "report.html"}
    write_text_atomic(paths["markdown"], env.get_template("report.md.j2").render(**context))
    write_text_atomic(paths["html"], env.get_template("report.html.j2").render(**context))
    log.debug("report written: %s (%d figures)", paths["html"], len(figures))
    return {**paths, "figures": [result.folder / f["path"] for f in figures], "context": context}
