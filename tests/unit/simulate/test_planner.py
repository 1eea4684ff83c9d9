"""The weld-window planner (pure): the runner's observations in, the segments to solve out."""

from __future__ import annotations

import pytest

from pig_exudyn.simulate.schedule import (
    Observation,
    Plan,
    ScheduleSettings,
    StepSegment,
    first_plan,
    next_plan,
    wants_observation,
)

FINE, COARSE, OUTER, MARGIN, V = 5e-5, 5e-4, 1e-3, 5e-3, 1.5
WINDOWS = (("front", (0.2773, 0.2854)), ("rear", (0.3840, 0.3921)))  # the paper case at 1.5 m/s [s]
OFF = {"front": False, "rear": False}


def settings(schedule="weld_windows", tracks_position=False) -> ScheduleSettings:
    return ScheduleSettings(schedule, 1.0, FINE, COARSE, OUTER, MARGIN, V, tracks_position)


def fine_stretches(plan: Plan) -> list[StepSegment]:
    return [s for s in plan.segments if s.step_s == FINE]


def test_fixed_plans_one_segment_and_never_observes():
    plan = first_plan(settings("fixed"), WINDOWS)
    assert plan.segments == (StepSegment(0.0, 1.0, FINE),)
    assert not wants_observation(settings("fixed"), plan, StepSegment(0.0, 0.5, FINE), 1)


def test_first_plan_covers_both_windows_with_outer_steps_around():
    plan = first_plan(settings(), WINDOWS)
    assert plan.pending == WINDOWS
    assert plan.segments[0].step_s == OUTER and plan.segments[-1].step_s == OUTER
    fine = fine_stretches(plan)
    assert len(fine) == 2 and fine[0].start_s <= 0.2773 - MARGIN and fine[1].end_s >= 0.3921 + MARGIN


def test_the_runner_observes_after_a_fine_stretch_not_after_a_coarse_one_nor_at_the_end():
    s, plan = settings(), first_plan(settings(), WINDOWS)
    fine = fine_stretches(plan)[0]
    assert wants_observation(s, plan, fine, 3)
    assert not wants_observation(s, plan, plan.segments[0], 4)  # the coarse lead
    assert not wants_observation(s, plan, StepSegment(0.9, 1.0, FINE), 0)  # the run is over


def test_a_slowed_body_gets_its_rear_window_predicted_later():
    s = settings()
    plan = first_plan(s, WINDOWS)
    # after the front passage: the body travelled as predicted but goes on at 1.4 m/s, not 1.5
    seen = Observation(0.29, V * 0.29, 1.4, OFF)
    after = next_plan(s, plan, seen)
    assert [d for d, _ in after.pending] == ["rear"]  # the front window is passed
    (rear,) = fine_stretches(after)
    expected_start = 0.29 + (V * 0.3840 - V * 0.29) / 1.4
    assert rear.start_s == pytest.approx(expected_start - MARGIN, abs=COARSE)
    assert rear.start_s > 0.3840 - MARGIN  # later than the preload's prediction
    assert after.segments[0].start_s == 0.29 and after.segments[-1].end_s == 1.0


def test_a_window_stays_open_while_its_disc_touches_the_bead():
    s = settings()
    plan = first_plan(s, WINDOWS)
    # past the front window's predicted end in time, but slowed on the bead: the front disc still touches it
    seen = Observation(0.30, V * 0.2780, 0.3, {"front": True, "rear": False})
    after = next_plan(s, plan, seen)
    assert [d for d, _ in after.pending] == ["front", "rear"]
    assert after.segments[0] == StepSegment(0.30, after.segments[0].end_s, FINE)  # fine from now on
    assert after.segments[0].end_s >= 0.30 + COARSE


def test_a_halted_body_is_looked_at_again_after_one_margin():
    s = settings()
    plan = first_plan(s, WINDOWS)
    seen = Observation(0.30, V * 0.2800, 0.0, {"front": True, "rear": False})  # stopped on the bead
    after = next_plan(s, plan, seen)
    assert after.look_again and after.segments == (StepSegment(0.30, 0.30 + MARGIN, FINE),)
    assert wants_observation(s, after, after.segments[0], 0)
    # backing off the bead, before it: coarse steps until it comes forward again
    backing = next_plan(s, after, Observation(0.305, V * 0.2700, -0.1, OFF))
    assert backing.look_again and backing.segments == (StepSegment(0.305, 0.305 + MARGIN, COARSE),)


def test_a_position_holding_drive_keeps_the_first_prediction_covered():
    s = settings(tracks_position=True)
    plan = first_plan(s, WINDOWS)
    seen = Observation(0.29, V * 0.29, 1.4, OFF)  # predicted late by the re-projection
    (rear,) = fine_stretches(next_plan(s, plan, seen))
    assert rear.start_s <= 0.3840 - MARGIN + 1e-12  # the drive pulls the body back onto the preload's clock
    (free,) = fine_stretches(next_plan(settings(), plan, seen))
    assert free.start_s > rear.start_s


def test_with_every_window_passed_the_rest_is_the_outer_step():
    s = settings()
    plan = next_plan(s, first_plan(s, WINDOWS), Observation(0.40, V * 0.40, 1.5, OFF))
    assert plan.pending == () and plan.segments == (StepSegment(0.40, 1.0, OUTER),)


