"""design: studies (Latin hypercube, Sobol', Morris, Saltelli) and the bound on the number of cases."""

from __future__ import annotations

import textwrap
import time

import numpy as np
import pytest

from pig_exudyn.config.design import MAX_CASES
from pig_exudyn.config.study import load_study
from pig_exudyn.errors import ConfigError


def study_file(tmp_path, design: str, name: str = "designed") -> str:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nparameters: paper\nsolver: {{end_time: 0.01 s}}\n" + textwrap.dedent(design))
    return str(path)


LHS = """\
design:
  method: latin_hypercube
  samples: 12
  seed: 7
  ranges:
    weld.height: [1 mm, 4 mm]
    drive.velocity: [0.5 m/s, 4 m/s]
"""


def test_a_design_with_a_seed_is_reproducible(tmp_path):
    first = load_study(study_file(tmp_path, LHS))
    again = load_study(study_file(tmp_path, LHS, "designed_again"))
    assert [c.overrides for c in first.cases] == [c.overrides for c in again.cases]
    assert [c.config.flat() for c in first.cases] == [c.config.flat() for c in again.cases]
    other = load_study(study_file(tmp_path, LHS.replace("seed: 7", "seed: 8"), "other_seed"))
    assert [c.overrides for c in other.cases] != [c.overrides for c in first.cases]


def test_latin_hypercube_fills_every_stratum_within_the_ranges_in_si(tmp_path):
    study = load_study(study_file(tmp_path, LHS))
    assert study.kind == "design" and len(study.cases) == 12
    assert [c.name for c in study.cases][:2] == ["lhs-000", "lhs-001"]
    heights = np.array([c.config.weld.height for c in study.cases])
    assert heights.min() >= 1e-3 and heights.max() <= 4e-3
    strata = np.floor((heights - 1e-3) / 3e-3 * 12).astype(int)
    assert sorted(strata) == list(range(12))  # one case per twelfth of the range
    assert study.cases[0].origins["weld.height"].layer.endswith(": design")


def test_morris_trajectories_move_one_key_at_a_time(tmp_path):
    study = load_study(
        study_file(
            tmp_path,
            """\
        design:
          method: morris
          trajectories: 4
          levels: 4
          seed: 1
          ranges:
            weld.height: [1 mm, 4 mm]
            contact.mu_dynamic: [0.1, 0.3]
            contact.stiffness: {min: 1e5 N/m, max: 1e7 N/m, scale: log}
        """,
        )
    )
    assert len(study.cases) == 4 * (3 + 1)
    points = np.array(
        [[c.config.weld.height, c.config.contact.mu_dynamic, c.config.contact.stiffness] for c in study.cases]
    )
    for trajectory in points.reshape(4, 4, 3):
        changed = np.count_nonzero(~np.isclose(np.diff(trajectory, axis=0), 0.0, atol=1e-15), axis=1)
        assert list(changed) == [1, 1, 1]
    stiffness = points[:, 2]
    assert stiffness.min() >= 1e5 * (1 - 1e-12) and stiffness.max() <= 1e7 * (1 + 1e-12)
    levels = np.unique(np.round(np.log10(stiffness), 9))
    assert np.allclose(np.diff(levels), 2 / 3)  # 4 levels equally spaced on the log scale


@pytest.mark.parametrize("method, count, cases", [("sobol", "samples: 8", 8), ("saltelli", "samples: 4", 4 * (2 + 2))])
def test_sobol_and_saltelli_case_counts(tmp_path, method, count, cases):
    design = (
        f"design: {{method: {method}, {count}, seed: 3, ranges: {{weld.height: [1 mm, 4 mm], "
        "drive.velocity: [1 m/s, 2 m/s]}}\n"
    )
    study = load_study(study_file(tmp_path, design))
    assert len(study.cases) == cases
    assert study.design.record()["cases"] == cases


