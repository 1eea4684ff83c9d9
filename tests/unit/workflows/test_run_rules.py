"""What `run` refuses before any case runs: folders it may not use, contradictory options; Ctrl-C in one line."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from pig_exudyn import cli
from pig_exudyn.cli import main, resume_command

STUDY = Path(__file__).resolve().parents[3] / "studies" / "paper_velocity.yaml"


def run(capsys, *args) -> tuple[int, list[str]]:
    code = main(["run", str(STUDY), "--no-progress", *map(str, args)])
    return code, capsys.readouterr().err.strip().splitlines()


def one_line(code: int, err: list[str], *fragments: str) -> None:
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("pig-exudyn: error: --out: ") or err[0].startswith("pig-exudyn: error: --")
    for fragment in fragments:
        assert fragment in err[0], (fragment, err[0])


def test_out_dot_with_force_in_a_folder_that_is_not_a_result_is_refused(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "my_work.txt").write_text("mine")
    code, err = run(capsys, "--out", ".", "--force")
    one_line(code, err, "not a result folder", "never replaced")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my_work.txt"]


def test_out_a_file_with_force_is_refused_and_the_file_kept(capsys, tmp_path):
    target = tmp_path / "afile.txt"
    target.write_text("text")
    code, err = run(capsys, "--out", target, "--force")
    one_line(code, err, "is a file")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile.txt"] and target.read_text() == "text"


def test_out_below_a_file_is_one_line(capsys, tmp_path):
    (tmp_path / "afile.txt").write_text("text")
    code, err = run(capsys, "--out", tmp_path / "afile.txt" / "sub")
    one_line(code, err, "cannot write the result folder")


@pytest.mark.parametrize(
    "args, key, fragment",
    [
        (["--resume", "--force"], "--force", "not both"),
        (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler", "--executor dask"),
        (["--case-timeout", "0"], "--case-timeout", "must be > 0"),
        (["--executor", "threads"], "--executor", "invalid choice"),
        (["--connect-timeout", "5"], "--connect-timeout", "--executor dask"),
        (["--executor", "dask", "--worker-timeout", "0"], "--worker-timeout", "out of range"),
        (["--executor", "dask", "--connect-timeout", "nan"], "--connect-timeout", "out of range"),
    ],
)
def test_contradictory_or_bad_options(capsys, tmp_path, args, key, fragment):
    code = main(["run", str(STUDY), "--no-progress", "--out", str(tmp_path / "out"), *args])
    err = capsys.readouterr().err
    assert code == 2 and key in err and fragment in err
    assert not (tmp_path / "out" / "summary.json").exists()


def test_ctrl_c_anywhere_is_one_line_and_exit_130(capsys, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "load_study", interrupted)
    assert main(["validate", str(STUDY)]) == 130
    assert capsys.readouterr().err.strip().splitlines() == ["pig-exudyn: interrupted"]


def test_the_resume_command_repeats_what_decides_the_cases():
    args = argparse.Namespace(
        study=Path("studies/my study.yaml"),
        overrides=["solver.end_time=0.1 s"],
        cases=["a"],
        solution=True,
        no_report=False,
        jobs=2,
        executor="dask",
        scheduler=None,
        case_timeout=30.0,
        connect_timeout=None,
        worker_timeout=120.0,
    )
    assert resume_command(args, Path("out dir")) == (
        "pig-exudyn run 'studies/my study.yaml' --out 'out dir' --resume --set 'solver.end_time=0.1 s' --case a "
        "--solution --jobs 2 --executor dask --case-timeout 30 --worker-timeout 120"
    )
