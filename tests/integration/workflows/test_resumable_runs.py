"""Studies that survive: a killed worker, a killed or interrupted run, a hung case, two runs at once; local = Dask."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from helpers import wait_for

from pig_exudyn.config.study import load_study
from pig_exudyn.workflows.study import ExecutorOptions, run_study

pytestmark = pytest.mark.slow  # studies run, killed and resumed in subprocesses

psutil = pytest.importorskip("psutil")

WORKER = "pig_exudyn.workflows.worker_process"


def study_file(folder: Path, names: list[str], end_time: str = "0.01 s", extra: dict[str, str] | None = None) -> Path:
    """A study of explicit cases at a few velocities (short runs: the weld is never reached)."""
    extra = extra or {}
    cases = "".join(
        f"  - {{name: {n}, set: {{drive.velocity: {1 + 0.25 * i} m/s{extra.get(n, '')}}}}}\n"
        for i, n in enumerate(names)
    )
    path = folder / "short.yaml"
    path.write_text(
        textwrap.dedent(f"""\
        name: short
        parameters: paper
        solver: {{end_time: {end_time}}}
        cases:
        """)
        + cases
    )
    return path


def default_sigint() -> None:
    """In the child before exec: SIGINT back to its default. A shell that started the tests in the
    background leaves it ignored, and Python keeps it so; from a terminal it is the default anyway."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def start_run(study: Path, out: Path, *args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pig_exudyn.cli",
            "run",
            str(study),
            "--out",
            str(out),
            "--no-progress",
            "--no-report",
            *args,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )


def finished(out: Path) -> list[str]:
    return sorted(p.parent.name for p in out.glob("*/case.json"))


def snapshot(out: Path, cases: list[str]) -> dict[str, tuple[int, bytes]]:
    return {
        str(p.relative_to(out)): (p.stat().st_mtime_ns, p.read_bytes())
        for case in cases
        for p in sorted((out / case).iterdir())
    }


def worker_processes(pid: int) -> list:
    try:
        children = psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    return [c for c in children if _is_worker(c)]


def _is_worker(process) -> bool:
    try:
        return WORKER in " ".join(process.cmdline())
    except (psutil.NoSuchProcess, psutil.ZombieProcess, psutil.AccessDenied):
        return False


def gone(processes: list) -> bool:
    for process in processes:
        try:
            if process.status() != psutil.STATUS_ZOMBIE:
                return False
        except psutil.NoSuchProcess:
            continue
    return True


# ---------------------------------------------------------------- local and Dask


def test_local_and_dask_local_cluster_give_identical_summaries(studies_dir, tmp_path):
    pytest.importorskip("distributed")
    study = load_study(studies_dir / "paper_velocity.yaml", {"solver.end_time": "0.01 s"})
    local = run_study(
        study, tmp_path / "local", executor=ExecutorOptions("local", 2), show_progress=False, report=False
    )
    dask = run_study(study, tmp_path / "dask", executor=ExecutorOptions("dask", 2), show_progress=False, report=False)

    def comparable(summary):
        data = summary.to_dict()
        for key in ("created", "wall_time_s"):
            data.pop(key)
        for case in data["cases"]:
            case.pop("wall_time_s")
        return data

    assert comparable(local) == comparable(dask)
    assert [c.status for c in dask.cases] == ["ok"] * 3
    # 0.01 s ends long before the weld: each case says so in its summary entry
    assert all(any("no disc reaches the weld" in w for w in c.extra["warnings"]) for c in local.cases)


# ---------------------------------------------------------------- a killed worker, a hung case


def test_a_worker_killed_mid_case_fails_that_case_and_the_rest_complete(tmp_path):
    names = ["first", "second", "third"]
    out = tmp_path / "out"
    run = start_run(study_file(tmp_path, names, "0.3 s"), out, "--jobs", "1")
    wait_for(lambda: list(out.glob(".partial/first-*/config.json")), what="the first case to start")
    wait_for(lambda: worker_processes(run.pid), what="the first case's process")
    victims = worker_processes(run.pid)
    for victim in victims:
        victim.kill()  # SIGKILL: what the out-of-memory killer does
    _, stderr = run.communicate(timeout=300)
    assert run.returncode == 1, stderr
    summary = json.loads((out / "summary.json").read_text())
    status = {c["name"]: (c["status"], c["error"]) for c in summary["cases"]}
    assert status["second"] == ("ok", None) and status["third"] == ("ok", None)
    assert status["first"][0] == "failed" and "SIGKILL" in status["first"][1]
    assert (out / "first" / "config.json").is_file() and (out / "first" / "case.json").is_file()
    assert "Traceback" not in stderr and "BrokenProcessPool" not in stderr


