"""The line's keys (config.line_spec): the weld population drawn from the seed, the refusals of bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.config.line_spec import (
    API_1104_CAP,
    MAX_LINE_LENGTH,
    bead_heights,
    inclination_at,
    inclination_lookup,
    parse_line,
    weld_positions,
)
from pig_exudyn.errors import EXIT_BAD_INPUT, ConfigError

LINE = {
    "length": "1 km",
    "joint_length": "12.2 m",
    "joint_jitter": "0.3 m",
    "seed": 7,
    "bead_height": {"mean": "1.2 mm", "spread": "0.3 mm", "bound": "1.6 mm"},
    "inclination": [["0 m", "0 deg"], ["400 m", "2 deg"]],
    "features": [
        {"kind": "dent", "position": "412 m", "depth": "6 mm", "length": "150 mm", "clock": "90 deg"},
        {"kind": "bore_step", "position": "700 m", "step": "-2 mm"},
    ],
}


def test_the_weld_population_is_the_seeds_and_only_the_seeds():
    spec = parse_line(LINE)
    first, again = weld_positions(spec), weld_positions(parse_line(LINE))
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(bead_heights(spec, first.size), bead_heights(spec, again.size))
    other = parse_line({**LINE, "seed": 8})
    assert not np.array_equal(weld_positions(other), first)
    # 1 km of 12.2 m joints: 81 welds inside the line (the 82nd joint ends beyond 1000 m), each joint 12.2 +- 0.3 m
    assert first.size == math.floor(1000.0 / 12.2) and first[-1] < 1000.0
    joints = np.diff(np.concatenate(([0.0], first)))
    assert joints.min() >= 11.9 and joints.max() <= 12.5


def test_bead_heights_keep_within_zero_and_the_bound_and_have_the_stated_mean():
    spec = parse_line({**LINE, "length": "100 km"})
    heights = bead_heights(spec, 20000)
    assert heights.min() >= 0.0 and heights.max() <= API_1104_CAP
    # a normal of mean 1.2 mm and sd 0.3 mm truncated at 1.6 mm (z = 1.333): the mean falls by
    # sd * phi(z) / Phi(z) = 0.3 * 0.1640 / 0.9088 mm = 0.054 mm (the truncated normal's mean, lower tail negligible)
    assert heights.mean() == pytest.approx(1.2e-3 - 0.3e-3 * 0.16401 / 0.90879, abs=1e-5)
    # a plain value: every weld the same
    fixed = parse_line({"length": "100 m", "bead_height": "2 mm"})
    assert set(bead_heights(fixed, 5)) == {2e-3}


def test_the_inclination_holds_from_each_position_to_the_next():
    spec = parse_line(LINE)
    angles = inclination_at(spec, np.array([0.0, 399.9, 400.0, 999.0]))
    np.testing.assert_allclose(angles, [0.0, 0.0, math.radians(2.0), math.radians(2.0)])


def test_the_scalar_lookup_gives_the_inclination_of_every_position():
    spec = parse_line({**LINE, "inclination": [["0 m", "0 deg"], ["400 m", "2 deg"], ["700 m", "-1 deg"]]})
    positions = np.linspace(-1.0, 1001.0, 2005)
    at = inclination_lookup(spec)
    assert [at(x) for x in positions] == list(inclination_at(spec, positions))


@pytest.mark.parametrize(
    ("change", "key", "words"),
    [
        (
            {"features": [{"kind": "bore_step", "position": "1.2 km", "step": "1 mm"}]},
            "line.features[0].position",
            "beyond",
        ),
        (
            {
                "features": [
                    {"kind": "dent", "position": "412 m", "depth": "6 mm", "length": "2 m", "clock": "0 deg"},
                    {"kind": "bore_step", "position": "412.5 m", "step": "1 mm"},
                ]
            },
            "line.features[1]",
            "overlaps",
        ),
        ({"joint_jitter": "13 m"}, "line.joint_jitter", "joint_length"),
        ({"length": "2000 km"}, "line.length", "longer than"),
        ({"method": "magic"}, "line.method", "continuous"),
        ({"lenght": "1 km"}, "line.lenght", "unknown key"),
        ({"features": [{"kind": "crater", "position": "1 m"}]}, "line.features[0].kind", "dent"),
        ({"features": [{"kind": "dent", "position": "1 m", "depth": "2 mm"}]}, "line.features[0].length", "needs"),
        ({"length": "1 kg"}, "line.length", ""),
        ({"bead_height": {"mean": "2 mm", "bound": "1.6 mm"}}, "line.bead_height", "mean <= bound"),
    ],
)
def test_bad_input_is_one_line_naming_the_key(change, key, words):
    with pytest.raises(ConfigError) as raised:
        parse_line({**LINE, **change}, source="line.yaml")
    message = str(raised.value)
    assert "\n" not in message and message.startswith(f"line.yaml: {key}: ") and words in message
    assert raised.value.exit_code == EXIT_BAD_INPUT


def test_the_longest_line_is_the_stated_maximum():
    assert parse_line({"length": f"{MAX_LINE_LENGTH} m"}).length == MAX_LINE_LENGTH
