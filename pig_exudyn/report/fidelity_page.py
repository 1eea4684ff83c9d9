"""The fidelity page: every number and claim of the paper beside each parameter set, and what decides them.

Reads result folders only (no Exudyn): the velocity and centre-of-mass studies and the modes of
each parameter set, the screening study (:func:`pig_exudyn.analysis.fidelity.screen`) and the
calibration folders. Writes ``fidelity.md``, ``fidelity.html``, ``fidelity.json`` (every number of the
page) and ``fidelity_figures/*.png``. What it reads: :mod:`pig_exudyn.report.fidelity_readings`; its
text: :mod:`pig_exudyn.report.fidelity_sections`; its figures: :mod:`pig_exudyn.report.fidelity_figures`.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pig_exudyn.analysis.case_analysis import ReportOptions, report_options
from pig_exudyn.analysis.paper_values import load_paper_values
from pig_exudyn.config.fidelity_spec import FidelitySpec
from pig_exudyn.report.fidelity_figures import FIGURES, draw_fidelity_figures
from pig_exudyn.report.fidelity_readings import (
    fidelity_record,
    read_calibration,
    read_mechanisms,
    read_screening,
    read_set,
    rows_from_record,
    rows_json,
    rows_record,
)
from pig_exudyn.report.fidelity_sections import fidelity_markdown
from pig_exudyn.report.text_reports import markdown_twin
from pig_exudyn.results.files import write_json_atomic, write_text_atomic

SCREENING_VALUES = "screening_values.json"  #: the paper rows of every screening case, kept beside the page


def write_fidelity_page(
    spec: FidelitySpec,
    out_dir: Path,
    *,
    screening_modes: Mapping[int, Mapping[str, float]] | None = None,
    screening_values: Mapping[str, Any] | None = None,
    kept_page: Mapping[str, Any] | None = None,
    options: ReportOptions | None = None,
) -> dict[str, Path]:
    """Write the page's files into ``out_dir``; returns them by kind (md, html, json).

    ``screening_values`` is an earlier page's ``screening_values.json`` (the paper rows of every
    screening case), used for cases whose time series the screening folder no longer holds;
    ``kept_page`` its ``fidelity.json``, whose set entries stand in for studies without time series.

    Parameters
    ----------
    spec : FidelitySpec
        The fidelity file: the parameter sets' result folders, calibrations, screening study.
    out_dir : Path
        The page's folder.
    screening_modes : mapping, optional
        Screening point -> Table 2 target name -> frequency [Hz].
    screening_values : mapping, optional
        An earlier page's ``screening_values.json``.
    kept_page : mapping, optional
        An earlier page's ``fidelity.json``.
    options : ReportOptions, optional
        The report options; default the defaults.

    Returns
    -------
    dict of str to Path
        The files written, by kind.
    """
    out_dir = Path(out_dir)
    options = options or report_options(None)
    values = load_paper_values()
    kept_sets = (kept_page or {}).get("sets", {})
    sets = [read_set(evidence, options, kept_sets.get(evidence.name)) for evidence in spec.sets]
    cached = rows_from_record(screening_values or {}, options.paper_output_rate_hz)
    screening, case_rows, screening_notes = read_screening(spec, options, screening_modes or {}, cached)
    if case_rows:
        write_text_atomic(out_dir / SCREENING_VALUES, rows_json(rows_record(case_rows)))

    calibrations = [read_calibration(folder) for folder in spec.calibrations]
    figures = draw_fidelity_figures(out_dir / FIGURES, sets, screening, spec.tolerance)
    mechanisms = read_mechanisms(spec, sets, options, (kept_page or {}).get("mechanisms", []))
    markdown = fidelity_markdown(spec, values, sets, screening, calibrations, figures, screening_notes, mechanisms)
    md = out_dir / "fidelity.md"
    write_text_atomic(md, markdown)
    html = markdown_twin(md, "Fidelity to the paper", provenance=[("fidelity file", Path(spec.source).name)])
    record = out_dir / "fidelity.json"
    write_json_atomic(record, fidelity_record(spec, sets, screening, calibrations, mechanisms))
    return {"md": md, "html": html, "json": record}
