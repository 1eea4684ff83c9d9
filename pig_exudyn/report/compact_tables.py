"""Compact tables: long tables of numbers (a case's tables, the appendix) in fewer bytes, the same cells.

``_macros.html.j2``'s ``compact_table`` sets a table's number columns right-aligned by report.css
(``table.compact``) rather than with a class on every cell, names its text columns in the table's
class (``t5``: the fifth, :func:`text_columns`) and leaves out the end tags of cells and rows, as
HTML allows: a case section of results/flow_convergence took 20 kB so written, 11 kB compact. And
:func:`case_tables_layout` decides whether a study's case tables are folded (many cases) or not.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from pig_exudyn.analysis.case_analysis import ReportOptions
from pig_exudyn.report.tables import Table
from pig_exudyn.results.formatting import Cell, format_value

WRAPPED_TEXT = 16  #: [characters] longest text a number column of a compact table keeps on one line, right-aligned


def _inner(value: Any) -> Any:
    return value.value if isinstance(value, Cell) else value


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def text_columns(table: Table) -> list[int]:
    """The value columns (0-based, after the key columns) of ``table`` that hold text only (missing values aside).

    A compact table (``_macros.html.j2``, ``compact_table``) names them in its class (``t3``: the third
    column), and report.css sets them left-aligned and wrapped; every other value column is set as numbers.
    """
    return [
        j
        for j in range(table.keys, len(table.columns))
        if all(not _is_number(_inner(row[j])) for row in table.rows if j < len(row) and _inner(row[j]) is not None)
    ]


def compact_cell_class(value: Any, text_column: bool = False) -> str:
    """CSS class of a value cell of a compact table: a :class:`Cell`'s own, and "t" for a long text in a number column.

    A compact table right-aligns its number columns (report.css, ``table.compact``), unwrapped, so a
    number, a missing value or a short text (a unit, a range, "ok") needs no class; a longer text there
    gets "t" (left-aligned, wrapped). A text column (:func:`text_columns`) is set so as a whole.
    """
    inner = _inner(value)
    long_text = not (inner is None or _is_number(inner)) and len(str(format_value(inner))) > WRAPPED_TEXT
    own = value.css if isinstance(value, Cell) else ""
    return " ".join(c for c in (own, "t" if long_text and not text_column else "") if c)


def case_tables_layout(sections: Sequence[Mapping[str, Any]], options: ReportOptions) -> dict[str, Any]:
    """How the pages show the cases' tables: ``folded`` (more than ``case_tables_max_cases`` cases: report.html
    folds them, report.md links there), ``max_cases`` and the tables' ``titles`` (lower case, in page order)."""
    titles = dict.fromkeys(t.title.lower() for s in sections for t in s["tables"] if t.title)
    return {
        "folded": len(sections) > options.case_tables_max_cases,
        "max_cases": options.case_tables_max_cases,
        "titles": list(titles),
    }
