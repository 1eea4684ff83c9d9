"""A design study whose short runs missed the weld, and a metric that does not vary (issue 20), in the sweep report.

The synthetic 12-case Latin hypercube of issue 20: three runs end before the discs reach the weld
(peaks 8.7e-8 g, a ``missed_weld`` entry as ``run`` records it), the steady drive force is 70 N in
every case up to 1e-10 N of round-off that follows the sampled speed (which gave rho = -0.888,
p = 0.0001). No Exudyn, no figures (the report's figures are drawn elsewhere).
"""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

import pig_exudyn.report.sweep_report as sweep_report
from pig_exudyn.analysis.sensitivity import sensitivity
from pig_exudyn.config.design import parse_design
from pig_exudyn.report.study_table import study_table
from pig_exudyn.results.study_folder import CaseRecord
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, write_study_summary

BLOCK = {
    "method": "latin_hypercube",
    "samples": 12,
    "seed": 3,
    "ranges": {"drive.velocity": ["1 m/s", "4 m/s"], "weld.height": ["1 mm", "4 mm"]},
}
MISSED = 3  # the three slowest cases miss the weld
MISSED_PEAK = 8.7e-8  # [g] steady sliding, no weld event (issue 20)
MISSED_RECORD = {
    "kind": "none",
    "discs": ["front", "rear"],
    "end_time_s": 0.4,
    "needed_end_time_s": 0.5809,
    "message": "no disc reaches the weld before solver.end_time 0.4 s ends the run",
}


def design_folder(tmp_path: Path):
    """The result folder of the design; returns (folder, design, names of the missed cases)."""
    design = parse_design(BLOCK, "design.yaml")
    folder = tmp_path / "lhs"
    folder.mkdir()
    (folder / "study.yaml").write_text(
        "name: lhs\nparameters: paper\ndesign:\n" + textwrap.indent(json.dumps(BLOCK), "  ") + "\n"
    )
    points = design.points()
    slowest = set(np.argsort(points[:, 0])[:MISSED])
    entries, missed = [], []
    for i, ((name, _), (v, h)) in enumerate(zip(design.case_layers(), points)):
        peak = MISSED_PEAK if i in slowest else 1e3 * h * v  # [g] grows with both keys
        force = 70.0 - 1e-10 * v  # [N] constant but for round-off that follows the speed
        extra = {"missed_weld": MISSED_RECORD, "warnings": [MISSED_RECORD["message"]]} if i in slowest else {}
        entry = CaseSummary(
            name, metrics=CaseMetrics({"peak_axial_acc_com_g": peak}, steady_drive_force_n=force), extra=extra
        )
        case = folder / name
        case.mkdir()
        config = {"drive.velocity": v, "weld.height": h}
        (case / "config.json").write_text(json.dumps({k: {"value": x, "source": "test"} for k, x in config.items()}))
        (case / "case.json").write_text(json.dumps(CaseRecord(entry, f"hash-{name}", "now", {}).to_dict()))
        entries.append(entry)
        missed += [name] if i in slowest else []
    write_study_summary(folder, StudySummary("lhs", tuple(entries), extra={"design": design.record()}))
    return folder, design, missed


@pytest.fixture
def report(tmp_path, monkeypatch):
    """The sweep report of the design folder (figures left out): (written, design, missed names)."""
    monkeypatch.setattr(sweep_report, "_figures", lambda *args, **kwargs: [])
    folder, design, missed = design_folder(tmp_path)
    return sweep_report.write_sweep_report(folder), design, missed


def test_the_tidy_table_says_which_cases_missed_the_weld(tmp_path):
    folder, _, missed = design_folder(tmp_path)
    rows = study_table(folder).rows
    flagged = [row["case"] for row in rows if row["missed_weld"]]
    assert flagged == missed
    cell = next(row["missed_weld"] for row in rows if row["missed_weld"])
    assert cell == "no disc reaches the weld by solver.end_time 0.4 s; needs at least 0.581 s"


def test_least_at_leaves_out_the_cases_that_missed_the_weld(report):
    written, _, missed = report
    findings = written["context"]["findings"]
    row = next(r for r in findings.rows if r[0] == "Axial acceleration, centre of mass")
    assert row[2] > 1.0 and not any(name in row[3] for name in missed)  # not the 8.7e-8 g of a missed case
    assert findings.note == "12 cases, 3 missed the weld and are left out"


def test_the_missed_cases_are_listed_apart_with_their_count(report):
    written, _, missed = report
    table = written["context"]["missed"]
    assert table.title == "Cases that missed the weld (3)" and [r[0] for r in table.rows] == missed
    for path in (written["markdown"], written["html"]):
        text = path.read_text()
        assert "Cases that missed the weld (3)" in text and "12 cases, 3 missed the weld and are left out" in text
    header = dict(written["context"]["header"].rows)
    assert header["cases"] == "12 (0 failed, 3 missed the weld)"


def test_the_sensitivity_counts_nine_usable_cases_and_the_three_left_out(report):
    written, _, _ = report
    first = written["context"]["sensitivity_tables"][0]
    assert first.note == "12 cases, 3 missed the weld and are left out; from 9 usable cases"


def test_a_constant_metric_gets_no_correlation(report):
    written, design, _ = report
    rho, p_value = written["context"]["sensitivity_tables"]
    column = rho.columns.index("Steady drive force [N]")
    assert [row[column] for row in rho.rows] == ["constant", "constant"]
    assert [row[column] for row in p_value.rows] == ["constant", "constant"]
    findings = written["context"]["findings"]
    force = next(r for r in findings.rows if r[0] == "Steady drive force")
    assert force[-1] == "constant (no index)"
    speeds = design.points()[:, 0]
    result = sensitivity(design, 70.0 - 1e-10 * speeds, "steady_drive_force_n")  # every case, none left out
    assert result.constant and result.indices == {} and result.note.startswith("constant")


def test_the_constant_rule_and_its_threshold():
    from pig_exudyn.analysis.sensitivity import is_constant

    assert is_constant(np.array([70.0, 70.0 + 1e-10, np.nan]))  # 1.4e-12 relative: round-off
    assert not is_constant(np.array([70.0, 70.0 + 1e-6]))  # 1.4e-8 relative: a real, if small, change
    assert is_constant(np.zeros(4)) and is_constant(np.array([1.0]))  # all zero; nothing to correlate


def test_left_out_cases_count_apart_from_the_used_ones():
    design = parse_design(BLOCK, "design.yaml")
    values = 1e3 * design.points()[:, 0]
    skip = np.zeros(12, bool)
    skip[:3] = True
    result = sensitivity(design, values, "peak", left_out=skip)
    assert result.used_cases == 9 and result.left_out == 3 and result.indices["drive.velocity"]["rho"] == 1.0
