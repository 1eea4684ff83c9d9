"""The report of a study: load a result folder, analyse, compare with the paper, plot, render.

``write_report(result_dir)`` reads ``summary.json``, ``study.yaml`` and every case's
``config.json`` and time series (``timeseries.parquet``, or an older folder's ``timeseries.csv``;
nothing is re-simulated and Exudyn is not imported) and writes ``report.md``, ``report.html`` and
``report_figures/*.png`` into the result folder
(file names: :mod:`pig_exudyn.results.layout`).

The page answers first: the findings block (peaks raw and through the stated low-pass filter,
the paper's peaks beside ours coloured by tolerance, the claim verdicts, the ``compare:``
recommendation, each case against a baseline, and the weld events); then zoomable time
histories (HTML), the weld-event zoom panels per quantity, the full records and the cases'
tables; provenance, parameters, solver settings and report options in an appendix.

Every peak is read at step resolution (raw), through an SAE J211 / ISO 6487 channel frequency
class filter (``filter``, CFC 60 by default) and point-sampled at ``paper_output_rate_hz`` (250 Hz:
the paper's 1 s with 250 calculation steps, Sec. 4.2) without filtering, as a solver's output
does; spectra state their sampling rate and resolution. The pieces:

* :mod:`pig_exudyn.analysis.case_analysis` - the report options and the analysis of one case;
* :mod:`pig_exudyn.analysis.paper_values` - the paper's numbers (``reference/paper_values.yaml``);
* :mod:`pig_exudyn.analysis.claims` - the paper's claim checklist;
* :mod:`pig_exudyn.analysis.comparison` - the comparison of settings (``compare:``);
* :mod:`pig_exudyn.report.tables` - the tables and the number formatter;
* :mod:`pig_exudyn.report.findings` - the findings block's tables;
* :mod:`pig_exudyn.report.plots` - the figures;
* :mod:`pig_exudyn.report.repeats` - the quantities whose curves an earlier figure already shows (drawn once);
* :mod:`pig_exudyn.report.flow_section` - the medium's push, for studies with flow-driven cases only;
* :mod:`pig_exudyn.report.interactive` and :mod:`pig_exudyn.report.html` - the zoomable charts
  (uPlot, copied into ``report_assets/``) and the page layout;
* :mod:`pig_exudyn.report.browser` - ``report_first_screen.png`` with headless Chromium.
"""

from __future__ import annotations

import logging
import subprocess
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import (
    QUANTITIES,
    QUANTITY_BY_KEY,
    CaseAnalysis,
    ReportOptions,
    analyse_case,
    point_sampled_label,
    report_options,
)
from pig_exudyn.analysis.claims import claim_record, evaluate_claims
from pig_exudyn.analysis.comparison import compare_cases
from pig_exudyn.analysis.filters import low_pass_filter
from pig_exudyn.analysis.paper_values import compare_with_paper, load_paper_values
from pig_exudyn.config._yaml import read_yaml_file
from pig_exudyn.errors import ConfigError
from pig_exudyn.report import compact_tables, findings, flow_section, html, interactive, plots
from pig_exudyn.report.readings import reading_guide
from pig_exudyn.report.repeats import Repeat, repeat_note, repeated_quantities
from pig_exudyn.report.tables import (
    claims_table,
    comparison_tables,
    header_tables,
    options_table,
    overview_table,
    overview_view,
    paper_table,
    peak_table,
    run_table,
    spectral_table,
)
from pig_exudyn.report.templating import environment
from pig_exudyn.report.trust_line import trust_table
from pig_exudyn.results.files import remove_entry, write_result_folder, write_text_atomic
from pig_exudyn.results.integrity import read_checked_json
from pig_exudyn.results.layout import (
    CONFIG_FILE,
    FIGURE_DIR,
    REPORT_HTML,
    REPORT_MD,
    STUDY_FILE,
    case_file,
)
from pig_exudyn.results.summary import DISCS, StudySummary, read_study_summary
from pig_exudyn.results.timeseries import TimeSeries, case_series_file, tip_columns

