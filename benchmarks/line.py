"""A whole line at two scales: what one line case costs, measured in one run, and the 100 km estimate.

Prints, for one line case of a line study (default: ``studies/line_gas_1km.yaml``, its 5 MPa case):

1. the case from an empty folder (nothing cached): wall seconds from process start to its
   ``line_summary.json`` (``pig-exudyn run --case``), and the stages' seconds from its ``timing``
   (passage table, reduced line over every round, passages, the convergence checks);
2. the same command with ``--resume`` (every passage kept): what a rerun costs;
3. per passage: the mean solve seconds (``summary.json``) and the executor's seconds per passage
   (the passage stage over the passages it ran, times the jobs);
4. the reduced line alone at the case's grid and at a line ten times longer with cells ten times
   longer (the same cell count): their steps and seconds;
5. the estimate of a 100 km line (about 8,200 girth welds): every weld's passage on a Dask cluster
   of ``--workers`` workers at the measured seconds per passage, plus the passage table and the
   reduced line at the measured cost of the same cell count.

The machine is shared: compare ratios within one run, not seconds across runs.

    python benchmarks/line.py [--study studies/line_gas_1km.yaml] [--case pressure-5MPa] [--jobs 2] [--workers 32]
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from pig_exudyn.config.study import load_study
from pig_exudyn.workflows.line import PassageTable, _reduced_line
from pig_exudyn.workflows.line_passages import line_points

WELDS_PER_KM = 1000.0 / 12.2  #: a 12.2 m joint


def run(command: list[str]) -> float:
    """Wall seconds of a command from process start to its exit (it must succeed)."""
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def passage_seconds(folder: Path) -> tuple[int, float]:
    """The passages a case folder's ``passages/summary.json`` holds and their mean solve seconds."""
    cases = json.loads((folder / "passages" / "summary.json").read_text())["cases"]
    times = [c["wall_time_s"] for c in cases if c.get("status") == "ok"]
    return len(times), sum(times) / max(len(times), 1)


def reduced_line_cost(study_path: Path, case: str, scale: float) -> tuple[int, float]:
    """The reduced line of ``case`` on a line ``scale`` times longer with cells ``scale`` times longer:
    its steps and wall seconds (the passages' work from a law of no work: the cost is the stepping's)."""
    study = load_study(study_path, cases=[case])
    spec = study.line
    spec = replace(spec, length=scale * spec.length, cell_length=scale * spec.cell_length, features=())
    config = study.cases[0].config
    points = line_points(spec, config)
    start = time.perf_counter()
    table = PassageTable((), {}, {}, 70.0)  # the paper PIG's ~70 N steady friction; no rows are read
    history = _reduced_line(config, spec, points, lambda window, speed: (0.0, 0.0), table)
    return history.steps, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", type=Path, default=Path("studies/line_gas_1km.yaml"))
    parser.add_argument("--case", default="pressure-5MPa")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--workers", type=int, default=32, help="Dask workers of the 100 km estimate")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "line"
        base = [sys.executable, "-m", "pig_exudyn.cli", "run", str(args.study), "--case", args.case, "--out", str(out)]
        base += ["--jobs", str(args.jobs), "--no-progress", "--no-report"]
        fresh = run(base)
        folder = out / args.case
        summary = json.loads((folder / "line_summary.json").read_text())  # the fresh run's stages
        count, solve = passage_seconds(folder)
        again = run([*base, "--resume"])
    timing = summary["timing"]
    per_passage = timing["passages_s"] * args.jobs / max(count, 1)
    print(
        f"line case {args.case} of {args.study}: {summary['length_m'] / 1e3:g} km, {len(summary['features'])} features"
    )
    print(f"1. fresh: {fresh:.1f} s wall (target <= 300 s: {'met' if fresh <= 300.0 else 'NOT met'})")
    for stage in ("passage_table_s", "reduced_line_s", "passages_s", "checks_s"):
        print(f"   {stage[:-2]:>14}: {timing.get(stage, math.nan):7.1f} s")
    print(f"2. --resume (every passage kept): {again:.1f} s wall, {again / fresh:.2f} of the fresh run")
    print(
        f"3. {count} passages: solve {solve:.2f} s each, {per_passage:.2f} s each on the executor (x{args.jobs} jobs)"
    )
    steps_1, seconds_1 = reduced_line_cost(args.study, args.case, 1.0)
    steps_10, seconds_10 = reduced_line_cost(args.study, args.case, 10.0)
    print(f"4. reduced line: {steps_1} steps in {seconds_1:.1f} s; ten times longer, cells ten times longer: "
          f"{steps_10} steps in {seconds_10:.1f} s (ratio {seconds_10 / seconds_1:.2f})")  # fmt: skip
    welds = 100.0 * WELDS_PER_KM
    cell = load_study(args.study, cases=[args.case]).line.cell_length * 100e3 / summary["length_m"]
    passages = welds * per_passage / args.workers
    reduced = 3.0 * seconds_1  # the rounds and the grid check at the same cell count
    print(f"5. 100 km (~{welds:,.0f} welds) on {args.workers} Dask workers: passages {passages / 60:.1f} min "
          f"+ table {timing['passage_table_s'] * args.jobs / args.workers / 60:.1f} min "
          f"+ reduced line ~{reduced / 60:.1f} min (cells of {cell:g} m: check their convergence)")  # fmt: skip


if __name__ == "__main__":
    main()
