"""A line's features as multibody passages (workflows.line_passages) and the passage table's law."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.config.line_spec import parse_line, weld_positions
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.errors import ConfigError
from pig_exudyn.flow.line_model import LineFeatureWindow
from pig_exudyn.geometry import contact_reach
from pig_exudyn.workflows.line import PassageTable, _table_law
from pig_exudyn.workflows.line_passages import line_points, passage_end_time, table_heights


@pytest.fixture(scope="module")
def cfg():
    return resolve_config(load_parameter_set("paper"))


LINE = {
    "length": "100 m",
    "seed": 3,
    "joint_jitter": "0.5 m",
    "bead_height": {"mean": "1.2 mm", "spread": "0.3 mm", "bound": "1.6 mm"},
    "features": [{"kind": "dent", "position": "40 m", "depth": "6 mm", "length": "150 mm", "clock": "355 deg"}],
}


def test_the_line_points_are_its_welds_and_features_in_order_with_their_passage_overrides(cfg):
    spec = parse_line(LINE)
    points = line_points(spec, cfg)
    welds = [p for p in points if p.kind == "girth_weld"]
    assert [p.position for p in welds] == pytest.approx(list(weld_positions(spec)))
    assert [p.index for p in points] == list(range(len(points)))
    assert [p.position for p in points] == sorted(p.position for p in points)
    weld = welds[0]
    assert weld.overrides == {"weld.height": weld.height}
    assert weld.reach == pytest.approx(contact_reach(weld.height, cfg.weld.length, cfg.contact.tip_radius))
    (dent,) = [p for p in points if p.kind == "dent"]
    o = dent.overrides
    assert o["weld.hilo_height"] == pytest.approx(6e-3) and o["weld.length"] == pytest.approx(0.15)
    assert 0.0 <= o["weld.hilo_start"] < 2.0 * math.pi  # the sector about 355 deg wraps through the top
    centre = (o["weld.hilo_start"] + 0.5 * (o["weld.hilo_end"] - o["weld.hilo_start"])) % (2.0 * math.pi)
    assert centre == pytest.approx(math.radians(355.0))


def test_a_bore_step_is_a_stepped_wall_passage_and_every_feature_past_it_is_passed_in_the_narrower_bore(cfg):
    spec = parse_line({**LINE, "features": [{"kind": "bore_step", "position": "50 m", "step": "-0.8 mm"}]})
    points = line_points(spec, cfg)
    (step,) = [p for p in points if p.kind == "bore_step"]
    assert step.overrides == {
        "weld.height": 0.0, "pipe.step": pytest.approx(-8e-4), "pipe.step_position": pytest.approx(cfg.weld.position)
    }  # fmt: skip
    # its window: the taper's contact span (BoreStep.contact_span), centred within a millimetre of the step
    taper = 8e-4 / math.tan(cfg.pipe.step_taper)
    corner = cfg.contact.tip_radius * math.tan(0.5 * cfg.pipe.step_taper)
    assert 2.0 * step.reach == pytest.approx(taper + corner)
    assert step.position == pytest.approx(50.0 + 0.5 * (taper - corner))
    for point in points:
        squeezed = point.overrides.get("disc.interference")
        if point.position > step.position:
            assert squeezed == pytest.approx(cfg.disc.interference + 8e-4)
        else:
            assert squeezed is None


@pytest.mark.parametrize("step", ["0.6 mm", "-10 mm"])
def test_a_bore_step_that_lifts_the_discs_off_or_folds_their_rods_is_refused_naming_its_key(cfg, step):
    spec = parse_line({"length": "100 m", "features": [{"kind": "bore_step", "position": "50 m", "step": step}]})
    with pytest.raises(ConfigError, match=r"line\.features\[0\]\.step"):
        line_points(spec, cfg)


def test_a_passage_records_until_the_rear_disc_is_past_the_feature(cfg):
    for speed in (0.5, 2.0, 4.0):
        travel = speed * passage_end_time(cfg, speed)
        assert travel > cfg.weld.position - cfg.disc.rear_position


def test_the_table_law_interpolates_in_speed_and_weld_height(cfg):
    spec = parse_line(LINE)
    points = line_points(spec, cfg)
    heights = table_heights(points)
    assert len(heights) == 3 and heights[0] == min(p.height for p in points if p.kind == "girth_weld")
    speeds = (1.0, 3.0)
    rows = {f"weld_{1e6 * h:.0f}um": np.array([[h * 1e3, 0.5 * h * 1e3], [h * 3e3, 0.5 * h * 3e3]]) for h in heights}
    keys = list(rows)
    table = PassageTable(speeds, rows, dict(zip(keys, heights)), 70.0)
    weld = next(p for p in points if p.kind == "girth_weld")
    law = _table_law(table, points)
    front, rear = law(LineFeatureWindow(weld.index, weld.kind, weld.position, weld.reach), 2.0)
    # the rows are linear in speed and height: the interpolation is exact
    assert front == pytest.approx(weld.height * 2e3) and rear == pytest.approx(0.5 * weld.height * 2e3)


def test_a_sample_of_passages_keeps_every_listed_feature_and_draws_the_welds_from_the_seed(cfg):
    from dataclasses import replace

    from pig_exudyn.workflows.line import _sampled

    spec = replace(parse_line(LINE), passages=5)
    points = line_points(spec, cfg)
    chosen = _sampled(points, spec)
    assert len(chosen) == 5 and [p.kind for p in chosen].count("dent") == 1
    assert [p.index for p in chosen] == [p.index for p in _sampled(points, spec)]  # the seed's, every time
    assert [p.index for p in chosen] == sorted(p.index for p in chosen)


def test_the_welds_past_a_bore_step_read_table_rows_passed_in_the_narrower_bore(cfg):
    from pig_exudyn.workflows.line_passages import weld_rows

    spec = parse_line({**LINE, "features": [{"kind": "bore_step", "position": "50 m", "step": "-0.8 mm"}]})
    points = line_points(spec, cfg)
    rows = weld_rows(points, cfg)
    narrower = {k: v for k, v in rows.items() if v[1] != 0.0}
    assert len(rows) == 6 and len(narrower) == 3  # three heights in each bore
    for key, (height, bore, overrides) in narrower.items():
        assert bore == pytest.approx(-8e-4) and key.endswith("_in1300um")
        assert overrides == {"weld.height": height, "disc.interference": pytest.approx(cfg.disc.interference + 8e-4)}
        assert min(p.height for p in points if p.kind == "girth_weld" and p.position > 50.0) <= height
    # rows of the nominal bore say 1 J per mm of bead, the narrower bore's 2 J: each weld reads its own bore's
    speeds = (1.0, 3.0)
    works = {k: np.full((2, 2), (2e3 if v[1] else 1e3) * v[0]) for k, v in rows.items()}
    table = PassageTable(
        speeds, works, {k: v[0] for k, v in rows.items()}, 70.0, {}, {k: v[1] for k, v in rows.items()}
    )
    law = _table_law(table, points)
    for weld in (p for p in points if p.kind == "girth_weld"):
        per_mm = 2e3 if weld.position > 50.0 else 1e3
        front, _ = law(LineFeatureWindow(weld.index, weld.kind, weld.position, weld.reach), 2.0)
        assert front == pytest.approx(per_mm * weld.height), weld.index