FIRST_SCREEN_PNG = "report_first_screen.png"  #: the page's first screen (1280 x 900 px), beside report.html

log = logging.getLogger("pig_exudyn")

FORCE_COLUMNS = {
    "drive force": "drive_force_n",
    "normal force, front disc": "normal_force_front_disc_n",
    "normal force, rear disc": "normal_force_rear_disc_n",
}


# ---------------------------------------------------------------- loading


@dataclass(frozen=True)
class StudyResult:
    """The files of a result folder (see :mod:`pig_exudyn.results.layout`)."""

    folder: Path
    summary: StudySummary
    study: dict  #: the copied study YAML ({} if absent)
    configs: dict[str, dict]  #: case name -> config.json (dotted key -> {value, source})

    def series(self, name: str) -> TimeSeries:
        """The time series of case ``name`` (SI)."""
        return TimeSeries.read(case_series_file(self.folder / name))

    def has_series(self, name: str) -> bool:
        return case_series_file(self.folder / name) is not None


def load_result(result_dir: Path) -> StudyResult:
    """Read a result folder (not the time series: those on demand).

    Raises
    ------
    ConfigError
        No ``summary.json`` in ``result_dir``, or a damaged one, study.yaml or config.json (the message
        names the file).
    """
    folder = Path(result_dir)
    summary = read_study_summary(folder)
    study_path = folder / STUDY_FILE
    study = (read_yaml_file(study_path, "study file") or {}) if study_path.is_file() else {}
    if not isinstance(study, dict):
        raise ConfigError("damaged study file: not a mapping of study keys", source=str(study_path))
    configs = {case.name: _read_config(case_file(folder, case.name, CONFIG_FILE)) for case in summary.cases}
    return StudyResult(folder, summary, study, configs)


def _read_config(path: Path) -> dict:
    """A case's config.json (dotted key -> {value, source}); {} if absent."""
    if not path.is_file():
        return {}
    data = read_checked_json(path)  # refused, naming it, if damaged
    if not isinstance(data, dict) or not all(isinstance(v, dict) and "value" in v for v in data.values()):
        raise ConfigError(f"damaged {CONFIG_FILE}: must map dotted keys to {{value, source}}", source=str(path))
    return data


# ---------------------------------------------------------------- figures


#: rows of the findings block's weld-event figure (those the cases hold)
STORY_QUANTITIES = ("axial_com", "vertical_com", "pitch_angle")
STORY_FIGURE = "weld_events.png"


def _trace(case: CaseAnalysis, key: str, rate_hz: float) -> plots.Trace:
    sa, coarse = case.step[key], case.paper_rate[key]
    metrics = case.entry.metrics
    markers = tuple(t for t in (metrics.weld_time_s(disc) for disc in DISCS) if t is not None) if metrics else ()
    low = plots.Trace(case.name, coarse.time_s, coarse.values, coarse.spectrum, coarse.psd)
    return plots.Trace(case.name, sa.time_s, sa.values, sa.spectrum, sa.psd, markers, low, point_sampled_label(rate_hz))


def _contact(case: CaseAnalysis, disc: str) -> float | None:
    return case.entry.metrics.weld_time_s(disc) if case.entry.metrics is not None else None


def _event_trace(case: CaseAnalysis, key: str, contact: float, window_s: float) -> plots.EventTrace:
    sa, smooth = case.step[key], case.filtered.get(key)
    keep = np.abs(sa.time_s - contact) <= window_s
    return plots.EventTrace(
        case.name, 1e3 * (sa.time_s[keep] - contact), sa.values[keep], None if smooth is None else smooth.values[keep]
    )


