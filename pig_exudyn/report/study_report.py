"""The report of a study: load a result folder, analyse, compare with the paper, plot, render.

``write_report(result_dir)`` reads ``summary.json``, ``study.yaml`` and every case's
``config.json`` and ``timeseries.csv`` (nothing is re-simulated and Exudyn is not imported) and
writes ``report.md``, ``report.html`` and ``report_figures/*.png`` into the result folder
(file names: :mod:`pig_exudyn.results.layout`).

Every peak is read at step resolution and, beside it, at the paper's output rate (250 Hz by
default: 1 s with 250 calculation steps, Sec. 4.2), sampled without filtering as a solver's output
does; spectra state their sampling rate and resolution. The pieces:

* :mod:`pig_exudyn.analysis.case_analysis` - the report options and the analysis of one case;
* :mod:`pig_exudyn.analysis.paper_values` - the paper's numbers (``reference/paper_values.yaml``);
* :mod:`pig_exudyn.analysis.claims` - the paper's claim checklist;
* :mod:`pig_exudyn.analysis.comparison` - the comparison of settings (``compare:``);
* :mod:`pig_exudyn.report.tables` - the tables and the number formatter;
* :mod:`pig_exudyn.report.plots` - the figures.
"""
from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Mapping, Sequence


from pig_exudyn.config._yaml import read_yaml_file
from pig_exudyn.analysis.case_analysis import QUANTITIES, CaseAnalysis, ReportOptions, analyse_case, report_options
from pig_exudyn.analysis.claims import claim_record, evaluate_claims
from pig_exudyn.analysis.comparison import compare_cases
from pig_exudyn.analysis.paper_values import compare_with_paper, load_paper_values
from pig_exudyn.report import plots
from pig_exudyn.report.tables import (claims_table, comparison_tables, format_value, header_tables, options_table,
                                      overview_table, paper_table, peak_table, run_table, spectral_table)
from pig_exudyn.results.files import write_text_atomic
from pig_exudyn.results.layout import (CONFIG_FILE, FIGURE_DIR, REPORT_HTML, REPORT_MD, STUDY_FILE, TIMESERIES_FILE,
                                       case_file)
from pig_exudyn.results.summary import DISCS, StudySummary, read_study_summary
from pig_exudyn.results.timeseries import TimeSeries

log = logging.getLogger("pig_exudyn")

FORCE_COLUMNS = {"drive force": "drive_force_n", "normal force, front disc": "normal_force_front_disc_n",
                 "normal force, rear disc": "normal_force_rear_disc_n"}


# ---------------------------------------------------------------- loading


@dataclass(frozen=True)
class StudyResult:
    """The files of a result folder (see :mod:`pig_exudyn.results.layout`)."""

    folder: Path
    summary: StudySummary
    study: dict                      #: the copied study YAML ({} if absent)
    configs: dict[str, dict]         #: case name -> config.json (dotted key -> {value, source})

    def series(self, name: str) -> TimeSeries:
        """The time series of case ``name`` (SI)."""
        return TimeSeries.from_csv(case_file(self.folder, name, TIMESERIES_FILE))

    def has_series(self, name: str) -> bool:
        return case_file(self.folder, name, TIMESERIES_FILE).is_file()


def load_result(result_dir: Path) -> StudyResult:
    """Read a result folder (not the time series: those on demand).

    Raises
    ------
    ConfigError
        No ``summary.json`` in ``result_dir``, or a damaged one.
    """
    folder = Path(result_dir)
    summary = read_study_summary(folder)
    study_path = folder / STUDY_FILE
    study = (read_yaml_file(study_path, "study file") or {}) if study_path.is_file() else {}
    configs = {}
    for case in summary.cases:
        config_path = case_file(folder, case.name, CONFIG_FILE)
        configs[case.name] = json.loads(config_path.read_text()) if config_path.is_file() else {}
    return StudyResult(folder, summary, study, configs)


# ---------------------------------------------------------------- figures


def _trace(case: CaseAnalysis, key: str, rate_hz: float) -> plots.Trace:
    sa, coarse = case.step[key], case.paper_rate[key]
    metrics = case.entry.metrics
    markers = tuple(t for t in (metrics.weld_time_s(disc) for disc in DISCS) if t is not None) if metrics else ()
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
    for entry in result.summary.cases:
        if not entry.ok:
            notes.append(f"case {entry.name}: {entry.status}: {entry.error}")
        elif not result.has_series(entry.name):
            notes.append(f"case {entry.name}: no {TIMESERIES_FILE}, left out of figures and spectra")
        else:
            cases.append(analyse_case(entry, result.series(entry.name), options))
    return cases, notes


def compare_keys(result: StudyResult, options: ReportOptions) -> tuple[str, ...]:
    """The keys to compare: the option, else the summary's ``compare``, else the study file's."""
    if options.compare_keys is not None:
        return tuple(options.compare_keys)
    return tuple(result.summary.compare or result.study.get("compare") or ())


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
    claims = evaluate_claims([claim_record(c) for c in cases] + result.summary.failed, options.claims)
    keys = compare_keys(result, options)
    comparison = None
    if keys:
        comparison = compare_cases(result.summary.cases, keys, {c.name: c.series for c in cases},
                                   reference=options.compare_reference, tolerance=options.compare_tolerance,
                                   configs=result.configs)
    return {
        "title": f"Study {result.summary.study}", "summary": result.summary,
        "generated": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "header_tables": [*header_tables(result.summary, result.study, result.configs), options_table(options)],
        "overview": overview_table(result.summary.cases), "notes": list(notes), "figures": figures,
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
    paths = {"markdown": result.folder / REPORT_MD, "html": result.folder / REPORT_HTML}
    write_text_atomic(paths["markdown"], env.get_template("report.md.j2").render(**context))
    write_text_atomic(paths["html"], env.get_template("report.html.j2").render(**context))
    log.debug("report written: %s (%d figures)", paths["html"], len(figures))
    return {**paths, "figures": [result.folder / f["path"] for f in figures], "context": context}
