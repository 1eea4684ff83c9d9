"""Text outputs: the markdown of the modes and calibration commands (Jinja templates) and their HTML
pages, the resolved-values table of ``pig-exudyn validate --show``.

``modes.md`` is rendered from the records written to ``modes.json``, ``calibration.md`` from a
calibration's result; the templates are ``report/templates/modes.md.j2`` and
``calibration.md.j2``. No Exudyn: a report can be rebuilt wherever its numbers are.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from pig_exudyn.report.templating import render

__all__ = [
    "calibration_markdown",
    "markdown_twin",
    "modes_markdown",
    "resolved_values_table",
]

#: the HTML page beside each Markdown report, in the layout of every report (report.html.markdown_page)
HTML_TWINS = {"modes.md": "modes.html", "calibration.md": "calibration.html"}


def _render(template: str, **context: Any) -> str:
    return render(template, keep_trailing_newline=True, **context)


# ---------------------------------------------------------------------------------------------
# modes.md
# ---------------------------------------------------------------------------------------------


def modes_markdown(
    study: str,
    records: Sequence[Mapping[str, Any]],
    *,
    linearisation: str,
    matching_rule: str,
    table2_hz: Sequence[float],
    rows: int = 12,
) -> str:
    """Write ``modes.md``'s text: per case, the model's first modes beside the analytic model's and Table 2.

    Parameters
    ----------
    study : str
        The study's name.
    records : sequence of mapping
        One ``modes.json`` case entry per case (:func:`pig_exudyn.analysis.modal.analysis_record`,
        or ``{name, status, error}`` for a failed case).
    linearisation, matching_rule : str
        What the linearisation is and how Table 2 is matched, in words.
    table2_hz : sequence of float
        Table 2's frequencies [Hz], listed beside the model's modes.
    rows : int
        At least this many modes per case (and at least all of Table 2's).

    Returns
    -------
    str
        The Markdown text.
    """
    cases = [
        dict(record, rows=_mode_rows(record, table2_hz, rows)) if record["status"] == "ok" else record
        for record in records
    ]
    return _render("modes.md.j2", study=study, linearisation=linearisation, matching_rule=matching_rule, cases=cases)


def _mode_rows(record: Mapping[str, Any], table2_hz: Sequence[float], rows: int) -> list[dict[str, Any]]:
    """The first modes of a case, row by row: model, analytic estimate and Table 2 side by side."""
    modes, analytic = record["modes"], record["analytic"]
    out = []
    for i in range(max(rows, len(table2_hz))):
        mode = modes[i] if i < len(modes) else None
        theory = analytic[i] if i < len(analytic) else None
        out.append(
            {
                "order": i + 1,
                "model_hz": mode["frequency_hz"] if mode else None,
                "model_label": mode["label"] if mode else "",
                "analytic_hz": theory["frequency_hz"] if theory else None,
                "analytic_kind": theory["kind"] if theory else "",
                "table2_hz": table2_hz[i] if i < len(table2_hz) else None,
            }
        )
    return out


# ---------------------------------------------------------------------------------------------
# calibration.md
# ---------------------------------------------------------------------------------------------


def calibration_markdown(result: Any) -> str:
    """Write ``calibration.md``'s text: fitted parameters, residual per target, held-out targets, sensitivity table.

    Parameters
    ----------
    result : pig_exudyn.workflows.calibrate.CalibrationResult
        Read through its ``spec`` (name, source, base set, parameters, targets, target tolerance),
        ``values``, ``start_model``, ``final_model``, ``sensitivity``, ``evaluations``,
        ``wall_time_s``, ``status``, ``residuals()`` and ``weighted_rms()``.

    Returns
    -------
    str
        The Markdown text.
    """
    spec = result.spec
    rows = [
        {
            "target": t,
            "model_start": m0,
            "model_fitted": m1,
            "residual_start": r0,
            "residual_fitted": r1,
            "within": "yes" if spec.within_tolerance(r1) else "no",
            "reading": t.reading.replace("_", " ") if t.kind == "paper" else "",
        }
        for t, m0, m1, r0, r1 in zip(
            spec.targets,
            result.start_model,
            result.final_model,
            result.residuals(result.start_model),
            result.residuals(),
        )
    ]
    return _render(
        "calibration.md.j2",
        spec=spec,
        result=result,
        tolerance=f"{100 * spec.target_tolerance:g} %",
        targets=[r for r in rows if not r["target"].held_out],
        held_out=[r for r in rows if r["target"].held_out],
        sensitivity=[(t, row) for t, row in zip(spec.targets, result.sensitivity) if t.at_every_point],
        skipped=[t.name for t in spec.targets if not t.at_every_point],
    )


# ---------------------------------------------------------------------------------------------
# HTML pages of the Markdown reports
# ---------------------------------------------------------------------------------------------


def markdown_twin(markdown_path: Path, title: str, provenance: Sequence[tuple[str, str]] = ()) -> Path:
    """Write the HTML page of a Markdown report beside it (``modes.md`` -> ``modes.html``).

    The page has the layout and stylesheet of every report (:func:`pig_exudyn.report.html.markdown_page`).

    Parameters
    ----------
    markdown_path : Path
        The Markdown report.
    title : str
        The page title.
    provenance : sequence of tuple of str
        (label, value) lines shown in the page's provenance, after its source file.

    Returns
    -------
    Path
        The HTML page written.
    """
    from pig_exudyn.report.html import markdown_page
    from pig_exudyn.results.files import write_text_atomic

    markdown_path = Path(markdown_path)
    target = markdown_path.with_name(HTML_TWINS.get(markdown_path.name, markdown_path.stem + ".html"))
    page = markdown_page(
        title, markdown_path.read_text(encoding="utf-8"), provenance=[("source", markdown_path.name), *provenance]
    )
    write_text_atomic(target, page)
    return target


# ---------------------------------------------------------------------------------------------
# validate --show
# ---------------------------------------------------------------------------------------------


def resolved_values_table(title: str, config: Any, origins: Mapping[str, Any]) -> str:
    """Every resolved SI value of one configuration, one line per dotted key, with what was written and where.

    Parameters
    ----------
    title : str
        First line, e.g. ``case velocity-1.5m_s``.
    config : pig_exudyn.config.records.PigConfig
        The resolved configuration.
    origins : mapping
        Dotted key -> :class:`pig_exudyn.config.study.ValueOrigin` (given value, layer, source text).

    Returns
    -------
    str
        Columns: key, SI value, SI unit, the value as given, and where it comes from (the layer,
        then the parameter set's source text).
    """
    from pig_exudyn.config.specs import PARAMETER_SPECS

    values = config.flat()
    rows = [("key", "SI value", "unit", "given", "from")]
    for key, value in values.items():
        origin = origins.get(key)
        given = "" if origin is None else _value_text(origin.given)
        where = "" if origin is None else origin.layer + (f": {origin.source}" if origin.source else "")
        rows.append((key, _value_text(value), PARAMETER_SPECS[key].unit_for(values) or "-", given, where))
    widths = [max(len(row[i]) for row in rows) for i in range(4)]
    lines = [title] + [
        "  " + "  ".join(cell.ljust(width) for cell, width in zip(row[:4], widths)) + "  " + row[4] for row in rows
    ]
    return "\n".join(line.rstrip() for line in lines)


def _value_text(value: Any) -> str:
    """A value as YAML would write it: true/false, floats in up to ten significant digits."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.10g}"
    return str(value)
