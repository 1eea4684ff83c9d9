"""``pig-exudyn run`` as a hostile or careless user drives it: what the input-robustness issue demands.

Defects 5, 6, 10, 19, 21, 22 and 24 of the issue (the runner's), and 16 and 20 end to end (flags,
config.json sources, Exudyn's console). Every test runs the real command in a child process on
cases of 10 ms (the weld is never reached), so a case costs a few seconds.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from helpers import wait_for

pytestmark = pytest.mark.slow  # CLI runs in subprocesses, one per defect

psutil = pytest.importorskip("psutil")

REPO_ROOT = Path(__file__).resolve().parents[3]
WORKER = "pig_exudyn.workflows.worker_process"


def write_study(folder: Path, cases: dict[str, str], end_time: str = "0.01 s", name: str = "robust") -> Path:
    """A study of explicit cases, each with its own ``set`` (YAML flow text)."""
    lines = "".join(f"  - {{name: {n}, set: {{{s}}}}}\n" for n, s in cases.items())
    path = folder / f"{name}.yaml"
    path.write_text(
        textwrap.dedent(f"""\
        name: {name}
        parameters: paper
        solver: {{end_time: {end_time}}}
        cases:
        """)
        + lines
    )
    return path


def run(*args, cwd: Path | None = None, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pig_exudyn.cli", "run", *map(str, args), "--no-progress"],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
    )


def start(*args) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "pig_exudyn.cli", "run", *map(str, args), "--no-progress", "--no-report"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def summary(out: Path) -> dict:
    return json.loads((out / "summary.json").read_text())


def workers_of(pid: int, case: str | None = None) -> list:
    """The task processes under ``pid``; with ``case``, the one computing that case (its command line ends with it)."""
    try:
        children = psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    found = []
    for child in children:
        try:
            # a fresh interpreter's arguments, or a forked child's title (one string, padded with empty parts)
            line = " ".join(part for part in child.cmdline() if part)
            if WORKER in line and (case is None or line.endswith(" " + case)):
                found.append(child)
        except (psutil.NoSuchProcess, psutil.ZombieProcess, psutil.AccessDenied):
            continue
    return found


# ---------------------------------------------------------------- one result folder, end to end


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    """A study with an ok case and one whose preload fails, run once (report off: it is not the point here).

    The broken case is valid input (a stiff lip, 1e9 N/m, pressed 9 mm into the wall) whose rods fold back
    in the preload: 714 N at the tips against the hinges' stiffness."""
    folder = tmp_path_factory.mktemp("robust")
    study = write_study(
        folder, {"fine": "weld.height: 2 mm", "broken": "contact.stiffness: 1e9 N/m, disc.interference: 9 mm"}
    )
    out = folder / "out"
    done = run(study, "--out", out, "--no-report", "--set", "body.mass=3.14 kg")
    return study, out, done


def test_16_20_a_failing_solve_prints_no_exudyn_banner_and_one_line_per_case(first_run):
    _, out, done = first_run
    assert done.returncode == 1, done.stderr
    assert "SOLVER FAILED" not in done.stdout + done.stderr and "showHints" not in done.stdout + done.stderr
    assert done.stdout.strip().splitlines() == [
        f"robust: 0/2 case(s) ok, 1 flagged as unphysical (see flags in summary.json) -> {out}"
    ]
    assert any(line.startswith("pig-exudyn: case broken failed: preload") for line in done.stderr.splitlines())
    assert "Traceback" not in done.stderr


def test_16_22_the_summary_carries_flags_and_the_missed_weld(first_run):
    _, out, done = first_run
    fine = next(c for c in summary(out)["cases"] if c["name"] == "fine")
    assert fine["status"] == "ok"
    assert fine["flags"][0].startswith("few_samples: ")
    assert any(w.startswith("no disc reaches the weld") for w in fine["warnings"])
    assert fine["missed_weld"]["kind"] == "none" and fine["missed_weld"]["discs"] == ["front", "rear"]
    assert "pig-exudyn: flagged: case fine: few_samples" in done.stderr
    assert "pig-exudyn: warning: case fine: no disc reaches the weld before solver.end_time 0.01 s" in done.stderr


def test_20_config_json_names_the_layer_of_every_value(first_run):
    _, out, _ = first_run
    config = json.loads((out / "fine" / "config.json").read_text())
    assert config["weld.height"]["source"] == "study cases: '2 mm'"
    assert config["solver.end_time"]["source"] == "study solver: '0.01 s'"
    assert config["body.mass"]["source"] == "--set: '3.14 kg'"
    assert config["disc.segments"]["source"].startswith("Sec. 4.1")  # the parameter set's own source text
    assert not any("study/CLI override" in entry["source"] for entry in config.values())


