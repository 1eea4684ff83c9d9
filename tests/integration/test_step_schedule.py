"""The weld-window step schedule gives the fixed fine step's peaks; the stepped solver keeps its sensors.

Short runs: the weld 0.2 m ahead, so both discs pass it in 0.25 s at 1.5 m/s and in 0.11 s at
3.5 m/s. Reference: the same case with the fine step (solver.step, 5e-5 s) throughout.
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from pig_exudyn.analysis.metrics import PEAK_KEYS, case_metrics
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.model.sensors import read_sensor
from pig_exudyn.simulate.preload import preloaded_system
from pig_exudyn.simulate.run import run_case
from pig_exudyn.simulate.schedule import StepSegment
from pig_exudyn.simulate.solver import DYNAMIC_SOLVERS, SteppedSolve, dynamic_settings

END_TIME = {1.5: "0.25 s", 3.5: "0.11 s"}


def config(velocity: float, **overrides):
    # the reference is the fixed 5e-5 s step throughout (the shipped set schedules its steps: say so here)
    short = {
        "weld.position": "0.2 m",
        "solver.end_time": END_TIME[velocity],
        "drive.velocity": f"{velocity} m/s",
        "contact.evaluation": "vectorised",
        "output.energy": False,
        "solver.schedule": "fixed",
        "solver.step": "5e-5 s",
    }
    return resolve_config(load_parameter_set("paper"), short, overrides)


@pytest.fixture(scope="module", params=[1.5, 3.5], ids=["1.5 m/s", "3.5 m/s"])
def fixed_and_scheduled(request):
    fixed = run_case(config(request.param))
    scheduled = run_case(config(request.param, **{"solver.schedule": "weld_windows"}))
    return fixed, scheduled


def test_schedule_gives_the_fixed_fine_step_peaks_within_one_percent(fixed_and_scheduled):
    fixed, scheduled = fixed_and_scheduled
    m0, m1 = case_metrics(fixed), case_metrics(scheduled)
    assert m0.rear_disc_weld_time_s is not None  # both discs passed the bead
    for key in PEAK_KEYS:
        assert m1.peaks[key] == pytest.approx(m0.peaks[key], rel=0.01), key
    assert m1.rear_disc_weld_time_s == pytest.approx(m0.rear_disc_weld_time_s, abs=2e-4)


def test_schedule_takes_far_fewer_steps(fixed_and_scheduled):
    fixed, scheduled = fixed_and_scheduled
    assert scheduled.statistics.steps < 0.5 * fixed.statistics.steps
    assert scheduled.statistics.newton_iterations < 0.7 * fixed.statistics.newton_iterations


def test_scheduled_series_is_on_the_fine_uniform_grid(fixed_and_scheduled):
    fixed, scheduled = fixed_and_scheduled
    t0, t1 = fixed.series.time, scheduled.series.time
    assert t1.size == t0.size
    np.testing.assert_allclose(t1, t0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.diff(t1), scheduled.config.solver.step, rtol=1e-6)


def test_bead_contact_lies_in_fine_steps(caplog):
    with caplog.at_level(logging.WARNING, logger="pig_exudyn"):
        resolved = run_case(config(3.5, **{"solver.schedule": "weld_windows"}))
    assert not [r for r in caplog.records if "fine-step windows" in r.getMessage()] and resolved.warnings == ()
    with caplog.at_level(logging.WARNING, logger="pig_exudyn"):  # a margin too small is reported
        coarse = run_case(
            config(
                3.5,
                **{"solver.schedule": "weld_windows", "solver.window_margin": "0 s", "solver.coarse_step": "1e-3 s"},
            )
        )
    assert [r for r in caplog.records if "fine-step windows" in r.getMessage()]
    # and travels with the result (a case process's log is not the user's terminal)
    assert len(coarse.warnings) == 1 and "fell outside the fine-step windows" in coarse.warnings[0]


@pytest.mark.slow
def test_a_pig_slowed_on_a_tall_bead_stays_in_fine_steps_until_it_has_left_it():
    """0.5 m/s, 4 mm bead, constant-flow drive: the front disc climbs the bead for ~0.1 s, four times the
    28 ms window predicted at 0.5 m/s; a window that ended on its predicted clock left the climb to coarse
    steps (measured on the full case: axial peak 49.2 g against 7.46 g at the fixed fine step). At the
    set's converged fine step, 1.25e-5 s (at 5e-5 s the peaks still move with the step, so two schedules
    of it differ by their error)."""
    slow = {"drive.velocity": "0.5 m/s", "weld.height": "4 mm", "drive.mode": "velocity", "solver.end_time": "0.45 s"}
    fixed = run_case(
        resolve_config(
            load_parameter_set("paper"),
            {
                **slow,
                "weld.position": "0.2 m",
                "contact.evaluation": "vectorised",
                "output.energy": False,
                "solver.schedule": "fixed",
                "solver.step": "1.25e-5 s",
            },
        )
    )
    scheduled = run_case(fixed.config.replace(**{"solver.schedule": "weld_windows"}))
    m0, m1 = case_metrics(fixed), case_metrics(scheduled)
    predicted_start, predicted_end = scheduled.steady.pulse_windows_s[0]
    assert m0.front_disc_weld_time_s > predicted_end + 0.03  # the climb outlasts its predicted window
    assert scheduled.warnings == ()
    for key in PEAK_KEYS:
        assert m1.peaks[key] == pytest.approx(m0.peaks[key], rel=0.01), key


def stepped(cfg, segments):
    system, _ = preloaded_system(cfg)
    driver = SteppedSolve(system.mbs, cfg, dynamic_settings(cfg))
    for segment in segments:
        driver.advance(segment)
    driver.finish()
    return read_sensor(system.mbs, system.sensors["com_acceleration"]), driver.statistics(0.0)


def test_one_segment_is_exactly_exudyns_solve_dynamic():
    # the redundant form records the body's acceleration in an Exudyn sensor (the tree forms it from its node)
    cfg = config(3.5, **{"solver.end_time": "0.01 s", "model.coordinates": "redundant"})
    system, _ = preloaded_system(cfg)
    system.mbs.SolveDynamic(dynamic_settings(cfg), solverType=DYNAMIC_SOLVERS[cfg.solver.type])
    reference = read_sensor(system.mbs, system.sensors["com_acceleration"])
    data, _ = stepped(cfg, [StepSegment(0.0, 0.01, 5e-5)])
    np.testing.assert_array_equal(data, reference)


def test_sensor_data_run_on_across_segments():
    cfg = config(3.5, **{"solver.end_time": "0.01 s", "model.coordinates": "redundant"})
    data, stats = stepped(
        cfg, [StepSegment(0.0, 0.002, 2e-4), StepSegment(0.002, 0.004, 5e-5), StepSegment(0.004, 0.01, 2e-4)]
    )
    expected = np.concatenate(
        [np.arange(0, 0.002, 2e-4), np.arange(0.002, 0.004, 5e-5), np.arange(0.004, 0.01 + 1e-9, 2e-4)]
    )
    np.testing.assert_allclose(data[:, 0], expected, atol=1e-12)  # every step once, no repeated segment starts
    assert stats.steps == expected.size  # counted like one solve (the initial state included)


@pytest.mark.slow
@pytest.mark.parametrize("velocity", [1.5, 3.5])
def test_schedule_gives_the_fixed_peaks_on_the_full_paper_case(velocity):
    """1 s, the paper's weld position: long steady lead-in and ring-down tail at the outer step."""
    full = {"drive.velocity": f"{velocity} m/s", "contact.evaluation": "vectorised", "output.energy": False}
    fixed = case_metrics(run_case(resolve_config(load_parameter_set("paper"), full, {"solver.schedule": "fixed"})))
    scheduled = run_case(resolve_config(load_parameter_set("paper"), full, {"solver.schedule": "weld_windows"}))
    m = case_metrics(scheduled)
    for key in PEAK_KEYS:
        assert m.peaks[key] == pytest.approx(fixed.peaks[key], rel=0.01), key
    assert scheduled.statistics.steps < 0.15 * round(1.0 / scheduled.config.solver.step)  # the fine step


