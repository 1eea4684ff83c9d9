"""One rule for every command's --out: what may be replaced (and with --force only), whose folder it is.

No solve: the work each command would start is replaced by a stand-in, so a refusal is seen to come
before any work and to leave the folder as it was.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest
from helpers import write_study

from pig_exudyn.cli import main
from pig_exudyn.config.study import load_study
from pig_exudyn.errors import ConfigError
from pig_exudyn.workflows.study import ExecutorOptions, run_study

REPO = Path(__file__).resolve().parents[3]
STUDY = REPO / "studies" / "paper_velocity.yaml"
CALIBRATION = REPO / "studies" / "calibrate_table2.yaml"
FIDELITY = REPO / "studies" / "fidelity.yaml"
INLINE = ExecutorOptions("inline")


class WorkStarted(Exception):
    """Raised by a stand-in for a command's work: the folder check let the command start."""


@pytest.fixture
def no_work(monkeypatch):
    """Every command's work raises WorkStarted (modes of a case, the calibration, the fidelity page)."""
    import pig_exudyn.workflows.calibrate as calibrate
    import pig_exudyn.workflows.fidelity as fidelity
    import pig_exudyn.workflows.modes as modes

    def started(*args, **kwargs):
        raise WorkStarted

    monkeypatch.setattr(modes, "_case_modes", started)
    monkeypatch.setattr(calibrate, "calibrate", started)
    monkeypatch.setattr(fidelity, "screening_design", lambda spec: None)
    monkeypatch.setattr(fidelity, "write_fidelity_page", started)


def tree(folder: Path) -> dict[str, bytes | None]:
    """Every path under ``folder`` (and ``folder`` itself if a file) with its bytes (None for a folder)."""
    if folder.is_file():
        return {".": folder.read_bytes()}
    return {str(p.relative_to(folder)): None if p.is_dir() else p.read_bytes() for p in sorted(folder.rglob("*"))}


def ordinary_folder(tmp_path: Path) -> Path:
    folder = tmp_path / "P"
    (folder / "sub").mkdir(parents=True)
    (folder / "thesis.txt").write_text("x")
    return folder


def run_result(tmp_path: Path, fake_solve) -> Path:
    study = write_study(tmp_path, "beta", {"b1": 1.0, "b2": 1.5})
    run_study(load_study(study), tmp_path / "R", executor=INLINE, show_progress=False, report=False)
    return tmp_path / "R"


def command(name: str, out: Path, tmp_path: Path) -> list[str]:
    if name == "modes":
        return ["modes", str(STUDY), "--out", str(out), "--force", "--no-sliding"]
    if name == "calibrate":
        return ["calibrate", str(CALIBRATION), "--out", str(out), "--force", "--parameters-dir", str(tmp_path / "sets")]
    return ["fidelity", str(FIDELITY), "--out", str(out), "--force"]


def refused(capsys, argv: list[str], *fragments: str) -> str:
    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, (code, err)
    assert err[0].startswith("pig-exudyn: error: --out: "), err[0]
    for fragment in fragments:
        assert fragment in err[0], (fragment, err[0])
    return err[0]


# ---------------------------------------------------------------- 1: --force replaces only its own kind


def test_modes_force_into_an_ordinary_folder_is_refused_and_the_folder_kept(capsys, tmp_path, no_work):
    folder = ordinary_folder(tmp_path)
    before = tree(folder)
    refused(capsys, command("modes", folder, tmp_path), "not a result folder of pig-exudyn modes", "never replaced")
    assert tree(folder) == before


@pytest.mark.parametrize("name", ["modes", "calibrate", "fidelity"])
@pytest.mark.parametrize("target", ["ordinary folder", "file", "run result"])
def test_force_never_replaces_what_the_command_did_not_write(capsys, tmp_path, no_work, fake_solve, name, target):
    if target == "ordinary folder":
        out = ordinary_folder(tmp_path)
    elif target == "file":
        out = tmp_path / "notes.txt"
        out.write_text("mine")
    else:
        out = run_result(tmp_path, fake_solve)
    before = tree(out)
    fragment = {"ordinary folder": "never replaced", "file": "is a file", "run result": "of pig-exudyn run"}[target]
    refused(capsys, command(name, out, tmp_path), fragment)
    assert tree(out) == before


