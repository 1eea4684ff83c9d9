"""Sensitivity at the conditions of a design's ``at:``: each condition ranks its own keys."""

from __future__ import annotations

import numpy as np

from pig_exudyn.analysis.sensitivity import by_condition, study_sensitivities
from pig_exudyn.config.design import Design, DesignConditions, DesignRange


def test_each_condition_gets_its_own_ranking():
    ranges = (DesignRange("weld.height", 1e-3, 4e-3, "m"), DesignRange("contact.stiffness", 3e4, 1e6, "N/m", "log"))
    design = Design(
        "morris",
        3,
        ranges,
        trajectories=8,
        at=DesignConditions("drive.velocity", (1.5, 3.5), "m/s", ("1.5 m/s", "3.5 m/s")),
    )
    unit = design.unit_points()
    # at 1.5 m/s only the height matters, at 3.5 m/s only the stiffness: a response that changes its driver
    slow, fast = 10.0 * unit[:, 0], 5.0 * unit[:, 1] ** 2
    cases = np.column_stack([slow, fast]).ravel()  # point by point, then condition: the order of the cases
    np.testing.assert_array_equal(by_condition(design, cases), np.column_stack([slow, fast]))
    first, second = study_sensitivities(design, cases, "peak")
    assert first.metric == "peak @ drive.velocity = 1.5 m/s" and second.metric.endswith("3.5 m/s")
    assert first.indices["weld.height"]["mu_star"] > 9.0 and first.indices["contact.stiffness"]["mu_star"] < 1e-9
    assert second.indices["weld.height"]["mu_star"] < 1e-9 and second.indices["contact.stiffness"]["mu_star"] > 1.0


def test_a_failed_case_drops_its_trajectory_at_its_condition_only():
    ranges = (DesignRange("weld.height", 1e-3, 4e-3, "m"), DesignRange("weld.length", 5e-3, 1e-2, "m"))
    design = Design(
        "morris",
        1,
        ranges,
        trajectories=4,
        at=DesignConditions("drive.velocity", (1.5, 3.5), "m/s", ("1.5 m/s", "3.5 m/s")),
    )
    unit = design.unit_points()
    cases = np.column_stack([unit[:, 0], unit[:, 1]]).ravel()
    cases[0] = np.nan  # point 0 at 1.5 m/s failed
    first, second = study_sensitivities(design, cases, "peak")
    assert first.used_cases == 3 * 3 and second.used_cases == 4 * 3