def event_panels(cases: Sequence[CaseAnalysis], key: str, window_s: float) -> list[plots.EventPanel]:
    """One panel per disc: quantity ``key`` of every case around that disc's peak bead force."""
    q = QUANTITY_BY_KEY[key]
    panels = []
    for disc in DISCS:
        traces = tuple(
            _event_trace(c, key, t, window_s) for c in cases if key in c.step and (t := _contact(c, disc)) is not None
        )
        if traces:
            panels.append(
                plots.EventPanel(f"{findings.SHORT_LABELS.get(key, q.title)}: {disc} disc", f"[{q.unit}]", traces)
            )
    return panels


def _tip_rows(cases: Sequence[CaseAnalysis], window_s: float) -> list:
    rows = []
    for case in cases:
        discs = []
        for disc in DISCS:
            contact, columns = _contact(case, disc), tip_columns(case.series.columns, disc)
            if contact is None or not columns:
                continue
            keep = np.abs(case.series.time - contact) <= window_s
            forces = {f"tip {c.split('_')[-2]}": case.series[c][keep] for c in columns}
            discs.append((f"{disc} disc", 1e3 * (case.series.time[keep] - contact), forces))
        if discs:
            rows.append((case.name, discs))
    return rows


def write_weld_figures(
    cases: Sequence[CaseAnalysis],
    folder: Path,
    options: ReportOptions,
    writer: plots.FigureWriter | None = None,
    repeats: Mapping[str, Repeat] | None = None,
) -> list[dict[str, str]]:
    """The weld-event figures: the findings block's (``weld_events.png``), one per quantity, the tip forces.

    ``writer`` draws them (:class:`~pig_exudyn.report.plots.FigureWriter`; default: here, one by one). A
    quantity in ``repeats`` (:func:`~pig_exudyn.report.repeats.repeated_quantities`) is not drawn again.
    """
    writer = writer or plots.FigureWriter(workers=1)
    repeats = repeats or {}
    window_ms = 1e3 * options.weld_window_s
    flt = cases[0].filter.label if cases and cases[0].filter.cfc is not None else ""
    written = []
    story = [event_panels(cases, key, options.weld_window_s) for key in STORY_QUANTITIES]
    story = [row for row in story if row]
    if story:
        path = writer.draw(
            folder / STORY_FIGURE,
            options.dpi,
            plots.weld_event_figure,
            story,
            "Weld events",
            window_ms=window_ms,
            filter_label=flt,
            width_in=6.3,
            row_in=1.45,
        )
        written.append(
            {
                "path": f"{folder.name}/{path.name}",
                "key": "story",
                "caption": f"Each disc's peak bead force (time 0), ±{window_ms:g} ms, all cases overlaid.",
            }
        )
    for q in QUANTITIES:
        panels = event_panels(cases, q.key, options.weld_window_s) if q.key not in repeats else []
        if not panels:
            continue
        path = writer.draw(
            folder / f"weld_{q.key}.png",
            options.dpi,
            plots.weld_event_figure,
            [panels],
            q.title,
            window_ms=window_ms,
            filter_label=flt,
            row_in=2.3,
        )
        written.append(
            {
                "path": f"{folder.name}/{path.name}",
                "key": "weld",
                "caption": f"{q.title} around each disc's peak bead force (±{window_ms:g} ms, time from "
                "the peak), all cases." + repeat_note(q.key, repeats),
            }
        )
    tips = _tip_rows(cases, options.weld_window_s)
    if tips:
        path = writer.draw(
            folder / "weld_tip_forces.png", options.dpi, plots.tip_force_figure, tips, window_ms=window_ms
        )
        written.append(
            {
                "path": f"{folder.name}/{path.name}",
                "key": "weld",
                "caption": "Normal force of every rod tip around each disc's peak bead force (tip i at "
                "360° i/n from the top, counter-clockwise seen from behind: docs, The model, Tip numbering); "
                "0 N: the tip has left the wall.",
            }
        )
    return written


