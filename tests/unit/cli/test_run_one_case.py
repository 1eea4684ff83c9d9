"""``pig-exudyn run STUDY --case NAME``: the study is cut to the named cases before it runs."""

from __future__ import annotations

import pytest

from pig_exudyn.cli import main
from pig_exudyn.results.summary import CaseSummary, StudySummary


@pytest.fixture
def ran(monkeypatch):
    """Replace the runner: record the study it is given instead of simulating."""
    import pig_exudyn.workflows.study as workflow

    seen = []

    def fake_run_study(study, out, **kwargs):
        seen.append(study)
        return StudySummary(study.name, tuple(CaseSummary(c.name) for c in study.cases))

    monkeypatch.setattr(workflow, "run_study", fake_run_study)
    return seen


def test_run_case_runs_only_the_named_cases(studies_dir, tmp_path, ran, capsys):
    study = studies_dir / "paper_velocity.yaml"
    assert main(["run", str(study), "--out", str(tmp_path / "one"), "--case", "velocity-2.5m_s"]) == 0
    assert [c.name for c in ran[-1].cases] == ["velocity-2.5m_s"]
    assert "1/1 case(s) ok" in capsys.readouterr().out
    assert (
        main(
            [
                "run",
                str(study),
                "--out",
                str(tmp_path / "two"),
                "--case",
                "velocity-3.5m_s",
                "--case",
                "velocity-1.5m_s",
            ]
        )
        == 0
    )
    assert [c.name for c in ran[-1].cases] == ["velocity-1.5m_s", "velocity-3.5m_s"]  # the study's order


def test_an_unknown_case_is_one_line_naming_the_cases(studies_dir, tmp_path, ran, capsys):
    assert main(["run", str(studies_dir / "paper_velocity.yaml"), "--out", str(tmp_path / "x"), "--case", "v9"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--case" in err and "'v9' is not a case" in err and "velocity-1.5m_s" in err
    assert ran == []
