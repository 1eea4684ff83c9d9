"""The paper drive's pulse: its shape in time and its growth with speed (drive.pulse_velocity_exponent)."""

from __future__ import annotations

import pytest

from pig_exudyn.model.drive import DriveLaw


def law(paper_config, velocity: float, exponent: float) -> DriveLaw:
    config = paper_config.replace(
        **{
            "drive.velocity": velocity,
            "drive.pulse_velocity_exponent": exponent,
            "drive.mode": "paper",
            "drive.pulse_amplitude": 120.0,
        }
    )
    drive = DriveLaw(config)
    drive.install(70.0, [(0.1, 0.2)])
    return drive


def test_the_pulse_is_a_triangle_over_the_window_on_the_steady_force(paper_config):
    drive = law(paper_config, 1.5, 0.0)
    assert drive.force(0.05, 0.0, 1.5) == 70.0
    assert drive.force(0.15, 0.0, 1.5) == pytest.approx(190.0)  # peak in the middle of the window
    assert drive.force(0.125, 0.0, 1.5) == pytest.approx(130.0)  # half way up
    assert drive.force(0.25, 0.0, 1.5) == 70.0


@pytest.mark.parametrize(
    "velocity, exponent, factor", [(1.5, 2.0, 1.0), (3.0, 0.0, 1.0), (3.0, 1.0, 2.0), (3.0, 2.0, 4.0), (0.75, 1.0, 0.5)]
)
def test_the_pulse_scales_with_speed_over_the_reference_velocity(paper_config, velocity, exponent, factor):
    assert paper_config.drive.pulse_reference_velocity == 1.5  # the paper set's: Fig. 5a's speed
    drive = law(paper_config, velocity, exponent)
    assert drive.force(0.15, 0.0, velocity) - 70.0 == pytest.approx(120.0 * factor)


def test_a_position_trigger_follows_the_body_not_the_clock(paper_config):
    drive = DriveLaw(
        paper_config.replace(
            **{
                "drive.pulse_trigger": "position",
                "drive.mode": "paper",
                "drive.pulse_amplitude": 120.0,
                "drive.velocity": 1.5,
            }
        )
    )
    drive.install(70.0, [(0.1, 0.2)])  # predicted at 1.5 m/s: the body between 0.15 m and 0.30 m
    assert drive.force(0.15, 0.225, 1.5) == pytest.approx(190.0)  # on time and in place
    assert drive.force(0.15, 0.10, 1.0) == 70.0  # a slowed PIG: not there yet, no pulse
    assert drive.force(0.30, 0.225, 1.0) == pytest.approx(190.0)  # the pulse waits for the body


def test_the_drive_gives_no_force_until_its_steady_state_is_installed_once(paper_config):
    drive = DriveLaw(paper_config.replace(**{"drive.mode": "constant_force", "drive.force": 5.0}))
    assert not drive.installed and drive.force(0.1, 0.0, 1.5) == 0.0  # the preload: a static solve, no drive
    drive.install(70.0, [(0.1, 0.2)])
    assert drive.installed and drive.force(0.1, 0.0, 1.5) == 75.0
    assert drive.pulse_windows == ((0.1, 0.2),)
    with pytest.raises(RuntimeError, match="once"):
        drive.install(80.0, [])
    assert drive.force(0.1, 0.0, 1.5) == 75.0  # the refused second install changed nothing
