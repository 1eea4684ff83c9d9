"""``animate --at``: the event times and windows taken from a case's summary entry; text that fits a
small frame (scale and line breaking). No solved case, no Exudyn."""

from __future__ import annotations

import argparse
from types import SimpleNamespace

import numpy as np
import pytest

from pig_exudyn.cli.viz import AT_EVENTS, add_viewer_commands, still_event
from pig_exudyn.errors import ConfigError
from pig_exudyn.viz.frames import EVENTS, default_time_window, event_time, event_window
from pig_exudyn.viz.renderers import fit_lines, text_scale
from pig_exudyn.viz.weld_animation import AnimationOptions

#: a summary entry as a 1.5 m/s paper case writes it (times [s]); the rear disc never reached the bead
ENTRY = {
    "front_disc_bead_first_touch_s": 0.0105,
    "front_disc_bead_peak_force_time_s": 0.01885,
    "rear_disc_bead_peak_force_time_s": None,
    "predicted_front_weld_window_s": [0.0107, 0.0188],
    "predicted_rear_weld_window_s": [0.1173, 0.1254],
}


def replayed(summary: dict, end_s: float = 0.026) -> SimpleNamespace:
    """What :func:`event_window` reads of a replayed case: its stored times and its summary entry."""
    return SimpleNamespace(times=np.arange(0.0, end_s + 1e-12, 2e-4), summary=summary)


def test_event_times_come_from_the_summary_entry():
    assert event_time(ENTRY, "front-touch") == 0.0105
    assert event_time(ENTRY, "front-peak") == 0.01885
    with pytest.raises(ConfigError, match="^--at: the rear disc never touched the bead in this run"):
        event_time(ENTRY, "rear-touch")
    older = {k: v for k, v in ENTRY.items() if k != "front_disc_bead_first_touch_s"}  # a summary from before the key
    with pytest.raises(ConfigError, match="no front_disc_bead_first_touch_s .*rerun the case"):
        event_time(older, "front-touch")
    with pytest.raises(ConfigError, match="^--at: 'middle' is not an event"):
        event_time(ENTRY, "middle")
    with pytest.raises(ConfigError, match="no entry in its study's summary.json"):
        event_time(None, "front-peak")


def test_event_window_is_centred_on_the_event_and_as_long_as_the_default():
    case = replayed(ENTRY, end_s=0.06)
    lo, hi = event_window(case, "front-touch")
    default = default_time_window(case, "front")
    assert 0.5 * (lo + hi) == pytest.approx(0.0105, abs=1e-12)
    assert hi - lo == pytest.approx(default[1] - default[0], rel=1e-12)  # the default is not clipped here
    lo, hi = event_window(replayed(ENTRY, end_s=0.02), "front-peak")  # clipped to the stored run
    assert lo == pytest.approx(0.01885 - 0.5 * (default[1] - default[0])) and hi == pytest.approx(0.02)


def test_at_is_checked_with_the_other_options():
    AnimationOptions(at="rear-peak").check()
    with pytest.raises(ConfigError, match="^--at: 'rear-impact' is not allowed"):
        AnimationOptions(at="rear-impact").check()
    with pytest.raises(ConfigError, match="^--at: centres the window on an event"):
        AnimationOptions(at="front-peak", t_start=0.01).check()


def animate_args(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_viewer_commands(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(["animate", "case", *argv])


def test_a_still_at_an_event_is_asked_for_in_two_ways():
    assert AT_EVENTS == tuple(EVENTS)  # the command line offers the events the drawing knows
    assert still_event(animate_args("--at", "rear-touch", "--frame", "--out", "x.png")) == "rear-touch"
    assert still_event(animate_args("--frame", "front-peak")) == "front-peak"
    assert still_event(animate_args("--frame", "15 ms")) is None
    with pytest.raises(ConfigError, match="^--frame: give a time T"):
        still_event(animate_args("--frame"))
    with pytest.raises(ConfigError, match="^--at: a still at --frame T is not centred"):
        still_event(animate_args("--at", "front-peak", "--frame", "0.015"))
    assert animate_args().disc is None  # the zoomed disc follows --at unless --disc is given


def test_text_scale_and_lines_that_fit():
    # 640 x 480 (the docs' --size) is 2/3 of the 960 x 720 the base sizes are set for: text at sqrt(2/3)
    assert text_scale(960, 720) == 1.0 and text_scale(640, 480) == pytest.approx((2 / 3) ** 0.5, rel=1e-12)
    assert text_scale(64, 64) == 0.6  # never below legible
    parts = ["v = 1.5 m/s", "CoM +0 mm", "weld 2 x 10 mm", "k1 = 50 N/mm"]
    lines = fit_lines(parts, 26.0, len).splitlines()
    assert lines == ["v = 1.5 m/s  CoM +0 mm", "weld 2 x 10 mm", "k1 = 50 N/mm"]
    assert all(len(line) <= 26 for line in lines)
    assert fit_lines(["a very long single part"], 5.0, len) == "a very long single part"  # kept whole
