"""A case whose run ends before a disc has passed the weld: predicted from the configuration, warned, recorded.

Reference numbers by hand from the ``paper`` set (weld 2 mm x 10 mm at 0.5 m, tip radius 3 mm, discs at
+-80 mm): R_w = (25 + 4) / 4 = 7.25 mm (paper Eq. 17), the tip touches the bead sqrt(10.25^2 - 8.25^2) =
sqrt(37) = 6.083 mm before and after the crest (pig_exudyn.geometry). At 1.009 m/s (the design study
of issue 20) the front disc enters at (0.5 - 0.006083 - 0.08) / 1.009 = 0.4102 s and the rear disc
leaves at (0.5 + 0.006083 + 0.08) / 1.009 = 0.5809 s.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path

import pytest

from pig_exudyn.cli import main
from pig_exudyn.config.checks import config_warnings
from pig_exudyn.results.summary import CaseMetrics, CaseSummary

HALF = math.sqrt(37.0) * 1e-3  # [m] contact half width of the paper bead for a 3 mm tip (hand value above)


def weld_reach(config):
    """The prediction for ``config`` (imported here: the tests of the CLI and the run stand without it)."""
    from pig_exudyn.config.weld_reach import weld_reach as predict

    return predict(config)


def with_(config, velocity=None, end_time=None, weld_position=None, weld_height=None):
    """``config`` with the drive velocity [m/s], end time [s], weld position [m] or height [m] changed."""
    drive = replace(config.drive, velocity=velocity or config.drive.velocity)
    solver = replace(config.solver, end_time=end_time or config.solver.end_time)
    weld = replace(
        config.weld,
        position=config.weld.position if weld_position is None else weld_position,
        height=config.weld.height if weld_height is None else weld_height,
    )
    return replace(config, drive=drive, solver=solver, weld=weld)


def test_the_issue_case_reaches_no_disc_and_says_the_end_time_it_needs(paper_config):
    reach = weld_reach(with_(paper_config, velocity=1.009, end_time=0.4))
    front, rear = reach.discs
    assert front.enter_s == pytest.approx((0.5 - HALF - 0.08) / 1.009, rel=1e-9)
    assert rear.leave_s == pytest.approx((0.5 + HALF + 0.08) / 1.009, rel=1e-9)
    assert reach.kind == "none" and reach.missed == ("front", "rear")
    message = reach.message()
    assert message.startswith("no disc reaches the weld before solver.end_time 0.4 s")
    assert "0.41 s" in message and "at least 0.581 s" in message  # 0.5809 rounded up, never down
    record = reach.record()
    assert record["needed_end_time_s"] == pytest.approx(0.5809, abs=1e-4) and record["discs"] == ["front", "rear"]


def test_front_reaches_but_rear_does_not_is_told_apart(paper_config):
    reach = weld_reach(with_(paper_config, velocity=1.009, end_time=0.5))
    assert reach.kind == "rear" and reach.missed == ("rear",)
    assert reach.message().startswith("the front disc reaches the weld but the rear disc does not")
    assert "at least 0.581 s" in reach.message()
    assert weld_reach(with_(paper_config, velocity=1.009, end_time=0.6)).kind == ""  # both pass by 0.581 s


def test_a_disc_on_the_bead_when_the_run_ends(paper_config):
    leave_front = (0.5 + HALF - 0.08) / 1.009
    reach = weld_reach(with_(paper_config, velocity=1.009, end_time=leave_front - 1e-3))
    assert reach.kind == "cut" and reach.missed == ("front", "rear")
    assert "while the front disc is on the weld" in reach.message()


def test_a_disc_past_the_bead_gets_no_advice_for_a_negative_time(paper_config):
    behind = weld_reach(with_(paper_config, weld_position=-0.5))  # the weld behind both discs at t = 0
    assert behind.kind == "past" and behind.missed == ("front", "rear")
    assert all(d.enter_s < 0 for d in behind.discs)  # the raw prediction is negative...
    message = behind.message()
    assert "lengthen" not in message and not re.search(r"-[0-9.e]+ s\b", message)  # ...and never advised on
    assert behind.needed_end_time_s is None and "whatever solver.end_time" in message
    between = weld_reach(with_(paper_config, weld_position=0.0))  # between the discs: the rear passes
    assert between.kind == "past" and between.missed == ("front",) and "lengthen" not in between.message()


def test_without_a_bead_nothing_is_missed(paper_config):
    assert weld_reach(with_(paper_config, end_time=0.01, weld_height=0.0)).message() == ""


def test_validate_warns_with_the_end_time_needed(tmp_path: Path, capsys):
    path = tmp_path / "short.yaml"
    path.write_text("name: short\nparameters: paper\nset: {drive.velocity: 1.009 m/s, solver.end_time: 0.4 s}\n")
    assert main(["validate", str(path)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pig-exudyn: warning: every case: no disc reaches the weld")
    assert "lengthen solver.end_time to at least 0.581 s" in err[0]


def test_the_shipped_default_passes_both_discs(paper_config):
    assert weld_reach(paper_config).kind == "" and not any("weld" in w for w in config_warnings(paper_config))


def test_run_records_the_miss_in_the_case_entry(paper_config):
    from pig_exudyn.analysis.plausibility import missed_weld

    short = with_(paper_config, velocity=1.009, end_time=0.4)
    seen_nothing = CaseSummary("short", metrics=CaseMetrics({"peak_axial_acc_com_g": 8.7e-8}))
    entry = missed_weld(seen_nothing, short)
    assert entry.extra["missed_weld"]["kind"] == "none" and "warnings" not in entry.extra  # validate warned already
    assert CaseSummary.from_dict(entry.to_dict()).extra["missed_weld"] == entry.extra["missed_weld"]
    long = with_(paper_config, velocity=1.009, end_time=1.0)
    stopped = missed_weld(seen_nothing, long)  # long enough, yet no contact: the PIG stopped, not a short run
    assert "missed_weld" not in stopped.extra
    (warning,) = stopped.extra["warnings"]
    assert "never met the weld" in warning and "slowed or stopped" in warning and "lengthen" not in warning
    kept_going = CaseSummary(
        "slow", metrics=CaseMetrics({}, front_disc_bead_peak_force_time_s=0.45, min_axial_velocity_m_s=0.6)
    )
    slow = missed_weld(kept_going, long)  # never stopped, yet the rear never met the weld: too slow for the run
    assert slow.extra["missed_weld"]["kind"] == "rear" and slow.extra["missed_weld"]["discs"] == ["rear"]
    assert slow.extra["missed_weld"]["needed_end_time_s"] is None and "kept moving" in slow.extra["warnings"][0]
    failed = CaseSummary("f", status="failed", error="Newton")
    assert missed_weld(failed, short) is failed


def test_a_bore_step_passed_last_is_judged_at_its_taper_and_named_so():
    """A narrowing of 1 mm at 0.3 m on a 30 degree taper, no bead: its taper spans the tip centre's
    0.3 - 3 mm tan 15 deg = 0.29920 m to 0.3 + 1 mm / tan 30 deg = 0.30173 m (geometry.BoreStep), so at
    1.5 m/s the rear disc (-80 mm) leaves it at 0.38173 / 1.5 = 0.2545 s: a run of 0.2 s misses it."""
    from pig_exudyn.config.parameter_sets import load_parameter_set
    from pig_exudyn.config.resolve import resolve_config

    cfg = resolve_config(
        load_parameter_set("paper"), {"pipe.step": "-1 mm", "weld.height": "0 mm", "solver.end_time": "0.2 s"}
    )
    reach = weld_reach(cfg)
    assert reach.feature == "bore step" and reach.weld_position == pytest.approx(0.3)
    front, rear = reach.discs
    assert front.enter_s == pytest.approx((0.3 - 3e-3 * math.tan(math.radians(15.0)) - 0.08) / 1.5)
    assert rear.leave_s == pytest.approx((0.3 + 1e-3 / math.tan(math.radians(30.0)) + 0.08) / 1.5)
    assert reach.kind == "rear" and "bore step" in reach.message() and "taper" in reach.message()
    assert "bead" not in reach.message() and "weld" not in reach.message()
