"""Cases per minute of one study on 1 and 2 local workers and a 2-worker Dask LocalCluster, as ratios.

The same short cases (the paper case at several velocities, ``--end-time`` simulated) run three
times in one process: ``--executor local --jobs 1``, ``--jobs 2`` and ``--executor dask --jobs 2``,
each into a fresh result folder without a report (the tables are written, as in every run). Each
case is a fresh process, start-up included, exactly as ``pig-exudyn run`` runs it. Prints one
Markdown table; the scaling efficiency of n workers is rate(n) / (n x rate(1)), target >= 0.9.

The machine is shared: with ``--repeat N`` the three settings run N times in turn and each keeps
its shortest time (the run least disturbed by other work); compare the ratios of one run, not
seconds across runs.

    python benchmarks/executor_scaling.py [--cases 8] [--end-time 0.05] [--repeat 2]
"""

from __future__ import annotations

import argparse
import logging
import tempfile
import time
from pathlib import Path

from pig_exudyn.config.study import load_study
from pig_exudyn.workflows.executor import make_executor
from pig_exudyn.workflows.study import ExecutorOptions, run_study

SETTINGS = (("local", 1), ("local", 2), ("dask", 2))


def study_file(folder: Path, cases: int, end_time: float) -> Path:
    """A study of ``cases`` short runs of the paper case (velocities 1 to 3.5 m/s)."""
    lines = "".join(
        f"  - {{name: v{i:02d}, set: {{drive.velocity: {1 + 2.5 * i / max(1, cases - 1):.4f} m/s}}}}\n"
        for i in range(cases)
    )
    path = folder / "scaling.yaml"
    path.write_text(f"name: scaling\nparameters: paper\nsolver: {{end_time: {end_time} s}}\ncases:\n{lines}")
    return path


def measure(study, folder: Path, kind: str, jobs: int) -> float:
    """Wall time [s] of the whole study on one executor (the executor's start-up included)."""
    start = time.perf_counter()
    summary = run_study(study, folder, executor=ExecutorOptions(kind, jobs), show_progress=False, report=False)
    elapsed = time.perf_counter() - start
    failed = [c.name for c in summary.cases if not c.ok]
    if failed:
        raise SystemExit(f"cases failed on {kind} x{jobs}: {', '.join(failed)}")
    return elapsed


def overhead(kind: str, jobs: int) -> float:
    """Wall time [s] to start and stop the executor alone (a Dask cluster's start-up)."""
    start = time.perf_counter()
    make_executor(kind, jobs).shutdown()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=8, help="cases in the study")
    parser.add_argument("--end-time", type=float, default=0.05, help="simulated time per case [s]")
    parser.add_argument("--repeat", type=int, default=1, help="rounds of the three settings; the shortest counts")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    with tempfile.TemporaryDirectory() as tmp:
        study = load_study(study_file(Path(tmp), args.cases, args.end_time))
        times = {setting: float("inf") for setting in SETTINGS}
        fixed = {setting: min(overhead(*setting) for _ in range(args.repeat)) for setting in SETTINGS}
        for round_ in range(args.repeat):
            for kind, jobs in SETTINGS:
                elapsed = measure(study, Path(tmp) / f"{kind}{jobs}-{round_}", kind, jobs)
                times[(kind, jobs)] = min(times[(kind, jobs)], elapsed)
    rate1 = args.cases / times[("local", 1)] * 60
    print(
        f"{args.cases} cases of the paper case, {args.end_time:g} s simulated each, one process per case, "
        f"shortest of {args.repeat} round(s)\n"
    )
    net1 = args.cases / (times[("local", 1)] - fixed[("local", 1)]) * 60
    print(
        "| executor | workers | wall time [s] | cases/min | vs local x1 | scaling efficiency "
        "| executor start+stop [s] | efficiency without it |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for (kind, jobs), elapsed in times.items():
        rate = args.cases / elapsed * 60
        net = args.cases / (elapsed - fixed[(kind, jobs)]) * 60
        print(
            f"| {kind} | {jobs} | {elapsed:.1f} | {rate:.1f} | {rate / rate1:.2f} | {rate / (jobs * rate1):.2f} "
            f"| {fixed[(kind, jobs)]:.1f} | {net / (jobs * net1):.2f} |"
        )


if __name__ == "__main__":
    main()
