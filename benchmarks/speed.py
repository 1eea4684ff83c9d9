"""Wall time per simulated second of the paper cases: today's build beside each speed lever.

Prints, measured in one run:

1. wall seconds per simulated second (dynamic solve; and the whole case: build, preload, solve,
   time series) at 1.5 / 2.5 / 3.5 m/s for
   (i) today's build: fixed 5e-5 s step, a Python contact user function per tip;
   (ii) the vectorised contact (all tips in one compiled call);
   (iii) + ``output.energy: false``;
   (iv) + the ``weld_windows`` step schedule with its coarse step everywhere outside the passages;
   (v) + its outer step before the first and after the last passage (the parameter set's schedule);
   as ratios to (i), with steps, Newton iterations per step and the largest peak deviation from (i);
2. the share of each part of a step in Exudyn's own timers for (i) and (iii) at 2.5 m/s;
3. single levers at 2.5 m/s: the per-step progress hook, ``sys.exudynFast`` (import-time, so both
   sides run in fresh subprocesses).

Each run simulates until the rear disc has left the bead (+ ~50 ms of ring-down): 0.45 / 0.29 /
0.22 s at 1.5 / 2.5 / 3.5 m/s, so every speed includes both passages. A 1 s case has more steady
sliding and tail, where the schedule saves most, so its gain is larger than shown here.

The machine is shared: every configuration runs ``--repeat`` times, interleaved, and the fastest is
kept; compare the ratios within one run, not seconds across runs.

    python benchmarks/speed.py [--repeat 2] [--speeds 1.5 2.5 3.5]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time

from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.simulate.preload import preloaded_system
from pig_exudyn.simulate.run import run_case
from pig_exudyn.simulate.schedule import fixed_segments
from pig_exudyn.simulate.solver import SteppedSolve, dynamic_settings

END_TIME = {1.5: 0.45, 2.5: 0.29, 3.5: 0.22}  #: [s] rear disc off the bead at ~0.40 / 0.24 / 0.17 s
TODAY = {"solver.schedule": "fixed", "solver.step": "5e-5 s", "contact.evaluation": "per_tip", "output.energy": True}
VARIANTS = [
    ("(i) today: per-tip Python, fixed 5e-5 s", {}),
    ("(ii) vectorised contact", {"contact.evaluation": "vectorised"}),
    ("(iii) + output.energy false", {"contact.evaluation": "vectorised", "output.energy": False}),
    (
        "(iv) + weld_windows, coarse step throughout",
        {
            "contact.evaluation": "vectorised",
            "output.energy": False,
            "solver.schedule": "weld_windows",
            "solver.outer_step": "2e-4 s",
        },
    ),
    (
        "(v) + outer step 1e-3 s (weld_windows as set)",
        {"contact.evaluation": "vectorised", "output.energy": False, "solver.schedule": "weld_windows"},
    ),
]
TIMERS = (
    "ODE2RHS",
    "reactionForces",
    "writeSolution",
    "newtonIncrement",
    "AERHS",
    "massMatrix",
    "totalJacobian",
    "factorization",
    "postNewton",
)


def case_config(velocity: float, overrides: dict) -> PigConfig:
    """The paper case at ``velocity`` [m/s], today's solver and contact settings, then ``overrides``."""
    run = {"drive.velocity": f"{velocity} m/s", "solver.end_time": f"{END_TIME[velocity]} s"}
    return resolve_config(load_parameter_set("paper"), TODAY, run, overrides)


def measure(cfg: PigConfig, progress=None) -> dict:
    """One case: solve and total wall time [s], total CPU time of this process [s], counters and peaks."""
    start, cpu = time.perf_counter(), time.process_time()
    result = run_case(cfg, progress=progress)
    total, cpu = time.perf_counter() - start, time.process_time() - cpu
    st = result.statistics
    return {
        "solve": st.wall_time_s,
        "total": total,
        "cpu": cpu,
        "steps": st.steps,
        "newton": st.newton_iterations,
        "peaks": case_metrics(result).peaks,
    }


def speed_table(speeds: list[float], repeat: int) -> None:
    best: dict[tuple, dict] = {}
    for _ in range(repeat):  # interleaved: load changes hit every configuration alike
        for v in speeds:
            for name, overrides in VARIANTS:
                m = measure(case_config(v, overrides))
                key = (v, name)
                kept = best.setdefault(key, m)
                for timing in ("solve", "total", "cpu"):  # the fastest of each, independently
                    kept[timing] = min(kept[timing], m[timing])
    print(
        f"\n1. Seconds per simulated second (fastest of {repeat} runs): wall of the dynamic solve, wall and CPU of "
        "the whole case (build, preload, solve, time series); ratios to (i)"
    )
    heads = "".join(f" {h:>6} {'ratio':>6}" for h in ("solve", "total", "CPU"))
    print(f"{'v [m/s]':>7}  {'variant':<46}{heads} {'steps':>6} {'Newton/step':>11} {'max peak dev':>12}")
    for v in speeds:
        ref = best[(v, VARIANTS[0][0])]
        for name, _ in VARIANTS:
            m = best[(v, name)]
            dev = max(abs(m["peaks"][k] / ref["peaks"][k] - 1.0) for k in ref["peaks"])
            cells = "".join(f" {m[t] / END_TIME[v]:>6.2f} {m[t] / ref[t]:>6.2f}" for t in ("solve", "total", "cpu"))
            counters = f"{m['steps']:>6d} {m['newton'] / m['steps']:>11.2f} {100 * dev:>11.4f}%"
            print(f"{v:>7.1f}  {name:<46}{cells} {counters}")


