"""`run --resume` keeps a finished case only when it is intact and is the same case; it says what it redoes.

No solve (the ``fake_solve`` fixture, which writes a stand-in series; the case files are held by their
digests, not parsed). Issue 21 items 11 (a truncated series was trusted: "2 of 2 already finished",
then the report failed) and 12 (``--resume`` without the original ``--solution`` ran every case again
and deleted their solution files).
"""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path

import pytest
from helpers import write_study

from pig_exudyn.cli import main
from pig_exudyn.config.study import load_study

VELOCITIES = {"a1": 1.5, "a2": 2.0}  # inside the step-convergence coverage: no warning lines


@pytest.fixture
def solve(fake_solve, monkeypatch):
    """``fake_solve`` that also writes a solution file when the case asks for one."""
    import pig_exudyn.workflows.study as workflow

    inner = workflow.run_case_to_folder

    def with_solution(name, config, sources, overrides, folder, **kwargs):
        entry = inner(name, config, sources, overrides, folder, **kwargs)
        if config.output.solution_file:
            (Path(folder) / "solution.sol").write_bytes(f"solution of {name}".encode())
        return entry

    monkeypatch.setattr(workflow, "run_case_to_folder", with_solution)
    return fake_solve


@pytest.fixture
def run(tmp_path, caplog):
    """``run(*args)``: the CLI's run of a two-case study into RES; returns its exit code and what it logged."""

    def run_cli(*args: str) -> tuple[int, str]:
        study = write_study(tmp_path, "alpha", VELOCITIES)
        caplog.clear()
        with caplog.at_level(logging.INFO, logger="pig_exudyn"):
            code = main(["run", str(study), "--out", str(tmp_path / "RES"), "--no-progress", "--no-report", *args])
        return code, caplog.text

    return run_cli


def test_a_resume_without_the_solution_flag_keeps_every_case_and_its_solution_file(tmp_path, run, solve):
    assert run("--solution")[0] == 0
    files = {c: (tmp_path / "RES" / c / "solution.sol").read_bytes() for c in VELOCITIES}
    solve.calls.clear()
    code, err = run("--resume")
    assert code == 0 and solve.calls == [] and "run again" not in err
    assert {c: (tmp_path / "RES" / c / "solution.sol").read_bytes() for c in VELOCITIES} == files


def test_a_resume_asking_for_solution_files_runs_the_cases_without_one_again_and_says_so(tmp_path, run, solve):
    assert run()[0] == 0
    solve.calls.clear()
    code, err = run("--resume", "--solution")
    assert code == 0 and solve.calls == list(VELOCITIES)
    assert "2 finished case(s) run again: they have no solution.sol (--solution asks for one): a1, a2" in err
    assert all((tmp_path / "RES" / c / "solution.sol").is_file() for c in VELOCITIES)


def test_a_resume_runs_the_damaged_case_again_naming_its_file(tmp_path, run, solve):
    assert run()[0] == 0
    series = tmp_path / "RES" / "a2" / "timeseries.parquet"
    series.write_bytes(series.read_bytes()[:-5])  # truncated
    solve.calls.clear()
    code, err = run("--resume")
    assert code == 0 and solve.calls == ["a2"]
    assert "case a2 is damaged: timeseries.parquet has" in err and "1 of 2 case(s) already finished" in err


def test_the_solution_output_is_no_part_of_the_hash_and_the_hash_without_it_is_unchanged(tmp_path):
    cases = load_study(write_study(tmp_path, "alpha", VELOCITIES)).cases
    config = cases[0].config
    with_solution = config.replace(**{"output.solution_file": True, "output.solution_write_period": 1e-3})
    assert with_solution.config_hash() == config.config_hash()
    assert cases[1].config.config_hash() != config.config_hash()  # a result-changing key still counts

    def hash_before(cfg) -> str:  # PigConfig.config_hash as it was before (pig_exudyn 5983dc1)
        return hashlib.sha256(json.dumps(cfg.hashed_values(), sort_keys=True).encode()).hexdigest()[:16]

    assert config.config_hash() == hash_before(config)  # a case run without --solution keeps its hash
    solution_on = config.replace(**{"output.solution_file": True})
    assert config.matches_hash(hash_before(solution_on))  # an older folder run with --solution is resumed
    assert not config.matches_hash(hash_before(cases[1].config))


def test_the_resume_says_which_cases_changed_before_running_them(tmp_path, run, solve):
    assert run()[0] == 0
    solve.calls.clear()
    code, err = run("--resume", "--set", "solver.end_time=0.5 s")
    assert code == 0 and solve.calls == list(VELOCITIES)
    assert "2 finished case(s) run again: their configuration changed: a1, a2" in err
