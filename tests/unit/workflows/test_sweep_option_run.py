"""``run --sweep`` and per-case parameter sets through the run (the solve replaced: conftest.fake_solve).

The result folder keeps the study as it ran, so a ``--resume`` with the same ``--sweep`` finds its
cases finished and the report reads the sweep that ran.
"""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from pig_exudyn.cli import main

STUDIES = Path(__file__).resolve().parents[3] / "studies"
VELOCITY = STUDIES / "paper_velocity.yaml"  # sweep: {drive.velocity: [1.5 m/s, 2.5 m/s, 3.5 m/s]}


def test_run_with_sweep_records_the_sweep_that_ran_and_resumes_it(tmp_path, fake_solve):
    out = tmp_path / "v"
    argv = ["run", str(VELOCITY), "--sweep", "drive.velocity=2 m/s,3 m/s", "--out", str(out), "--no-progress"]
    assert main([*argv, "--no-report"]) == 0
    assert fake_solve.calls == ["velocity-2m_s", "velocity-3m_s"]
    recorded = yaml.safe_load((out / "study.yaml").read_text())
    assert recorded["sweep"] == {"drive.velocity": ["2 m/s", "3 m/s"]}
    summary = json.loads((out / "summary.json").read_text())
    assert [c["parameters"]["drive.velocity"] for c in summary["cases"]] == [2.0, 3.0]
    assert main([*argv, "--no-report", "--resume"]) == 0
    assert fake_solve.calls == ["velocity-2m_s", "velocity-3m_s"]  # both finished: nothing rerun


def test_a_run_comparing_parameter_sets_names_each_in_the_summary(tmp_path, fake_solve):
    (tmp_path / "my_soft.yaml").write_text(
        "name: my_soft\ndescription: softer discs\nbase: paper\n"
        'parameters:\n  disc: {k_radial: {value: 25 N/mm, source: "halved"}}\n'
    )
    study = tmp_path / "sets.yaml"
    study.write_text("name: sets\ncases: [{name: stock}, {name: soft, parameters: my_soft}]\n")
    out = tmp_path / "out"
    assert main(["run", str(study), "--out", str(out), "--no-progress", "--no-report"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["parameter_set"] == "paper, my_soft"
    assert [c["name"] for c in summary["cases"]] == ["stock", "soft"]
