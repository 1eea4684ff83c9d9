"""Wall time per simulated second of the paper's 1.5 m/s case, per solver and linear solver.

Prints one table measured in a single run (the machine is shared and noisy: compare the ratios,
not absolute seconds across runs). Target (foundation issue): 1 s of a paper case in < 10 s.

    python benchmarks/solver_speed.py [--end-time 1.0]
"""

from __future__ import annotations

import argparse
import time

from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.simulate.run import run_case

SETTINGS = [
    ("generalized_alpha", "sparse"),
    ("trapezoidal", "sparse"),
    ("generalized_alpha", "dense"),
]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--end-time", type=float, default=1.0, help="simulated time per run [s]")
    args = parser.parse_args()
    base = resolve_config(load_parameter_set("paper"), {"solver.end_time": f"{args.end_time} s"})
    rows = []
    for solver_type, linear in SETTINGS:
        cfg = base.replace(**{"solver.type": solver_type, "solver.linear_solver": linear})
        start = time.perf_counter()
        result = run_case(cfg)
        total = time.perf_counter() - start
        st = result.statistics
        peak = case_metrics(result)["peak_axial_acc_com_g"]
        rows.append(
            (
                solver_type,
                linear,
                st.wall_time_s / args.end_time,
                total,
                st.steps,
                st.newton_iterations / st.steps,
                peak,
            )
        )
    print(f"paper case 1.5 m/s, step {base.solver.step:g} s, {args.end_time:g} s simulated")
    print(
        f"{'solver':<18} {'linear':<7} {'wall/sim s':>10} {'total s':>8} {'steps':>6} "
        f"{'Newton/step':>11} {'peak axial g':>12}"
    )
    for r in rows:
        print(f"{r[0]:<18} {r[1]:<7} {r[2]:>10.2f} {r[3]:>8.2f} {r[4]:>6d} {r[5]:>11.2f} {r[6]:>12.3f}")
    sparse, dense = rows[0][2], rows[2][2]
    print(f"dense / sparse wall time ratio (generalized-alpha): {dense / sparse:.2f}")
    print(f"target 1 s simulated < 10 s wall: {'met' if sparse < 10 else 'NOT met'} ({sparse:.1f} s)")


if __name__ == "__main__":
    main()