def test_10_21_force_from_inside_the_result_folder_keeps_the_result_and_what_run_does_not_write(first_run):
    study, out, _ = first_run
    (out / "fine" / "weld_passage.gif").write_bytes(b"GIF89a committed animation")
    (out / "notes.md").write_text("my notes")
    done = run(study.resolve(), "--out", ".", "--force", cwd=out)
    assert done.returncode == 1, done.stderr  # the broken case fails again; the command itself works
    assert "Traceback" not in done.stderr
    assert (out / "fine" / "weld_passage.gif").read_bytes() == b"GIF89a committed animation"
    assert (out / "notes.md").read_text() == "my notes"
    assert {c["name"] for c in summary(out)["cases"]} == {"fine", "broken"}
    assert (out / "fine" / "timeseries.parquet").is_file() and (out / "report.md").is_file()
    assert not list(out.glob(".*old*")) and not (out / ".partial").exists()


# ---------------------------------------------------------------- folders run may not use


def test_19_force_never_replaces_a_folder_that_is_not_a_result(tmp_path):
    study = write_study(tmp_path, {"a": "weld.height: 2 mm"})
    mine = tmp_path / "thesis"
    mine.mkdir()
    (mine / "chapter1.tex").write_text("years of work")
    done = run(study, "--out", mine, "--force")
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
    assert "not a result folder" in done.stderr
    assert [p.name for p in mine.iterdir()] == ["chapter1.tex"]
    target = tmp_path / "afile.txt"
    target.write_text("text")
    done = run(study, "--out", target, "--force")
    assert done.returncode == 2 and "is a file" in done.stderr
    assert target.read_text() == "text" and sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["robust.yaml", "thesis", "afile.txt"]
    )


def test_24_the_readme_never_runs_into_the_checkout_results_with_force():
    readme = (REPO_ROOT / "README.md").read_text()
    commands = re.findall(r"pig-exudyn run [^\n`]*", readme)
    assert commands
    quick = next(c for c in commands if "studies/paper_velocity.yaml" in c and "--jobs" in c)
    target = quick.split("--out", 1)[1].split()[0] if "--out" in quick else ""
    assert target and not target.startswith(("results/", "./results/")), quick  # never the committed results/
    for command in commands:
        if "--force" in command and not command.startswith("pig-exudyn run STUDY"):
            assert "--out" in command, command


def test_24_a_run_without_out_does_not_touch_a_committed_result_folder(tmp_path):
    committed = tmp_path / "results" / "paper_velocity"
    committed.mkdir(parents=True)
    (committed / "summary.json").write_text('{"study": "paper_velocity", "cases": []}')
    (committed / "study.yaml").write_text("name: paper_velocity\n")
    before = {p.name: p.read_bytes() for p in committed.iterdir()}
    done = run(REPO_ROOT / "studies" / "paper_velocity.yaml", cwd=tmp_path)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
    assert "exists" in done.stderr and "--resume" in done.stderr
    assert {p.name: p.read_bytes() for p in committed.iterdir()} == before


# ---------------------------------------------------------------- two runs at once, a killed worker


def test_5_a_second_run_to_the_same_out_never_replaces_the_first(tmp_path):
    study = write_study(
        tmp_path, {"a": "drive.velocity: 1 m/s", "b": "drive.velocity: 1.5 m/s", "c": "drive.velocity: 2 m/s"}
    )
    out = tmp_path / "out"
    first = start(study, "--out", out, "--jobs", "1")
    wait_for(lambda: (out / ".pig-exudyn.lock").exists(), what="the first run's lock")
    second = run(study, "--out", out, "--no-report")
    assert second.returncode == 2 and len(second.stderr.strip().splitlines()) == 1, second.stderr
    assert "another run" in second.stderr or "exists" in second.stderr
    _, stderr = first.communicate(timeout=600)
    assert first.returncode == 0, stderr
    assert [c["name"] for c in summary(out)["cases"]] == ["a", "b", "c"]
    third = run(study, "--out", out, "--no-report")  # after it: still refused without --resume or --force
    assert third.returncode == 2 and "exists" in third.stderr


def test_6_a_killed_worker_fails_its_case_and_the_other_cases_still_run(tmp_path):
    study = write_study(
        tmp_path,
        {
            "victim": "solver.end_time: 0.3 s",
            "b": "drive.velocity: 1.5 m/s",
            "c": "drive.velocity: 2 m/s",
            "d": "drive.velocity: 2.5 m/s",
        },
    )
    out = tmp_path / "out"
    proc = start(study, "--out", out, "--jobs", "2")
    wait_for(
        lambda: list(out.glob(".partial/victim-*/config.json")) and workers_of(proc.pid, case="victim"),
        what="the victim's process",
    )
    workers_of(proc.pid, case="victim")[0].kill()  # SIGKILL, as the out-of-memory killer
    _, stderr = proc.communicate(timeout=600)
    status = {c["name"]: c["status"] for c in summary(out)["cases"]}
    assert proc.returncode == 1, stderr
    assert status["victim"] == "failed" and [status[n] for n in "bcd"] == ["ok", "ok", "ok"], status
    assert "BrokenProcessPool" not in stderr + json.dumps(summary(out)) and "Traceback" not in stderr
