"""The cases of a sweep whose run ended before the discs passed the weld: listed apart, left out, counted.

Such a case finished "ok" but holds no weld passage (or only the front disc's): its peaks are those
of steady sliding (8.7e-8 g at 1.009 m/s with a 0.4 s run in issue 20), not the weld's. The case
entry says so under ``missed_weld`` (:func:`pig_exudyn.analysis.plausibility.missed_weld`), the tidy
table in its ``missed_weld`` column. The sweep report lists these cases in a table of their own and
leaves them out of the findings' least / largest and of the sensitivity indices, with their count
stated (:func:`left_out_note`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from pig_exudyn.report.study_table import StudyTable
from pig_exudyn.report.sweep_speed import metric_numbers
from pig_exudyn.report.tables import Table


def missed_mask(table: StudyTable) -> np.ndarray:
    """Per row of ``table``: whether the case finished but missed the weld (bool array)."""
    return np.array([row["status"] == "ok" and bool(row.get("missed_weld")) for row in table.rows], dtype=bool)


def usable_values(table: StudyTable, key: str) -> np.ndarray:
    """The metric ``key`` per row as floats, NaN for a failed case and for one that missed the weld [its unit]."""
    values = metric_numbers(table.values(key))
    return np.where(missed_mask(table), np.nan, values)


def left_out_note(table: StudyTable) -> str:
    """``"12 cases, 3 missed the weld and are left out"``; "" when no case missed it."""
    missed = int(missed_mask(table).sum())
    if not missed:
        return ""
    verb = "missed the weld and is left out" if missed == 1 else "missed the weld and are left out"
    return f"{len(table.rows)} cases, {missed} {verb}"


def missed_count(table: StudyTable) -> str:
    """``", 3 missed the weld"`` for the study's case count; "" when no case missed it."""
    missed = int(missed_mask(table).sum())
    return f", {missed} missed the weld" if missed else ""


def missed_table(table: StudyTable, axes: Sequence[Any], limit: int = 200) -> Table:
    """The cases that missed the weld with their swept values and what they missed (at most ``limit`` rows).

    Parameters
    ----------
    table : StudyTable
        The tidy table of the study.
    axes : sequence of Axis
        The swept keys (:class:`pig_exudyn.report.sweep_report.Axis`), shown in the study's units.
    limit : int
        Most rows shown [-].

    Returns
    -------
    Table
        Titled with the count; empty rows when no case missed the weld.
    """
    rows = [
        [row["case"], *(a.show(row.get(a.key)) for a in axes), row["missed_weld"]]
        for row, missed in zip(table.rows, missed_mask(table))
        if missed
    ]
    note = "left out of the findings' least and largest and of the sensitivity indices" if rows else ""
    columns = ["case", *(a.label for a in axes), "missed"]
    return Table(f"Cases that missed the weld ({len(rows)})", columns, rows[:limit], note)
