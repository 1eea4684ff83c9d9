"""Issue 20: each case's trust line in summary.json and on the report's first screen; a warning said once,
in the user's terms (the key and its value, not an internal file). No Exudyn: the fake_solve fixture."""

from __future__ import annotations

import json
from pathlib import Path

from helpers import write_study
from markupsafe import escape

from pig_exudyn.cli import main
from pig_exudyn.report.study_report import write_report
from pig_exudyn.results.layout import TIMESERIES_FILE

TRUST_FIELDS = {
    "converged",
    "coverage_nearest",
    "coverage_distance_rel",
    "passage_window_s",
    "weld_event_energy_j",
    "energy_drift_j",
    "energy_residual_of_weld_event",
    "drive_mode",
    "drive_share_of_peak",
    "warnings",
}
SOFT = "disc.k_radial = 25 N/mm (0.5 x the paper set's)"  #: the warning of k1 halved (paper set: 50 N/mm)


def _soft_run(tmp_path: Path) -> Path:
    study = write_study(tmp_path, "soft", {"c1": 2.0})
    out = tmp_path / "R"
    argv = ["run", str(study), "--out", str(out), "--no-progress", "--no-report", "--set", "disc.k_radial=25 N/mm"]
    assert main(argv) == 0
    return out


def _first_screen(markdown: str) -> str:
    """The report's findings block: from its title to the first section after it."""
    start = markdown.index("## Findings")
    return markdown[start : markdown.index("\n## ", start + 1)]


def test_a_warning_is_said_once_in_user_terms(tmp_path, capsys, caplog, fake_solve):
    _soft_run(tmp_path)
    err = capsys.readouterr().err
    said = err + caplog.text  # the terminal: printed lines and log records
    assert said.count("disc.k_radial") == 1, said
    assert f"pig-exudyn: warning: case c1: {SOFT} differs from the one converged value 50 N/mm (50 % away)" in err
    assert "convergence_coverage" not in said and "results/step_convergence" not in said


def test_summary_holds_the_trust_line(tmp_path, fake_solve):
    out = _soft_run(tmp_path)
    (case,) = json.loads((out / "summary.json").read_text())["cases"]
    trust = case["trust"]
    assert set(trust) == TRUST_FIELDS
    assert trust["converged"] is False
    assert trust["coverage_nearest"] == {"disc.k_radial": 50e3} and trust["coverage_distance_rel"] == {
        "disc.k_radial": 0.5
    }
    assert trust["drive_mode"] == "paper"
    assert trust["warnings"] == case["warnings"] and trust["warnings"][0].startswith(SOFT)


def test_the_report_first_screen_shows_the_trust_line_and_the_warning_once(tmp_path, fake_solve):
    out = _soft_run(tmp_path)
    (out / "c1" / TIMESERIES_FILE).unlink()  # the stand-in series is no series: the report reads the summary
    written = write_report(out, {"first_screen": False})
    markdown = Path(written["markdown"]).read_text()
    first = _first_screen(markdown)
    assert "### How far to trust each case" in first
    row = next(line for line in first.splitlines() if line.startswith("| c1 |"))
    assert "no: disc.k_radial: nearest 50 N/mm, 50 % away" in row and "| paper |" in row and SOFT in row
    assert markdown.count(SOFT) == 1
    page = Path(written["html"]).read_text()
    findings = page[page.index("<h2>Findings</h2>") :]
    assert findings.index("How far to trust each case") < findings.index("The paper's claims")
    assert page.count(str(escape(SOFT))) == 1


def test_the_report_quotes_the_energy_against_the_weld_event_and_the_drive_share(tmp_path, fake_solve):
    out = _soft_run(tmp_path)
    (out / "c1" / TIMESERIES_FILE).unlink()
    summary = json.loads((out / "summary.json").read_text())
    # what a run stores from the series (tests/unit/analysis/test_trust.py: 3.6 mJ drift, 0.81 J dip, 75 %)
    summary["cases"][0]["trust"].update(
        weld_event_energy_j=0.81,
        energy_drift_j=3.6e-3,
        energy_residual_of_weld_event=3.6e-3 / 0.81,
        passage_window_s=[0.19, 0.4],
        drive_share_of_peak={"peak_axial_acc_com_g": 0.75},
    )
    (out / "summary.json").write_text(json.dumps(summary))
    first = _first_screen(Path(write_report(out, {"first_screen": False})["markdown"]).read_text())
    row = next(line for line in first.splitlines() if line.startswith("| c1 |"))
    assert "3.6 mJ of a 0.81 J kinetic-energy dip (0.44 %)" in row
    assert "paper: 75 % of the raw axial peak" in row