def timer_shares(velocity: float, overrides: dict) -> tuple[dict, float, int]:
    """Exudyn's step timers [s] of a fixed-step solve, the solve's wall time [s] and its steps."""
    cfg = case_config(velocity, overrides)
    system, _ = preloaded_system(cfg)
    settings = dynamic_settings(cfg)
    settings.show.computationTime = True  # switches the timers on; nothing is printed at verbose mode 0
    driver = SteppedSolve(system.mbs, cfg, settings)
    start = time.perf_counter()
    for segment in fixed_segments(cfg.solver.end_time, cfg.solver.step):
        driver.advance(segment)
    driver.finish()
    wall = time.perf_counter() - start
    timer = driver.solver.timer
    return {name: getattr(timer, name) for name in TIMERS}, wall, driver.statistics(wall).steps


def lever_share_table(velocity: float) -> None:
    print(f"\n2. Share of the solve in Exudyn's timers, {velocity} m/s, fixed 5e-5 s step [ms per step (share)]")
    rows = [(name, *timer_shares(velocity, overrides)) for name, overrides in VARIANTS[:3]]
    print(f"{'part':<16}" + "".join(f"{name[:28]:>30}" for name, *_ in rows))
    print(f"{'total':<16}" + "".join(f"{1e3 * wall / steps:>18.4f} ms (100.0 %)" for _, _, wall, steps in rows))
    for part in (*TIMERS, "other"):
        cells = []
        for _, timers, wall, steps in rows:
            value = wall - sum(timers.values()) if part == "other" else timers[part]
            cells.append(f"{1e3 * value / steps:>18.4f} ms ({100 * value / wall:>5.1f} %)")
        print(f"{part:<16}" + "".join(cells))
    print(
        "ODE2RHS holds the contact user functions; reactionForces is C_q^T lambda inside every Newton residual; "
        "writeSolution is the sensors"
    )


def fresh_process_solve(velocity: float, overrides: dict, fast: bool) -> float:
    """Solve wall time [s] of one case in a fresh interpreter (``sys.exudynFast`` must precede the import)."""
    code = (
        f"import sys, json\nsys.exudynFast = {fast}\n"
        "sys.path.insert(0, 'benchmarks')\nimport speed\n"
        f"m = speed.measure(speed.case_config({velocity}, {overrides!r}))\n"
        "print(json.dumps(m['solve']))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return float(out.strip().splitlines()[-1])


def single_levers(velocity: float, repeat: int) -> None:
    final = VARIANTS[-1][1]
    hook, none, fast, plain = [], [], [], []
    for _ in range(repeat):
        none.append(measure(case_config(velocity, final))["solve"])
        hook.append(measure(case_config(velocity, final), progress=lambda fraction: None)["solve"])
        plain.append(fresh_process_solve(velocity, final, fast=False))
        fast.append(fresh_process_solve(velocity, final, fast=True))
    print(f"\n3. Single levers on (v), {velocity} m/s (fastest of {repeat}; solve s per simulated s)")
    print(
        f"per-step progress hook: {min(hook) / END_TIME[velocity]:.2f} with, {min(none) / END_TIME[velocity]:.2f} "
        f"without (ratio {min(hook) / min(none):.3f})"
    )
    print(
        f"sys.exudynFast: {min(fast) / END_TIME[velocity]:.2f} with, {min(plain) / END_TIME[velocity]:.2f} without "
        f"(ratio {min(fast) / min(plain):.3f})"
    )


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=2, help="runs per configuration (the fastest counts)")
    parser.add_argument("--speeds", type=float, nargs="+", default=[1.5, 2.5, 3.5], choices=list(END_TIME))
    args = parser.parse_args()
    measure(case_config(3.5, {"contact.evaluation": "vectorised", "solver.end_time": "0.002 s"}))  # load the kernels
    started = time.perf_counter()
    speed_table(args.speeds, args.repeat)
    lever_share_table(2.5)
    single_levers(2.5, args.repeat)
    print(f"\nbenchmark wall time {time.perf_counter() - started:.0f} s")


if __name__ == "__main__":
    main()
