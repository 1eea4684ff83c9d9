"""Each case's summary entry names the parameter set it resolved from; the study report shows it where the sets differ.

The solve is replaced (conftest.fake_solve): the entries are formed from each case's configuration as
a run forms them. ``my_soft`` is a set written beside the study (base: paper, k1 halved, the
what-if of docs/user_guide/studies.rst). A case folder written before the name was recorded is
simulated by taking the key out of its ``case.json`` (sealed again, as a record of then would be).
"""

from __future__ import annotations

import json
from pathlib import Path

from pig_exudyn.cli import main
from pig_exudyn.report.study_report import write_report
from pig_exudyn.report.tables import SET_COLUMN, overview_table, overview_view
from pig_exudyn.results.integrity import sealed
from pig_exudyn.results.layout import TIMESERIES_FILE
from pig_exudyn.results.summary import CaseSummary, StudySummary, read_study_summary

SOFT_SET = (
    "name: my_soft\ndescription: softer discs\nbase: paper\n"
    'parameters:\n  disc: {k_radial: {value: 25 N/mm, source: "halved"}}\n'
)
TWO_SETS = "name: sets\ncases: [{name: stock}, {name: soft, parameters: my_soft}]\n"
ONE_SET = (
    "name: one\ncases: [{name: slow, set: {drive.velocity: 1.5 m/s}}, {name: fast, set: {drive.velocity: 2.5 m/s}}]\n"
)


def run(tmp_path: Path, text: str, *more: str) -> Path:
    (tmp_path / "my_soft.yaml").write_text(SOFT_SET)
    study = tmp_path / "study.yaml"
    study.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(study), "--out", str(out), "--no-progress", "--no-report", *more]) == 0
    return out


def entries(out: Path) -> list[dict]:
    return json.loads((out / "summary.json").read_text())["cases"]


def forget_the_set(out: Path, case: str) -> None:
    """Make ``case`` a folder written before the entries named their set."""
    path = out / case / "case.json"
    record = json.loads(path.read_text())
    del record["summary"]["parameter_set"]
    path.write_text(json.dumps(sealed({k: v for k, v in record.items() if k != "record_sha256"})))


def test_two_cases_of_two_sets_name_each_set(tmp_path, fake_solve):
    out = run(tmp_path, TWO_SETS)
    assert [(c["name"], c["parameter_set"]) for c in entries(out)] == [("stock", "paper"), ("soft", "my_soft")]
    assert json.loads((out / "summary.json").read_text())["parameter_set"] == "paper, my_soft"  # as before
    assert json.loads((out / "soft" / "case.json").read_text())["summary"]["parameter_set"] == "my_soft"
    assert read_study_summary(out).case_parameter_sets == {"stock": "paper", "soft": "my_soft"}


def test_a_case_folder_from_before_gets_the_studys_only_set(tmp_path, fake_solve):
    out = run(tmp_path, ONE_SET)
    assert [c["parameter_set"] for c in entries(out)] == ["paper", "paper"]
    forget_the_set(out, "fast")
    run(tmp_path, ONE_SET, "--resume")
    assert fake_solve.calls == ["slow", "fast"]  # kept, not run again
    assert [c.get("parameter_set") for c in entries(out)] == ["paper", "paper"]


def test_a_case_folder_from_before_of_a_study_of_two_sets_names_none(tmp_path, fake_solve):
    out = run(tmp_path, TWO_SETS)
    forget_the_set(out, "soft")
    run(tmp_path, TWO_SETS, "--resume")
    assert fake_solve.calls == ["stock", "soft"]
    assert [c.get("parameter_set") for c in entries(out)] == ["paper", None]
    assert read_study_summary(out).case_parameter_sets == {"stock": "paper", "soft": None}


def test_a_summary_from_before_reads_the_studys_only_set():
    old = (CaseSummary("a"), CaseSummary("b"))
    assert StudySummary("s", old, parameter_set="paper").case_parameter_sets == {"a": "paper", "b": "paper"}
    assert StudySummary("s", old, parameter_set="paper, my_soft").case_parameter_sets == {"a": None, "b": None}


def test_the_case_table_shows_the_set_only_where_the_cases_differ():
    cases = [CaseSummary("stock", extra={"parameter_set": "paper"}), CaseSummary("soft")]
    differ = overview_table(cases, ["drive.velocity"], {"stock": "paper", "soft": "my_soft"})
    assert differ.columns[:2] == ["case", SET_COLUMN] and [r[1] for r in differ.rows] == ["paper", "my_soft"]
    view = overview_view(differ, ["drive.velocity"])[0]
    assert [r[0] for r in view.rows][:2] == [SET_COLUMN, "drive.velocity [m/s]"]  # the varied rows first
    same = overview_table(cases, ["drive.velocity"], {"stock": "paper", "soft": "paper"})
    assert SET_COLUMN not in same.columns and same.columns == overview_table(cases, ["drive.velocity"]).columns


def test_the_study_report_of_two_sets_names_each_cases_set(tmp_path, fake_solve):
    out = run(tmp_path, TWO_SETS)
    for case in ("stock", "soft"):
        (out / case / TIMESERIES_FILE).unlink()  # the stand-in series is no series: the report reads the summary
    markdown = Path(write_report(out, {"first_screen": False})["markdown"]).read_text()
    overview = markdown[markdown.index("## Overview") :]
    assert overview.splitlines()[4].startswith("| case | parameter set | drive.velocity [m/s] |")
    assert "| stock | paper |" in overview and "| soft | my_soft |" in overview
