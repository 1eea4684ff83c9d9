"""The convergence coverage (reference/convergence_coverage.yaml) and the warning of a case outside it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pig_exudyn.analysis.comparison import compare_cases
from pig_exudyn.analysis.coverage import load_coverage, outside_coverage
from pig_exudyn.results.summary import read_study_summary

RESULT = Path(__file__).resolve().parents[3] / "results" / "step_convergence"
COMPARE = ["contact.law", "drive.velocity", "solver.type", "solver.schedule", "solver.step"]


def test_paper_defaults_are_inside_the_coverage(paper_config):
    assert outside_coverage(paper_config.flat()) == []


@pytest.mark.parametrize(
    "key, value, named",
    [
        ("contact.law", "kelvin", "contact.law"),
        ("drive.velocity", 4.0, "drive.velocity"),
        ("drive.velocity", 0.5, "drive.velocity"),
        ("solver.step", 5e-5, "solver.step"),
        ("weld.height", 0.003, "weld.height"),
        ("contact.stiffness", 1e6, "contact.stiffness"),
    ],
)
def test_a_setting_outside_the_coverage_is_named(paper_config, key, value, named):
    flat = {**paper_config.flat(), key: value}
    (warning,) = outside_coverage(flat)
    assert warning.startswith(f"{named}:") and "results/step_convergence" in warning


def test_coverage_file_agrees_with_the_committed_convergence_study():
    # the coverage box is written from this study: the committed study is the subject, so it must be there
    assert (RESULT / "summary.json").is_file(), f"{RESULT} is not committed; the coverage box cannot be checked"
    coverage = load_coverage()
    summary = read_study_summary(RESULT)
    configs = {c.name: json.loads((RESULT / c.name / "config.json").read_text()) for c in summary.cases}
    comparison = compare_cases(summary.cases, COMPARE, tolerance=coverage.tolerance, configs=configs)
    by_law: dict[str, list] = {}
    for ladder in comparison.ladders:
        law = configs[ladder.cases[0]]["contact.law"]["value"]
        by_law.setdefault(law, []).append(ladder)
    converged = sorted(law for law, ladders in by_law.items() if all(lad.recommended_step for lad in ladders))
    assert converged == sorted(coverage.laws)
    steps = [lad.recommended_step for law in coverage.laws for lad in by_law[law]]
    assert min(steps) == pytest.approx(coverage.max_step)
    speeds = {configs[lad.cases[0]]["drive.velocity"]["value"] for law in coverage.laws for lad in by_law[law]}
    assert (min(speeds), max(speeds)) == (coverage.min_velocity, coverage.max_velocity)
    heights = {configs[lad.cases[0]]["weld.height"]["value"] for law in coverage.laws for lad in by_law[law]}
    assert max(heights) == pytest.approx(coverage.max_weld_height)


def test_run_outside_the_coverage_warns_in_the_summary(tmp_path, caplog, studies_dir):
    from pig_exudyn.cli import main

    out = tmp_path / "kelvin"
    code = main(
        [
            "run",
            str(studies_dir / "paper_velocity.yaml"),
            "--out",
            str(out),
            "--no-progress",
            "--set",
            "contact.law=kelvin",
            "--set",
            "solver.end_time=0.01 s",
            "--case",
            "velocity-1.5m_s",
        ]
    )
    assert code == 0
    (case,) = json.loads((out / "summary.json").read_text())["cases"]
    assert any(w.startswith("contact.law: kelvin was not shown converged") for w in case["warnings"])
    assert "outside the step-convergence coverage" in caplog.text