def write_figures(cases: Sequence[CaseAnalysis], folder: Path, options: ReportOptions) -> list[dict[str, str]]:
    """All figures of the report as PNG in ``folder``; returns [{path, caption, key}] (paths relative to its parent).

    ``key``: "story" (the findings block's), "weld" (zoom panels) or "record" (full records). The
    figures are drawn in a folder beside and renamed over the old ones once all are there: a
    failure (a full disk) leaves the old figures, which the old page shows, as they were.
    """
    written: list[dict[str, str]] = []
    write_result_folder(Path(folder), lambda staging: written.extend(draw_figures(cases, staging, options)))
    return written


def draw_figures(cases: Sequence[CaseAnalysis], folder: Path, options: ReportOptions) -> list[dict[str, str]]:
    """Draw the figures of :func:`write_figures` into the empty folder ``folder`` (in parallel processes)."""
    if not cases:
        return []
    with plots.FigureWriter() as writer:
        written = _draw_figures(cases, folder, options, writer)
    plots.write_figure_index(folder, written)
    return written


def _draw_figures(
    cases: Sequence[CaseAnalysis], folder: Path, options: ReportOptions, writer: plots.FigureWriter
) -> list[dict[str, str]]:
    """Hand every figure of :func:`draw_figures` to ``writer`` with the data it is built from."""
    repeats = repeated_quantities(cases)  # the front mark's pitch (and axial) acceleration: the centre of mass's
    written = write_weld_figures(cases, folder, options, writer, repeats)
    rate = options.paper_output_rate_hz
    for q in QUANTITIES:
        if q.key in repeats or not all(q.key in c.step for c in cases):
            continue
        traces = [_trace(c, q.key, rate) for c in cases]
        title = q.title + (f" ({q.note})" if q.note else "")
        ylabel = f"{q.title.split(',')[0].lower()} [{q.unit}]"
        kinds = (("grid", plots.quantity_grid_figure), ("overlay", plots.quantity_overlay_figure))
        for kind, build in kinds[0 if len(cases) <= options.grid_max_cases else 1 :]:
            path = writer.draw(
                folder / f"{kind}_{q.key}.png", options.dpi, build, traces, title, ylabel, fmax_hz=options.plot_fmax_hz
            )
            caption = (
                f"{q.title}: rows = cases; time history, amplitude spectrum, PSD; blue at step resolution, "
                f"red {point_sampled_label(rate)}, no filter; dotted lines: peak bead force times."
                if kind == "grid"
                else f"{q.title}: all cases overlaid (step resolution)."
            ) + repeat_note(q.key, repeats)
            written.append({"path": f"{folder.name}/{path.name}", "caption": caption, "key": "record"})
    forces = [
        plots.ForceTrace(c.name, c.series.time, {k: c.series[col] for k, col in FORCE_COLUMNS.items()}) for c in cases
    ]
    path = writer.draw(folder / "forces.png", options.dpi, plots.forces_figure, forces)
    written.append(
        {
            "path": f"{folder.name}/{path.name}",
            "caption": "Drive force and disc normal forces over time.",
            "key": "record",
        }
    )
    written += flow_section.write_flow_figures(cases, folder, options, writer)  # flow-driven cases only
    return written


#: the note of a report rebuilt where the ok cases' time series are absent (e.g. a committed result folder)
KEPT_NOTE = (
    "no case's time series is in this folder (a committed result holds none; rerun with pig-exudyn run to "
    "write them): figures and zoomable charts are those of the run that wrote the folder, peak tables are left out"
)


