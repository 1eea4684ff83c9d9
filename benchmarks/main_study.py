"""What the user waits for: the README's main study from the command to the prompt, phase by phase.

Runs, each in a fresh process and a fresh result folder, measured in one run:

1. the interpreter alone (``python -c pass``) and ``import pig_exudyn.cli`` (the command's start-up);
2. the README's main study as the README gives it (``pig-exudyn run studies/paper_velocity.yaml
   --jobs 2``, 3 cases of 1 s, the report included);
3. the same with ``--no-report`` (start-up, validation, the cases in their worker processes, the
   tables), and ``pig-exudyn report`` on that folder (analysis, figures, HTML, the first-screen picture),
   with its figures drawn in parallel processes (the default) and one by one;
4. per case, the dynamic solve (``wall_time_s`` of ``summary.json``) against the case's share of 3.

Prints one Markdown table with each phase's seconds and its share of 2; the target (issue: the main
study within 15 s) is printed beside it. The machine is shared: every command runs ``--repeat`` times
in turn and the fastest is kept; compare the shares within one run, not seconds across runs.

    python benchmarks/main_study.py [--repeat 2] [--jobs 2]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "studies" / "paper_velocity.yaml"
TARGET_S = 15.0  #: [s] the README's main study from the command to the prompt (issue 19)
#: ``pig-exudyn report`` with one figure process (report.plots.FigureWriter draws in this one)
SERIAL_REPORT = (
    "import sys; import pig_exudyn.report.plots as p; p.MAX_FIGURE_WORKERS = 1; "
    "from pig_exudyn.cli import main; sys.exit(main(['report', sys.argv[1]]))"
)


def _timed(command: list[str]) -> float:
    """Wall seconds of ``command`` run to its end (it must succeed)."""
    start = time.perf_counter()
    subprocess.run(command, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def _fastest(commands: dict[str, callable], repeat: int) -> dict[str, float]:
    """Each named command's shortest wall time over ``repeat`` interleaved rounds."""
    best = {name: float("inf") for name in commands}
    for _ in range(repeat):
        for name, run in commands.items():
            best[name] = min(best[name], run())
    return best


def measure(repeat: int, jobs: int) -> tuple[dict[str, float], list[float]]:
    """Phase -> fastest wall seconds, and the cases' solve seconds of the last ``--no-report`` run."""
    tmp = Path(tempfile.mkdtemp(prefix="main_study_"))
    cli = [sys.executable, "-m", "pig_exudyn.cli"]
    run = [*cli, "run", str(STUDY), "--jobs", str(jobs), "--no-progress", "--force"]
    commands = {
        "interpreter": lambda: _timed([sys.executable, "-c", "pass"]),
        "import pig_exudyn.cli": lambda: _timed([sys.executable, "-c", "import pig_exudyn.cli"]),
        "main study (report included)": lambda: _timed([*run, "--out", str(tmp / "full")]),
        "cases and tables (--no-report)": lambda: _timed([*run, "--no-report", "--out", str(tmp / "cases")]),
        "report": lambda: _timed([*cli, "report", str(tmp / "cases")]),
        "report, figures drawn one by one": lambda: _timed([sys.executable, "-c", SERIAL_REPORT, str(tmp / "cases")]),
    }
    best = _fastest(commands, repeat)
    summary = json.loads((tmp / "cases" / "summary.json").read_text())
    return best, [c["wall_time_s"] for c in summary["cases"]]


def table(best: dict[str, float], solves: list[float], jobs: int) -> list[str]:
    """The Markdown table a reader reads."""
    total = best["main study (report included)"]
    lines = ["| phase | wall [s] | share of the main study |", "|---|---:|---:|"]
    for name, seconds in best.items():
        lines.append(f"| {name} | {seconds:.2f} | {seconds / total:.0%} |")
    lines.append(f"| solves of the 3 cases (sum over {jobs} workers) | {sum(solves):.2f} | - |")
    verdict = "met" if total <= TARGET_S else "not met"
    lines += ["", f"target: the main study within {TARGET_S:g} s: {verdict} ({total:.1f} s)"]
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    best, solves = measure(args.repeat, args.jobs)
    print("\n".join(table(best, solves, args.jobs)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