@pytest.mark.parametrize(
    "design, key, fragment",
    [
        (
            "design: {method: fancy, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}}",
            "design.method",
            "latin_hypercube",
        ),
        ("design: {method: sobol, samples: 4, ranges: {weld.height: [1 mm, 2 mm]}}", "design.seed", "whole number"),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [2 mm, 1 mm]}}",
            "design.ranges.weld.height",
            "below max",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 s, 2 s]}}",
            "design.ranges.weld.height",
            "wrong dimension",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {drive.mode: [a, b]}}",
            "design.ranges.drive.mode",
            "only quantities",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.hight: [1 mm, 2 mm]}}",
            "design.ranges.weld.hight",
            "unknown key",
        ),
        (
            "design: {method: morris, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}}",
            "design.samples",
            "trajectories",
        ),
        (
            "design: {method: morris, trajectories: 4, levels: 3, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}}",
            "design.levels",
            "even",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: {min: 0 mm, max: 2 mm, scale: log}}}",
            "design.ranges.weld.height",
            "min > 0",
        ),
        (
            "design: {method: sobol, samples: 6000, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}}",
            "design.samples",
            f"limit of {MAX_CASES}",
        ),
        (
            "design: {method: morris, trajectories: 2000, seed: 1, ranges: {weld.height: [1 mm, 2 mm], "
            "weld.length: [5 mm, 10 mm]}}",
            "design.trajectories",
            "6000 cases",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, bins: 3, ranges: {weld.height: [1 mm, 2 mm]}}",
            "design.bins",
            "unknown design key",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]},"
            " at: {drive.velocity: 1 m/s}}",
            "design.at.drive.velocity",
            "at least two",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}, "
            "at: {weld.height: [1 mm, 2 mm]}}",
            "design.at.weld.height",
            "sampled in design.ranges",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}, "
            "at: {drive.velocity: [1 m/s, 2 s]}}",
            "design.at.drive.velocity",
            "wrong dimension",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}, "
            "at: {drive.velocity: [1 m/s, 1000 mm/s]}}",
            "design.at.drive.velocity",
            "twice",
        ),
        (
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.height: [1 mm, 2 mm]}, "
            "at: {drive.velocity: [1 m/s, 2 m/s], weld.length: [5 mm, 9 mm]}}",
            "design.at",
            "exactly one",
        ),
        (
            "sweep: {weld.height: [1 mm]}\n"
            "design: {method: sobol, samples: 4, seed: 1, ranges: {weld.length: [5 mm, 9 mm]}}",
            "sweep",
            "not both",
        ),
    ],
)
def test_bad_designs_are_one_line_naming_file_and_key(tmp_path, design, key, fragment):
    path = study_file(tmp_path, design + "\n")
    with pytest.raises(ConfigError) as info:
        load_study(path)
    message = str(info.value)
    assert "\n" not in message and path in message and key in message and fragment in message


def test_a_huge_grid_is_refused_at_once(tmp_path):
    values = ", ".join(f"{v} mm" for v in range(1, 101))
    keys = ("weld.height", "weld.length", "weld.position", "body.com_offset", "disc.rod_length")
    sweep = "sweep: {" + ", ".join(f"{k}: [{values}]" for k in keys)
    started = time.perf_counter()
    with pytest.raises(ConfigError, match=f"10000000000 cases is more than the limit of {MAX_CASES}"):
        load_study(study_file(tmp_path, sweep + "}\n"))
    assert time.perf_counter() - started < 5


def test_a_long_cases_list_is_refused(tmp_path):
    cases = "cases:\n" + "".join(f"  - {{name: c{i}}}\n" for i in range(MAX_CASES + 1))
    with pytest.raises(ConfigError, match="limit of"):
        load_study(study_file(tmp_path, cases))


def test_at_runs_every_point_at_every_condition_in_point_order(tmp_path):
    """design.at: cases point by point, then condition; the points are the design's own (same seed, same points)."""
    base = """\
        design:
          method: morris
          trajectories: 3
          seed: 2
          ranges:
            weld.height: [1 mm, 4 mm]
            contact.stiffness: {min: 3e4 N/m, max: 1e6 N/m, scale: log}
        """
    plain = load_study(study_file(tmp_path, base, "plain"))
    conditioned = load_study(
        study_file(tmp_path, base + "  at: {drive.velocity: [1.5 m/s, 2.5 m/s, 3.5 m/s]}\n", "conditioned")
    )
    design = conditioned.design
    assert design.point_count == len(plain.cases) == 9 and design.case_count == len(conditioned.cases) == 27
    assert [c.name for c in conditioned.cases][:4] == [
        "morris-000-a0",
        "morris-000-a1",
        "morris-000-a2",
        "morris-001-a0",
    ]
    for i, case in enumerate(plain.cases):
        for j, velocity in enumerate((1.5, 2.5, 3.5)):
            other = conditioned.cases[3 * i + j].config
            assert other.drive.velocity == velocity
            assert other.weld.height == case.config.weld.height
            assert other.contact.stiffness == case.config.contact.stiffness
    record = design.record()
    assert record["cases"] == 27 and record["at"]["values"] == [1.5, 2.5, 3.5]
    from pig_exudyn.config.design import design_from_record

    again = design_from_record(record)
    assert again.case_count == 27 and again.at.label(1) == "drive.velocity = 2.5 m/s"
    np.testing.assert_array_equal(again.unit_points(), design.unit_points())
