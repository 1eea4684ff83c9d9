"""A study of many cases writes each case's tables once, compactly: folded in report.html, linked from report.md.

The committed results/flow_convergence (36 cases) had a 1.0 MB report.html, 0.72 MB of it the cases'
tables, and a report.md repeating all of them (0.31 MB): benchmarks/results_size.py. Eight cases
stand in for many here (more than case_tables_max_cases, 6), with a coarse short record and no
figures drawn: the test is about the pages, and stays fast.
"""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

import numpy as np
import pytest

from pig_exudyn.report import compact_tables
from pig_exudyn.report import study_report as rep
from pig_exudyn.report.tables import Table
from pig_exudyn.report.templating import environment
from pig_exudyn.results.formatting import Cell, Percent, format_value
from pig_exudyn.results.layout import TIMESERIES_FILE
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries

STEP, END, HITS = 2e-3, 0.5, (0.25, 0.36)  # [s] a coarse short record: the tables, not the physics
#: the columns of a case driven at a set speed (no flow: its pulse fits are not what is tested here)
SERIES_COLUMNS = [c for c in COLUMNS if not c.startswith(("pressure_", "flow_", "bypass_"))]
CASES = 8  # more than case_tables_max_cases (6): folded
#: [bytes] report.html of the 8 cases below: 274 kB with each case's tables unfolded, a class on every number
#: cell and every end tag written (as before the compact tables; report.md 116 kB), 172 kB compact (report.md 26 kB)
PAGE_BUDGET = 210_000


def _series(scale: float) -> TimeSeries:
    t = np.arange(0.0, END + 0.5 * STEP, STEP)
    ring = sum(np.exp(-30 * np.clip(t - hit, 0, None)) * np.sin(90 * (t - hit)) * (t >= hit) for hit in HITS)
    columns = {name: scale * (1.0 + 0.1 * i) * ring for i, name in enumerate(SERIES_COLUMNS)}
    columns.update(time_s=t, axial_position_m=1.5 * t, axial_velocity_m_s=np.full_like(t, 1.5))
    return TimeSeries(columns)


def _entry(name: str, data: TimeSeries) -> dict:
    return {
        "name": name,
        "status": "ok",
        "error": None,
        "parameters": {"drive.velocity": 1.5, "body.com_offset": 0.0, "solver.step": STEP, "solver.end_time": END},
        "solver": {"type": "generalized_alpha", "step": STEP, "end_time": END, "output_step": 0.0},
        "peak_axial_acc_com_g": float(np.max(np.abs(data["axial_acc_com_m_s2"]))) / 9.80665,
        "front_disc_bead_peak_force_time_s": HITS[0],
        "rear_disc_bead_peak_force_time_s": HITS[1],
    }


@pytest.fixture(scope="module")
def many(tmp_path_factory):
    """The report of an 8-case study (figures not drawn)."""
    folder = tmp_path_factory.mktemp("many") / "study"
    folder.mkdir()
    entries = []
    for i in range(CASES):
        name, data = f"case{i:02d}-v1.5", _series(1.0 + 0.01 * i)
        (folder / name).mkdir()
        data.to_parquet(folder / name / TIMESERIES_FILE)
        entries.append(_entry(name, data))
    (folder / "summary.json").write_text(json.dumps({"study": "many", "cases": entries}))
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(rep, "write_figures", lambda cases, folder, options: [])  # the figures are not tested here
        return rep.write_report(folder, {"first_screen": False, "interactive": False})


class _Cells(HTMLParser):
    """The text of every table cell of a page, per table (HTML's omitted end tags closed as a browser does)."""

    def __init__(self) -> None:
        super().__init__()
        self.tables: list[list[str]] = []
        self._cell: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.tables.append([])
        if tag in ("td", "th"):
            self._cell = []
            self.tables[-1].append("")

    def handle_endtag(self, tag):
        if tag in ("td", "th", "tr", "thead", "tbody", "table"):
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self.tables[-1][-1] += data


def cells(page: str) -> list[list[str]]:
    parser = _Cells()
    parser.feed(page)
    return parser.tables


def test_a_many_case_page_stays_small_and_folds_each_case(many):
    page = many["html"].read_text(encoding="utf-8")
    assert len(page.encode()) < PAGE_BUDGET
    assert page.count('<details class="case" id="case-') == CASES
    assert "report option case_tables_max_cases" in page


def test_each_case_peaks_are_reachable_from_both_pages(many):
    page, md = many["html"].read_text(encoding="utf-8"), many["markdown"].read_text(encoding="utf-8")
    assert "#### Peaks" not in md  # the tables are not repeated ...
    for section in many["context"]["cases"]:
        name = section["name"]
        assert f"[{name}](report.html#case-{name})" in md  # ... each case is linked
        start = page.index(f'<details class="case" id="case-{name}">')
        folded = page[start : page.index("</details>", start)]
        peaks = next(t for t in section["tables"] if t.title == "Peaks")
        record = next(r for r in peaks.rows if r[0] == "axial_com" and r[2] == "record")
        assert "<h4>Peaks</h4>" in folded and f"<td>{format_value(record[8])}" in folded


def test_a_few_cases_keep_their_tables_unfolded_in_both_pages(many):
    options = rep.report_options({"case_tables_max_cases": CASES})
    layout = compact_tables.case_tables_layout(many["context"]["cases"], options)
    assert not layout["folded"] and layout["titles"][:3] == ["run", "peaks", "spectra"]
    assert compact_tables.case_tables_layout(many["context"]["cases"], rep.report_options(None))["folded"]


def test_the_compact_table_holds_the_cells_of_the_full_one():
    table = Table(
        "Peaks",
        ["quantity", "unit", "event", "max", "t max [s]", "diff", "note"],
        [
            ["axial_com", "g", "record", 3.777, 0.3886, Percent(-0.294), "printed without a sign"],
            ["pitch_com", "deg/s²", "front disc", 82670.0, None, Cell(0.5, "tol-bad", "a <tip>"), ""],
            ["vertical_com", "g", "rear disc", "not reached in the record", "ok", Percent(0.01), None],
        ],
        "a note",
        keys=3,
    )
    env = environment()
    macros = env.get_template("_macros.html.j2").module
    full, compact = str(macros.table(table, "h4")), str(macros.compact_table(table, "h4"))
    assert [[c.strip() for c in t] for t in cells(compact)] == [[c.strip() for c in t] for t in cells(full)]
    assert len(compact) < 0.8 * len(full)
    assert '<table class="compact k3 t7">' in compact and "</td>" not in compact and 'class="num"' not in compact
    row = re.search(r"<tr><td>pitch_com.*", compact).group(0)
    assert '<td class="tol-bad" title="a &lt;tip&gt;">0.5' in row and "<td>82670" in row  # own class and tip kept
    assert "<td>printed without a sign" in compact  # a text column: set as text by its class
    assert '<td class="t">not reached in the record' in compact  # a long text in a number column: wrapped
    assert "<td>ok<td>+1 %" in compact  # a short one is set like a number