def test_a_link_as_out_is_never_followed_nor_replaced(capsys, tmp_path, no_work):
    target = ordinary_folder(tmp_path)
    link = tmp_path / "link"
    link.symlink_to(target)
    before = tree(target)
    refused(capsys, command("modes", link, tmp_path), "symbolic link")
    assert link.is_symlink() and tree(target) == before


def test_another_commands_result_is_not_replaced(capsys, tmp_path, no_work):
    out = tmp_path / "cal"
    out.mkdir()
    (out / "calibration.json").write_text(json.dumps({"name": "paper_table2"}))
    refused(capsys, command("modes", out, tmp_path), "result folder of pig-exudyn calibrate, not of modes")
    assert tree(out) == {"calibration.json": b'{"name": "paper_table2"}'}


def test_force_replaces_an_empty_folder_and_the_same_studys_modes(tmp_path, monkeypatch):
    import pig_exudyn.workflows.modes as modes

    monkeypatch.setattr(
        modes, "_case_modes", lambda case, sliding: {"name": case.name, "status": "failed", "error": "-"}
    )
    out = tmp_path / "empty"
    out.mkdir()
    assert main(["modes", str(STUDY), "--out", str(out), "--force", "--no-sliding"]) == 1  # every case "failed"
    assert main(["modes", str(STUDY), "--out", str(out), "--no-sliding"]) == 2  # exists: needs --force
    (out / "left_by_hand.txt").write_text("x")
    assert main(["modes", str(STUDY), "--out", str(out), "--force", "--no-sliding"]) == 1
    assert json.loads((out / "modes.json").read_text())["study"] == "paper_velocity"
    assert not (out / "left_by_hand.txt").exists()  # the modes folder was replaced whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty"]  # no staging left beside it


# ---------------------------------------------------------------- 3: a folder belongs to its study


@pytest.mark.parametrize("flag", ["resume", "force"])
def test_another_study_does_not_take_over_a_result_folder(tmp_path, fake_solve, flag):
    out = run_result(tmp_path, fake_solve)
    before = tree(out)
    alpha = load_study(write_study(tmp_path, "alpha", {"a1": 1.0}))
    with pytest.raises(ConfigError, match="belongs to 'beta'.*not to 'alpha'"):
        run_study(alpha, out, executor=INLINE, show_progress=False, report=False, **{flag: True})
    assert tree(out) == before and fake_solve.calls == ["b1", "b2"]


def test_the_cli_names_both_studies_in_one_line(capsys, tmp_path, fake_solve):
    out = run_result(tmp_path, fake_solve)
    alpha = write_study(tmp_path, "alpha", {"a1": 1.0})
    line = refused(capsys, ["run", str(alpha), "--out", str(out), "--resume", "--no-progress"], "'beta'", "'alpha'")
    assert "b1" in line and "choose another --out" in line


def test_a_study_of_the_same_name_but_none_of_its_cases_is_another_study(tmp_path, fake_solve):
    out = run_result(tmp_path, fake_solve)
    other = tmp_path / "other"
    other.mkdir()
    beta = load_study(write_study(other, "beta", {"x1": 1.0}))
    with pytest.raises(ConfigError, match="belongs to 'beta' \\(cases b1, b2\\)"):
        run_study(beta, out, executor=INLINE, show_progress=False, report=False, resume=True)


def test_the_same_study_resumes_and_a_subset_of_its_cases_too(tmp_path, fake_solve):
    out = run_result(tmp_path, fake_solve)
    study = load_study(tmp_path / "beta.yaml")
    run_study(study, out, executor=INLINE, show_progress=False, report=False, resume=True)
    assert fake_solve.calls == ["b1", "b2"]  # both finished: nothing rerun
    one = load_study(tmp_path / "beta.yaml", {"body.mass": "3.5 kg"})
    one = dataclasses.replace(one, cases=one.cases[:1])
    run_study(one, out, executor=INLINE, show_progress=False, report=False, force=True)
    assert fake_solve.calls == ["b1", "b2", "b1"]


def test_modes_of_another_study_do_not_replace_a_modes_folder(capsys, tmp_path, no_work):
    out = tmp_path / "M"
    out.mkdir()
    record = {"study": "paper_com_position", "cases": [{"name": "com-0mm"}]}
    (out / "modes.json").write_text(json.dumps(record))
    refused(capsys, command("modes", out, tmp_path), "belongs to 'paper_com_position'", "not to 'paper_velocity'")
    assert json.loads((out / "modes.json").read_text()) == record