@pytest.mark.slow
def test_a_constant_flow_drive_meets_the_rear_bead_on_the_preload_clock_and_it_is_in_fine_steps():
    """drive.mode velocity holds x_ref = v t: after the front passage slowed the PIG, the controller pulls it
    back onto the preload's clock, so the rear disc touches where the preload predicted - 2.4 ms before a
    re-prediction from the slowed state (measured: 2 mm bead, 1.5 m/s). The fine steps cover both."""
    flow = {
        "drive.velocity": "1.5 m/s",
        "drive.mode": "velocity",
        "weld.position": "0.2 m",
        "solver.end_time": "0.3 s",
        "contact.evaluation": "vectorised",
        "output.energy": False,
        "solver.schedule": "fixed",
    }
    fixed = run_case(resolve_config(load_parameter_set("paper"), flow))
    scheduled = run_case(fixed.config.replace(**{"solver.schedule": "weld_windows"}))
    m0, m1 = case_metrics(fixed), case_metrics(scheduled)
    assert m0.rear_disc_weld_time_s is not None and scheduled.warnings == ()
    for key in PEAK_KEYS:
        assert m1.peaks[key] == pytest.approx(m0.peaks[key], rel=0.01), key


def test_a_steady_stretch_in_large_steps_keeps_the_peaks():
    """solver.stretch_step: the lead stretch (steady sliding before the bead) in 2e-2 s steps; the passages
    are solved as before, so every peak equals the outer-step run's (minimal coordinates, paper case)."""
    shipped = {
        "solver.schedule": "weld_windows",
        "solver.step": "1.25e-5 s",
        "model.coordinates": "minimal",
        "weld.position": "0.5 m",  # ~0.1 s of steady sliding before the front disc meets it
    }
    plain = run_case(config(3.5, **shipped, **{"solver.end_time": "0.2 s"}))
    stretched = run_case(config(3.5, **shipped, **{"solver.end_time": "0.2 s", "solver.stretch_step": "2e-2 s"}))
    m0, m1 = case_metrics(plain), case_metrics(stretched)
    assert m0.rear_disc_weld_time_s is not None
    for key in PEAK_KEYS:
        assert m1.peaks[key] == pytest.approx(m0.peaks[key], rel=1e-6), key
    assert stretched.statistics.steps < plain.statistics.steps - 50  # the lead's ~90 steps of 1e-3 s, ~5 now