def kept_outputs(result: StudyResult, cases: Sequence[CaseAnalysis], options: ReportOptions) -> tuple | None:
    """(figures, charts) that an earlier report left, when ok cases exist but none has its series; else None."""
    if cases or not any(entry.ok for entry in result.summary.cases):
        return None
    figures = plots.read_figure_index(result.folder / FIGURE_DIR)
    if not figures:  # --force removes the figures; chart data left beside no figures may be an older run's
        return None
    assets = result.folder / html.ASSET_DIR
    data = interactive.read_chart_data(assets) if options.interactive else None
    if data is not None and not set(data.get("cases", [])) <= {entry.name for entry in result.summary.cases}:
        data = None  # charts of cases this summary does not hold
    charts = None
    if data is not None:
        charts = {
            "dir": html.ASSET_DIR,
            "library": html.copy_chart_library(result.folder),
            "data_file": interactive.DATA_FILE,
            "data_size": (assets / interactive.DATA_FILE).stat().st_size,
            "charts": data["charts"],
            "window_ms": 1e3 * float(data.get("window_s", options.weld_window_s)),
            "case_points": data.get("case_points"),
        }
    return figures, charts


# ---------------------------------------------------------------- the report


def analyse_study(result: StudyResult, options: ReportOptions) -> tuple[list[CaseAnalysis], list[str]]:
    """Analyse every ok case that has a time series; notes for the ones skipped."""
    cases, notes = [], []
    for entry in result.summary.cases:
        if not entry.ok:
            notes.append(f"case {entry.name}: {entry.status}: {entry.error}")
        elif not result.has_series(entry.name):
            notes.append(f"case {entry.name}: no time series, left out of figures and spectra")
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


