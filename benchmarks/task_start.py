"""What a case's process costs to start: forked from the warm server against a fresh interpreter.

The same short cases (the paper case, ``--end-time`` simulated) run one after the other on one local
worker, first with every process forked from the executor's warm server
(:mod:`pig_exudyn.workflows.fork_server`), then each in a fresh interpreter (``warm=False``), in
turn ``--repeat`` times; each setting keeps its shortest mean (the run least disturbed by other
work). Prints the seconds per case of both, their difference (what the start-up of a fresh
interpreter costs a case) and their ratio.

The machine is shared: compare the ratio of one run, not seconds across runs.

    python benchmarks/task_start.py [--cases 4] [--end-time 0.05] [--repeat 2]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from pig_exudyn.config.study import load_study
from pig_exudyn.workflows.executor import LocalExecutor
from pig_exudyn.workflows.study import run_case_to_folder

STUDY = Path(__file__).resolve().parents[1] / "studies" / "paper_velocity.yaml"


def seconds_per_case(cases, folder: Path, warm: bool) -> float:
    """Mean wall seconds per case, the cases one after the other (the server's own start left out)."""
    with LocalExecutor(jobs=1, warm=warm) as pool:
        first = cases[0]  # starts the server (warm) and the disk caches, outside the timing
        start = str(folder / "start")
        pool.submit(run_case_to_folder, first.name, first.config, first.value_sources(), {}, start).result()
        started = time.perf_counter()
        for index, case in enumerate(cases):
            target = str(folder / f"{'warm' if warm else 'fresh'}-{index}-{case.name}")
            pool.submit(run_case_to_folder, case.name, case.config, case.value_sources(), {}, target).result()
        return (time.perf_counter() - started) / len(cases)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=4)
    parser.add_argument("--end-time", type=float, default=0.05, help="[s] simulated per case")
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args()
    study = load_study(STUDY, {"solver.end_time": f"{args.end_time} s"})
    cases = (list(study.cases) * args.cases)[: args.cases]
    best = {True: float("inf"), False: float("inf")}
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(args.repeat):
            for warm in (True, False):
                best[warm] = min(best[warm], seconds_per_case(cases, Path(folder), warm))
    print(f"{args.cases} cases of {STUDY.name}, {args.end_time:g} s simulated each, one worker, best of {args.repeat}")
    print(f"  forked from the warm server: {best[True]:.2f} s per case")
    print(f"  fresh interpreter:           {best[False]:.2f} s per case")
    print(f"  start-up saved: {best[False] - best[True]:.2f} s per case; ratio {best[True] / best[False]:.2f}")


if __name__ == "__main__":
    main()
