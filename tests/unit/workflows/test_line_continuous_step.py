"""The continuous line over a bore step (workflows.line_continuous): one stepped wall beside the weld train."""

from __future__ import annotations

import pytest

from pig_exudyn.config.line_spec import parse_line
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.errors import ConfigError
from pig_exudyn.geometry import BoreStep
from pig_exudyn.model.contact import ContactLaw
from pig_exudyn.workflows.line_continuous import check_continuous, continuous_config
from pig_exudyn.workflows.line_passages import line_points

LINE = {"length": "60 m", "seed": 3, "bead_height": {"mean": "1.2 mm"}, "method": "continuous"}
STEP = {"kind": "bore_step", "position": "30 m", "step": "-0.8 mm"}


@pytest.fixture(scope="module")
def cfg():
    return resolve_config(load_parameter_set("paper"))


def test_the_continuous_case_has_the_step_where_the_line_lists_it_and_the_welds_past_it_on_its_wall(cfg):
    spec = parse_line({**LINE, "features": [STEP]})
    points = line_points(spec, cfg)
    check_continuous(spec, points)  # one bore step: accepted
    config = continuous_config(cfg, spec, points)
    step = BoreStep.from_config(config)
    assert step.step == pytest.approx(-8e-4) and step.start == pytest.approx(30.0)
    (point,) = [p for p in points if p.kind == "bore_step"]
    enter, leave = step.contact_span(cfg.contact.tip_radius)
    assert 0.5 * (enter + leave) == pytest.approx(point.position)  # the two scales' window centre
    circles = {x: circle for x, _, circle in ContactLaw(config).train}
    for x, height in config.weld.train:  # each bead on the wall at its crest (its centre circle R + R_w - h)
        wall = cfg.pipe.radius - (8e-4 if x > 30.0 else 0.0)
        radius = (0.25 * cfg.weld.length**2 + height**2) / (2.0 * height)
        assert circles[x] == pytest.approx(wall + radius - height)


def test_a_second_bore_step_or_a_dent_is_left_to_two_scale_naming_its_key(cfg):
    second = {**STEP, "position": "45 m", "step": "-0.2 mm"}
    dent = {"kind": "dent", "position": "45 m", "depth": "3 mm", "length": "150 mm", "clock": "180 deg"}
    for features in ([STEP, second], [STEP, dent]):
        spec = parse_line({**LINE, "features": features})
        with pytest.raises(ConfigError, match=r"line\.features\[1\]\.kind"):
            check_continuous(spec, line_points(spec, cfg))