def build_context(
    result: StudyResult,
    cases: Sequence[CaseAnalysis],
    notes: Sequence[str],
    figures: list[dict[str, str]],
    options: ReportOptions,
) -> dict[str, Any]:
    """Everything the templates render."""
    values = load_paper_values()
    rate = options.paper_output_rate_hz
    case_sections, paper_matches = [], []
    for case in cases:
        tables = [run_table(case.entry), peak_table(case, rate), spectral_table(case, options)]
        matches = compare_with_paper(case, values, options)
        if matches:
            tables.append(paper_table(matches, rate, case.filter.short, options.paper_tolerance))
            paper_matches += [(case.name, m) for m in matches]
        case_sections.append(
            {
                "name": case.name,
                "tables": tables,
                "notes": list(case.notes),
                "animations": case_animations(result.folder, case.name),
            }
        )
    claims = evaluate_claims([claim_record(c) for c in cases] + result.summary.failed, options.claims)
    keys = compare_keys(result, options)
    comparison = None
    if keys:
        comparison = compare_cases(
            result.summary.cases,
            keys,
            {c.name: c.series for c in cases},
            reference=options.compare_reference,
            tolerance=options.compare_tolerance,
            configs=result.configs,
        )
    varied = findings.varied_keys(result.summary.cases)
    overview = overview_table(result.summary.cases, varied, result.summary.case_parameter_sets)
    flt = cases[0].filter if cases else None
    return {
        "title": f"Study {result.summary.study}",
        "summary": result.summary,
        "generated": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "header_tables": [*header_tables(result.summary, result.study, result.configs), options_table(options)],
        "overview": overview,
        "overview_view": overview_view(overview, varied),
        "notes": list(notes),
        "figures": figures,
        "cases": case_sections,
        "claims": claims,
        "claims_table": claims_table(claims),
        "comparison": comparison,
        "comparison_tables": comparison_tables(comparison) if comparison else [],
        "filter_label": flt.label if flt else "",
        "varied": varied,
        "point_label": point_sampled_label(rate),
        "readings": reading_guide(low_pass_filter(options.filter), rate),  # "Which number to quote"
        "findings": {
            "trust": trust_table(result.summary.cases, result.configs, cases),
            "peaks": findings.key_peak_table(cases) if cases else None,
            "lift_off": findings.lift_off_table(cases),
            "paper": findings.paper_peak_table(paper_matches, options, flt.short if flt else ""),
            "claims": findings.claim_badges(claims),
            "recommendation": findings.recommendation(comparison),
            "baseline": None if comparison else findings.baseline_table(cases, options.baseline, varied),
            "figure": next((f for f in figures if f.get("key") == "story"), None),
        },
        "charts": None,
        "flow": flow_section.flow_context(cases, figures, options),  # None without flow-driven cases
        "case_tables": compact_tables.case_tables_layout(case_sections, options),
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
    kept = kept_outputs(result, cases, options)
    if kept is not None:
        notes = [KEPT_NOTE, *notes]
    figures = write_figures(cases, result.folder / FIGURE_DIR, options) if kept is None else kept[0]
    if kept is None and len(cases) > options.grid_max_cases:
        notes.append(
            f"{len(cases)} cases: the per-case grids (time history, spectrum, PSD; a row per case) are drawn for "
            f"at most {options.grid_max_cases} cases (report option grid_max_cases); the overlays and tables show "
            "every case"
        )
    context = build_context(result, cases, notes, figures, options)
    context["charts"] = write_charts(result.folder, cases, options) if kept is None else kept[1]
    context["toc"] = table_of_contents(context)
    env = environment()
    paths = {"markdown": result.folder / REPORT_MD, "html": result.folder / REPORT_HTML}
    write_text_atomic(paths["markdown"], env.get_template("report.md.j2").render(**context))
    write_text_atomic(paths["html"], env.get_template("report.html.j2").render(**context))
    first_screen = write_first_screen(paths["html"], options)
    log.debug("report written: %s (%d figures)", paths["html"], len(figures))
    return {
        **paths,
        "figures": [result.folder / f["path"] for f in figures],
        "context": context,
        "first_screen": first_screen,
    }


def write_charts(folder: Path, cases: Sequence[CaseAnalysis], options: ReportOptions) -> dict[str, Any] | None:
    """The zoomable charts' library and data in ``report_assets/``; their file sizes [bytes] for the page."""
    assets = Path(folder) / html.ASSET_DIR
    if not options.interactive or not cases:
        remove_entry(assets)
        return None
    data = interactive.chart_data(cases, options.weld_window_s)
    library: dict[str, int] = {}
    sizes: list[int] = []

    def fill(staging: Path) -> None:
        library.update(html.copy_chart_library(staging.parent))  # staging is <hidden sibling>/report_assets
        sizes.append(interactive.write_chart_data(staging, data))

    write_result_folder(assets, fill)  # beside, then renamed over: the old charts stay whole until then
    return {
        "dir": html.ASSET_DIR,
        "library": library,
        "data_file": interactive.DATA_FILE,
        "data_size": sizes[0],
        "charts": data["charts"],
        "window_ms": 1e3 * options.weld_window_s,
        "case_points": data["case_points"],
    }


def write_first_screen(page: Path, options: ReportOptions) -> Path | None:
    """``report_first_screen.png`` beside the page (headless Chromium), if asked for and installed."""
    if not options.first_screen:
        return None
    from pig_exudyn.report.browser import screenshot

    try:
        png = screenshot(page, Path(page).parent / FIRST_SCREEN_PNG)
    except (OSError, RuntimeError, subprocess.SubprocessError) as exc:
        log.warning("no %s: %s", FIRST_SCREEN_PNG, exc)
        return None
    if png is None:
        log.info("no %s: no Chromium found (apt-get install chromium)", FIRST_SCREEN_PNG)
    return png


def table_of_contents(context: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(anchor, text) of the page's sections, in page order."""
    toc = [("findings", "Findings"), ("readings", "Which number to quote")]
    if context["charts"]:
        toc.append(("charts", "Time histories (zoomable)"))
    if any(f.get("key") == "weld" for f in context["figures"]):
        toc.append(("weld-events", "Weld events"))
    if context.get("flow"):
        toc.append(("flow", "The medium's push"))
    if context["comparison_tables"]:
        toc.append(("comparison", "Comparison of settings"))
    if context["figures"]:
        toc.append(("records", "Full records"))
    toc += [("overview", "Cases"), ("claims", "Claims in full"), ("appendix", "Appendix")]
    return toc