def test_case_timeout_fails_that_case_only(tmp_path):
    # "hangs" asks for 3 million fixed fine steps: minutes of work on any machine, far beyond the 20 s limit
    out = tmp_path / "out"
    hangs = ", solver.end_time: 30 s, solver.schedule: fixed, solver.step: 1e-5 s"
    study = study_file(tmp_path, ["quick", "hangs"], extra={"hangs": hangs})
    run = start_run(study, out, "--jobs", "2", "--case-timeout", "20")
    _, stderr = run.communicate(timeout=300)
    assert run.returncode == 1, stderr
    status = {c["name"]: (c["status"], c["error"]) for c in json.loads((out / "summary.json").read_text())["cases"]}
    assert status["quick"] == ("ok", None)
    assert status["hangs"][0] == "failed" and "time limit of 20 s" in status["hangs"][1]
    assert "pig-exudyn: case hangs failed: killed after the time limit of 20 s" in stderr


# ---------------------------------------------------------------- a killed run, resumed; two runs at once


def test_sigkill_of_the_run_then_resume_redoes_no_finished_case(tmp_path, capsys):
    names = ["c1", "c2", "c3", "c4", "c5"]
    out = tmp_path / "out"
    study = study_file(tmp_path, names)
    started = time.monotonic()
    run = start_run(study, out, "--jobs", "1")
    wait_for(lambda: (out / ".pig-exudyn.lock").exists(), what="the lock")
    second = subprocess.run(
        [sys.executable, "-m", "pig_exudyn.cli", "run", str(study), "--out", str(out), "--resume", "--no-progress"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert second.returncode == 2 and f"another run (PID {run.pid}" in second.stderr
    assert len(second.stderr.strip().splitlines()) == 1
    wait_for(lambda: len(finished(out)) >= 2, what="two finished cases")
    workers = worker_processes(run.pid)
    kept = finished(out)
    before = snapshot(out, kept)
    run.send_signal(signal.SIGKILL)
    run.wait()
    killed_after = time.monotonic() - started
    wait_for(lambda: gone(workers), timeout=15, what="the orphaned case process to exit")
    assert not (out / "summary.json").exists()
    assert set(finished(out)) >= set(kept)

    started = time.monotonic()
    resumed = subprocess.run(
        [
            sys.executable,
            "-m",
            "pig_exudyn.cli",
            "run",
            str(study),
            "--out",
            str(out),
            "--resume",
            "--no-progress",
            "--no-report",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    resume_time = time.monotonic() - started
    assert resumed.returncode == 0, resumed.stderr
    assert "taking over the lock of a run that is gone" in resumed.stderr
    done_before = len(finished(out)) - resumed.stderr.count(": ok")
    assert f"{done_before} of 5 case(s) already finished, running {5 - done_before}" in resumed.stderr
    assert snapshot(out, kept) == before  # every earlier finished case untouched: content and mtime
    summary = json.loads((out / "summary.json").read_text())
    assert [c["name"] for c in summary["cases"]] == names and {c["status"] for c in summary["cases"]} == {"ok"}
    assert not (out / ".partial").exists() and not (out / ".pig-exudyn.lock").exists()
    with capsys.disabled():
        print(
            f"\n[resume timings] killed after {killed_after:.1f} s with {len(kept)} of 5 cases finished; "
            f"--resume ran {5 - done_before} case(s) in {resume_time:.1f} s"
        )


def test_ctrl_c_stops_cleanly_with_one_line_and_the_folder_resumes(tmp_path):
    names = ["c1", "c2", "c3", "c4"]
    out = tmp_path / "out"
    study = study_file(tmp_path, names)
    run = start_run(study, out, "--jobs", "1", "--set", "solver.output_step=0 s")
    wait_for(lambda: len(finished(out)) >= 1, what="a finished case")
    kept = finished(out)
    before = snapshot(out, kept)
    workers = worker_processes(run.pid)
    run.send_signal(signal.SIGINT)
    _, stderr = run.communicate(timeout=60)
    assert run.returncode == 130
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr
    lines = [line for line in stderr.splitlines() if "interrupted" in line]
    assert len(lines) == 1 and lines[0] == stderr.strip().splitlines()[-1]
    assert "resume with: pig-exudyn run" in lines[0] and "--resume" in lines[0]
    assert "--set 'solver.output_step=0 s'" in lines[0]
    wait_for(lambda: gone(workers), timeout=15, what="the case process to stop")
    assert not (out / ".partial").exists() and not (out / ".pig-exudyn.lock").exists()
    command = lines[0].split("resume with: ", 1)[1]
    assert command.startswith("pig-exudyn run ")
    argv = __import__("shlex").split(command)[2:]
    resumed = subprocess.run(
        [sys.executable, "-m", "pig_exudyn.cli", "run", *argv],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ},
    )
    assert resumed.returncode == 0, resumed.stderr
    assert snapshot(out, kept) == before
    assert {c["status"] for c in json.loads((out / "summary.json").read_text())["cases"]} == {"ok"}
