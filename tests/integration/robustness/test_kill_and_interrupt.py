"""SIGKILL and SIGINT of ``pig-exudyn run``: no orphan process, no staging folder left unexplained, and
no existing result touched (defects 11 and 12 of the input-robustness issue).

The scene: a finished result folder of another study beside the one being run, and a run with a
few finished cases when the signal arrives. Afterwards every process the run started is gone, the
finished cases and the neighbour are byte- and mtime-identical, and the next ``--resume`` removes
(and says it removed) whatever unfinished work the signal left, then completes the study.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from helpers import wait_for

pytestmark = pytest.mark.slow  # killed and interrupted CLI runs in subprocesses

psutil = pytest.importorskip("psutil")


def write_study(folder: Path, name: str, count: int) -> Path:
    cases = "".join(f"  - {{name: c{i}, set: {{drive.velocity: {1 + 0.25 * i} m/s}}}}\n" for i in range(count))
    path = folder / f"{name}.yaml"
    path.write_text(
        textwrap.dedent(f"""\
        name: {name}
        parameters: paper
        solver: {{end_time: 0.01 s}}
        cases:
        """)
        + cases
    )
    return path


def command(study: Path, out: Path, *args: str) -> list[str]:
    return [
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
    ]


def default_sigint() -> None:
    """In the child before exec: SIGINT back to its default (Python then raises KeyboardInterrupt on it)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def finished(out: Path) -> list[str]:
    return sorted(p.parent.name for p in out.glob("*/case.json"))


def snapshot(folder: Path) -> dict[str, tuple[int, bytes]]:
    """Every file below ``folder`` (hidden ones aside): its mtime and bytes."""
    return {
        str(p.relative_to(folder)): (p.stat().st_mtime_ns, p.read_bytes())
        for p in sorted(folder.rglob("*"))
        if p.is_file() and not any(part.startswith(".") for part in p.relative_to(folder).parts)
    }


def descendants(pid: int) -> list:
    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def all_gone(processes: list) -> bool:
    for process in processes:
        try:
            if process.is_running() and process.status() != psutil.STATUS_ZOMBIE:
                return False
        except psutil.NoSuchProcess:
            continue
    return True


@pytest.fixture(scope="module")
def neighbour(tmp_path_factory):
    """A finished result folder of another study, next to the runs below: no signal may touch it."""
    folder = tmp_path_factory.mktemp("scene")
    out = folder / "neighbour"
    done = subprocess.run(
        command(write_study(folder, "neighbour", 1), out), capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    return folder, out, snapshot(out)


def interrupted_run(folder: Path, sig: int) -> tuple[Path, Path, list[str], dict, list, subprocess.Popen, str]:
    """Start a 5-case run, wait for two finished cases, send ``sig``; returns what the checks need."""
    study = write_study(folder, f"victim_{sig}", 5)
    out = folder / f"victim_{sig}"
    # a shell that started the tests in the background leaves SIGINT ignored, and Python keeps it so: the run
    # gets the default disposition back, as from a terminal, so that SIGINT means Ctrl-C
    proc = subprocess.Popen(
        command(study, out, "--jobs", "2"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )
    wait_for(lambda: len(finished(out)) >= 2, what="two finished cases")
    started = descendants(proc.pid)  # the case processes (and anything they started) at the signal
    kept = finished(out)
    before = {name: snapshot(out / name) for name in kept}
    proc.send_signal(sig)
    _, stderr = proc.communicate(timeout=120)
    return study, out, kept, before, started, proc, stderr


def resume_and_check(study: Path, out: Path, kept: list[str], before: dict) -> subprocess.CompletedProcess:
    resumed = subprocess.run(command(study, out, "--resume"), capture_output=True, text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    assert {name: snapshot(out / name) for name in kept} == before  # finished cases untouched
    data = json.loads((out / "summary.json").read_text())
    assert [c["name"] for c in data["cases"]] == [f"c{i}" for i in range(5)]
    assert {c["status"] for c in data["cases"]} == {"ok"}
    assert not (out / ".partial").exists() and not (out / ".pig-exudyn.lock").exists()
    return resumed


def test_sigkill_leaves_no_orphan_and_the_next_run_cleans_and_names_what_it_left(neighbour):
    folder, neighbour_out, neighbour_before = neighbour
    study, out, kept, before, started, proc, _ = interrupted_run(folder, signal.SIGKILL)
    assert proc.returncode == -signal.SIGKILL
    wait_for(lambda: all_gone(started), timeout=20, what="the killed run's processes to exit")
    assert not (out / "summary.json").exists()
    staged = list((out / ".partial").glob("*")) if (out / ".partial").exists() else []
    assert all(p.parent.name == ".partial" for p in staged)  # unfinished work only ever in .partial/
    resumed = resume_and_check(study, out, kept, before)
    if staged:
        assert f"removed {len(staged)} unfinished case(s) an earlier run left in {out}" in resumed.stderr
    assert snapshot(neighbour_out) == neighbour_before


def test_sigint_is_one_line_exit_130_no_orphan_no_staging_and_resumes(neighbour):
    folder, neighbour_out, neighbour_before = neighbour
    study, out, kept, before, started, proc, stderr = interrupted_run(folder, signal.SIGINT)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr
    last = stderr.strip().splitlines()[-1]
    assert last.startswith("pig-exudyn: interrupted") and "resume with: pig-exudyn run" in last
    assert sum("interrupted" in line for line in stderr.splitlines()) == 1
    wait_for(lambda: all_gone(started), timeout=20, what="the interrupted run's processes to exit")
    assert not (out / ".partial").exists() and not (out / ".pig-exudyn.lock").exists()
    assert set(finished(out)) >= set(kept)
    resume_and_check(study, out, kept, before)
    assert snapshot(neighbour_out) == neighbour_before
