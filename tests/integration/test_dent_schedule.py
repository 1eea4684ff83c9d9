"""A dent's passage on the step planner's weld windows reads what the fine step throughout reads.

A dent is a hi-lo sector of its length on a 10 um bead (:mod:`pig_exudyn.workflows.line_passages`); the
planner's windows come from the bead's length, so they span the whole dent. Held here against the fixed
fine step over the whole passage: the peaks and the work the dent takes.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from pig_exudyn.analysis.passage_take import passage_take
from pig_exudyn.config.study import load_study
from pig_exudyn.results.timeseries import read_case_series
from pig_exudyn.workflows.executor import LocalExecutor
from pig_exudyn.workflows.line_passages import line_points, passage_end_time, pig_mass, write_sub_study
from pig_exudyn.workflows.study import run_case_to_folder

pytestmark = pytest.mark.slow

STUDY = Path(__file__).resolve().parents[2] / "studies" / "line_gas_1km.yaml"


def test_a_dent_on_the_planner_reads_the_fixed_steps_peaks_and_work(tmp_path):
    study = load_study(STUDY, cases=["pressure-5MPa"])
    case = study.cases[0]
    (dent,) = [p for p in line_points(study.line, case.config) if p.kind == "dent"]
    speed = 2.0
    common = {**dent.overrides, "drive.velocity": speed, "solver.end_time": passage_end_time(case.config, speed)}
    cases = [("planner", common), ("fixed", {**common, "solver.schedule": "fixed"})]
    sub = write_sub_study(tmp_path, "dent", study, case, cases, "a dent on both schedules")
    readings = {}
    with LocalExecutor(jobs=2) as pool:
        futures = {
            c.name: (
                c,
                pool.submit(run_case_to_folder, c.name, c.config, c.value_sources(), {}, str(tmp_path / c.name)),
            )
            for c in sub.cases
        }
        for name, (c, future) in futures.items():
            entry = future.result()
            assert entry.status == "ok", entry.error
            series = read_case_series(tmp_path / name)
            take = passage_take(series, pig_mass(c.config), entry.metrics.steady_friction_force_n,
                                entry.metrics.rear_disc_bead_first_touch_s)  # fmt: skip
            readings[name] = (entry.metrics.peaks, take.work_j, entry.statistics.steps)
    (peaks, work, steps), (fixed_peaks, fixed_work, fixed_steps) = readings["planner"], readings["fixed"]
    assert steps < 0.8 * fixed_steps  # the planner's coarse steps outside the dent's windows
    assert work == pytest.approx(fixed_work, rel=1e-4)
    for key in ("peak_axial_acc_com_g", "peak_vertical_acc_com_g", "peak_pitch_acc_com_deg_s2"):
        assert peaks[key] == pytest.approx(fixed_peaks[key], rel=1e-4), key