# ----------------------------------------------------------------- steady stretches (solver.stretch_step)

STRETCH = 2e-2
STEADY_N = {"front": 143.0, "rear": 144.5}


def stretching(flow_driven=False) -> ScheduleSettings:
    return ScheduleSettings(
        "weld_windows", 1.0, FINE, COARSE, OUTER, MARGIN, V, False, flow_driven, STRETCH, 1e-3, STEADY_N
    )


def steady_at(t: float, velocity: float = V, forces=STEADY_N, rates=None) -> Observation:
    return Observation(t, V * t, velocity, OFF, dict(forces), rates or {"front": 0.0, "rear": 0.0})


def test_without_a_stretch_step_the_plan_is_unchanged():
    assert first_plan(settings(), WINDOWS) == first_plan(
        ScheduleSettings("weld_windows", 1.0, FINE, COARSE, OUTER, MARGIN, V, False, False, 0.0, 1e-3, STEADY_N),
        WINDOWS,
    )


def test_the_lead_stretch_is_checked_twice_then_taken_in_stretch_steps_up_to_the_first_window():
    from pig_exudyn.simulate.schedule import SETTLE_STEPS

    s = stretching()
    plan = first_plan(s, WINDOWS)
    settle = plan.segments[0]
    assert settle == StepSegment(0.0, SETTLE_STEPS * OUTER, OUTER) and wants_observation(s, plan, settle, 5)
    second = next_plan(s, plan, steady_at(settle.end_s))  # no earlier velocity: not steady yet
    assert second.segments[0].step_s == OUTER and second.look_again
    third = next_plan(s, second, steady_at(second.segments[0].end_s))
    stretch = third.segments[0]
    assert stretch.step_s == STRETCH and stretch.end_s == fine_stretches(third)[0].start_s <= 0.2773 - MARGIN
    assert not third.look_again


def test_an_oscillation_through_the_steady_value_is_not_steady():
    """At the instant of the check the force sits at its steady value, but it moves fast (a ring-down)."""
    s = stretching()
    plan = next_plan(s, first_plan(s, WINDOWS), steady_at(0.01))
    fast = {"front": 1e3, "rear": 0.0}  # [N/s]: 10 N within the 10 ms check, 7 % of the disc's force
    oscillating = next_plan(s, plan, steady_at(0.02, rates=fast))
    assert oscillating.segments[0].step_s == OUTER and oscillating.look_again
    off_value = next_plan(s, plan, steady_at(0.02, forces={"front": 143.0 * 1.002, "rear": 144.5}))
    assert off_value.segments[0].step_s == OUTER
    accelerating = next_plan(s, plan, steady_at(0.02, velocity=V * 1.002))
    assert accelerating.segments[0].step_s == OUTER


def test_a_flow_driven_body_keeps_its_outer_steps():
    """The medium's pressures may still move while the body looks steady: no stretch under the flow drive."""
    s = stretching(flow_driven=True)
    assert first_plan(s, WINDOWS) == first_plan(settings(), WINDOWS)


# ------------------------------------------------------------------ the tail's ring-down (solver.ringdown_level)


def ringing_down(level=1e-2) -> ScheduleSettings:
    return ScheduleSettings(
        "weld_windows", 1.0, FINE, COARSE, OUTER, MARGIN, V, False, False, 0.0, 1e-3, STEADY_N, level
    )


def test_the_tail_waits_in_coarse_steps_while_a_disc_still_rings():
    from pig_exudyn.simulate.schedule import RINGDOWN_STEPS

    s = ringing_down()
    # the rear passage is over, but its tips' normal forces change by 40 % of the steady force per outer step
    ringing = steady_at(0.40, rates={"front": 0.0, "rear": 0.4 * 144.5 / OUTER})
    plan = next_plan(s, first_plan(s, WINDOWS), ringing)
    assert plan.segments[0] == StepSegment(0.40, 0.40 + RINGDOWN_STEPS * COARSE, COARSE)
    assert plan.segments[1:] == (StepSegment(0.40 + RINGDOWN_STEPS * COARSE, 1.0, OUTER),)
    assert wants_observation(s, plan, plan.segments[0], 1)  # looked at again after the coarse steps
    # rung down below the level (0.5 % per outer step): the rest of the tail in outer steps
    calm = steady_at(plan.segments[0].end_s, rates={"front": 0.0, "rear": 0.005 * 144.5 / OUTER})
    after = next_plan(s, plan, calm)
    assert after.segments == (StepSegment(calm.time, 1.0, OUTER),) and not after.look_again


def test_a_level_of_zero_takes_the_outer_step_at_once_and_the_lead_is_never_held():
    ringing = steady_at(0.40, rates={"front": 0.0, "rear": 1e6})
    plan = next_plan(ringing_down(0.0), first_plan(ringing_down(0.0), WINDOWS), ringing)
    assert plan.segments == (StepSegment(0.40, 1.0, OUTER),)
    # before any passage (a settling check of the lead stretch), ringing does not hold the lead in coarse steps
    s = ScheduleSettings(
        "weld_windows", 1.0, FINE, COARSE, OUTER, MARGIN, V, False, False, STRETCH, 1e-3, STEADY_N, 1e-2
    )
    lead = next_plan(s, first_plan(s, WINDOWS), steady_at(0.01, rates={"front": 1e6, "rear": 1e6}))
    assert lead.segments[0].step_s == OUTER
