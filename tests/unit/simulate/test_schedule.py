"""The weld-window step schedule (pure): fine segments over the windows plus margins, coarse elsewhere."""

from __future__ import annotations

import math

import pytest

from pig_exudyn.simulate.schedule import StepSegment, fixed_segments, reprojected_windows, weld_window_segments

FINE, COARSE, MARGIN = 5e-5, 5e-4, 5e-3
WINDOWS = ((0.2773, 0.2854), (0.3840, 0.3921))  # the paper case's predicted windows at 1.5 m/s [s]


def plan(windows=WINDOWS, start=0.0, end=1.0):
    return weld_window_segments(start, end, windows, FINE, COARSE, MARGIN)


def test_fixed_is_one_segment_with_the_step():
    assert fixed_segments(1.0, 5e-5) == [StepSegment(0.0, 1.0, 5e-5)]


def test_segments_are_contiguous_and_cover_the_run():
    segments = plan()
    assert segments[0].start_s == 0.0 and segments[-1].end_s == 1.0
    for before, after in zip(segments, segments[1:]):
        assert after.start_s == before.end_s
        assert after.step_s != before.step_s  # coarse and fine alternate, nothing empty
    assert all(s.end_s > s.start_s for s in segments)


def test_each_window_and_its_margins_lie_inside_a_fine_segment():
    segments = plan()
    fine = [s for s in segments if s.step_s == FINE]
    assert len(fine) == 2
    for (start, end), segment in zip(WINDOWS, fine):
        assert segment.start_s <= start - MARGIN and end + MARGIN <= segment.end_s
        # widened by less than one coarse step on each side
        assert start - MARGIN - segment.start_s < COARSE and segment.end_s - (end + MARGIN) < COARSE


def test_coarse_segments_hold_whole_coarse_steps():
    for segment in plan()[:-1]:
        if segment.step_s == COARSE:
            steps = (segment.end_s - segment.start_s) / COARSE
            assert steps == pytest.approx(round(steps), abs=1e-9)
    fine = [s for s in plan() if s.step_s == FINE]
    for segment in fine:  # and fine segments start on the fine grid (coarse step = 10 fine steps)
        assert segment.start_s / FINE == pytest.approx(round(segment.start_s / FINE), abs=1e-6)


def test_overlapping_windows_merge_into_one_fine_segment():
    segments = plan(windows=((0.100, 0.104), (0.108, 0.112)))
    fine = [s for s in segments if s.step_s == FINE]
    assert len(fine) == 1
    assert fine[0].start_s <= 0.095 and fine[0].end_s >= 0.117


def test_windows_at_the_ends_are_clipped_and_windows_outside_dropped():
    segments = plan(windows=((-0.1, 0.002), (0.3, 0.31), (1.2, 1.3)), end=0.5)
    assert segments[0] == StepSegment(0.0, segments[0].end_s, FINE)
    assert [s.step_s for s in segments] == [FINE, COARSE, FINE, COARSE]
    assert segments[-1].end_s == 0.5


def test_no_window_gives_coarse_steps_throughout():
    assert plan(windows=()) == [StepSegment(0.0, 1.0, COARSE)]


def test_planning_from_a_later_time_starts_there():
    segments = plan(start=0.2905)
    assert segments[0].start_s == 0.2905
    fine = [s for s in segments if s.step_s == FINE]
    assert len(fine) == 1 and fine[0].start_s <= WINDOWS[1][0] - MARGIN


def test_a_coarse_step_below_the_fine_step_is_refused():
    with pytest.raises(ValueError):
        weld_window_segments(0.0, 1.0, WINDOWS, 1e-4, 5e-5, MARGIN)


def test_reprojected_windows_follow_the_lag_of_a_slowed_body():
    # predicted at 1.5 m/s; at t = 0.30 s the body has travelled 0.447 m (1.3 ms behind) and goes at 1.43 m/s
    now, travelled, velocity = 0.30, 0.447, 1.43
    ahead = reprojected_windows(WINDOWS, 1.5, now, travelled, velocity)
    start = now + (1.5 * WINDOWS[1][0] - travelled) / velocity
    assert ahead[1][0] == pytest.approx(start, rel=1e-12)
    assert ahead[1][0] > WINDOWS[1][0]  # later than predicted
    assert ahead[1][1] - ahead[1][0] == pytest.approx((WINDOWS[1][1] - WINDOWS[1][0]) * 1.5 / velocity)
    # a body moving on as predicted keeps its windows
    same = reprojected_windows(WINDOWS, 1.5, now, 1.5 * now, 1.5)
    assert all(math.isclose(a, b, abs_tol=1e-12) for w, s in zip(WINDOWS, same) for a, b in zip(w, s))


def test_a_stopped_body_reaches_no_window():
    assert reprojected_windows(WINDOWS, 1.5, 0.3, 0.4, 0.0) == []


def test_lead_and_tail_take_their_own_step_and_the_stretch_between_the_coarse_one():
    segments = weld_window_segments(0.0, 1.0, WINDOWS, FINE, COARSE, MARGIN, lead_step=1e-3, tail_step=2e-3)
    assert [s.step_s for s in segments] == [1e-3, FINE, COARSE, FINE, 2e-3]
    assert segments[0].start_s == 0.0 and segments[-1].end_s == 1.0
    # a re-plan from the end of the first fine stretch has no lead-in: the stretch before the window is between passages
    later = weld_window_segments(segments[1].end_s, 1.0, WINDOWS[1:], FINE, COARSE, MARGIN, tail_step=2e-3)
    assert [s.step_s for s in later] == [COARSE, FINE, 2e-3]
    assert weld_window_segments(0.5, 1.0, (), FINE, COARSE, MARGIN, tail_step=2e-3) == [StepSegment(0.5, 1.0, 2e-3)]
