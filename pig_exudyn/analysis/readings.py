"""The peaks a report shows, for one solved case in Python: each quantity at each of its three readings.

A report reads every quantity three ways (:func:`pig_exudyn.analysis.case_analysis.analyse_case`):
raw (every solver step), through the low-pass filter (``ReportOptions.filter``, CFC 60 by default, the
SAE J211 class for a body's motion) and point-sampled at the paper's 250 Hz output rate. The peak is
the largest magnitude over the whole record, in the report's unit (g for accelerations, deg/s² for
pitch accelerations, deg, mm). :func:`peak_readings` gives exactly those numbers for a
:class:`~pig_exudyn.results.records.CaseResult` of :func:`pig_exudyn.run_case`, so a script quotes
what the report would.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from pig_exudyn.analysis.case_analysis import ReportOptions, analyse_case, report_options
from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.results.records import CaseResult
from pig_exudyn.results.summary import CaseSummary


@dataclass(frozen=True)
class PeakReading:
    """One quantity's whole-record peak magnitude at each reading, in the report's unit."""

    quantity: str  #: key of :data:`pig_exudyn.analysis.case_analysis.QUANTITY_BY_KEY`, e.g. "axial_com"
    title: str  #: e.g. "Axial acceleration, centre of mass"
    unit: str  #: e.g. "g"
    raw: float  #: [unit] every solver step
    filtered: float | None  #: [unit] through :attr:`filter_name` (None if the series could not be filtered)
    filter_name: str  #: e.g. "CFC 60"
    point_sampled: float  #: [unit] point-sampled at :attr:`point_rate_hz`
    point_rate_hz: float  #: [Hz] the paper's output rate by default (250 Hz)


def peak_readings(
    result: CaseResult, options: ReportOptions | Mapping[str, Any] | None = None
) -> dict[str, PeakReading]:
    """The peaks the case report shows, per quantity and reading (raw, filtered, point-sampled).

    Parameters
    ----------
    result : CaseResult
        A solved case (:func:`pig_exudyn.run_case`).
    options : ReportOptions or mapping, optional
        Report options (``filter``, ``paper_output_rate_hz``, ...) as ``pig-exudyn report --option``
        takes them; the report's defaults if omitted.

    Returns
    -------
    dict of str to PeakReading
        Quantity key (``axial_com``, ``vertical_com``, ``pitch_com``, ``axial_front``, ...) to its
        peaks; magnitudes in g, deg/s², deg or mm as the report gives them.
    """
    opts = report_options(options)
    entry = replace(CaseSummary(result.name or "case"), metrics=case_metrics(result))
    analysed = analyse_case(entry, result.series, opts)
    readings = {}
    for key, step in analysed.step.items():
        filtered = analysed.filtered.get(key)
        readings[key] = PeakReading(
            key,
            step.quantity.title,
            step.quantity.unit,
            step.events["record"].peak_abs,
            filtered.events["record"].peak_abs if filtered is not None else None,
            analysed.filter.short,
            analysed.paper_rate[key].events["record"].peak_abs,
            opts.paper_output_rate_hz,
        )
    return readings
