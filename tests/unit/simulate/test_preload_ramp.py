"""The preload's friction ramp: the shipped stages where Newton converges, halved where it does not."""

from __future__ import annotations

from contextlib import contextmanager
from types import SimpleNamespace

import exudyn as exu
import pytest

from pig_exudyn.errors import SimulationError
from pig_exudyn.simulate import preload


class FakeSystem:
    """A system whose static solve fails when the friction jumps more than ``max_jump`` from the last equilibrium."""

    def __init__(self, max_jump: float):
        self.max_jump, self.reached, self.tried, self.accepted, self.now = max_jump, 0.0, [], [], None
        self.config = SimpleNamespace()
        self.mbs = SimpleNamespace(SolveStatic=self._solve, systemData=None)

    @contextmanager
    def contact_phase(self, phase):
        self.now = phase
        yield

    def _solve(self, settings):
        fraction = self.now
        self.tried.append(fraction)
        if fraction - self.reached > self.max_jump + 1e-12:
            raise exu.ExudynError("SolveStatic terminated due to errors")
        self.reached = fraction
        self.accepted.append(fraction)


@pytest.fixture
def fake(monkeypatch):
    monkeypatch.setattr(preload, "static_settings", lambda cfg: None)
    monkeypatch.setattr(preload, "sliding_phase", lambda cfg, fraction: fraction)
    monkeypatch.setattr(preload, "_make_initial", lambda mbs: None)
    monkeypatch.setattr(preload, "folding_hint", lambda cfg: "")
    return FakeSystem


def test_a_converging_case_takes_exactly_the_shipped_ramp(fake):
    system = fake(max_jump=1.0)
    preload._solve_preload(system)
    assert system.tried == list(preload.FRICTION_RAMP)


def test_a_failed_stage_is_retried_at_half_the_step_from_the_last_equilibrium(fake):
    system = fake(max_jump=0.1)
    preload._solve_preload(system)
    assert system.reached == 1.0
    # 0.25 fails; 0.125 fails; 0.0625 holds, then 0.125 ... every accepted step <= 0.1
    assert system.tried[:4] == [0.0, 0.25, 0.125, 0.0625]
    steps = [b - a for a, b in zip(system.accepted, system.accepted[1:])]
    assert system.accepted[-1] == 1.0 and max(steps) <= 0.1 and min(steps) > 0.0
    assert set(preload.FRICTION_RAMP) <= set(system.accepted)  # the shipped stages are still passed through


def test_it_gives_up_below_the_smallest_stage_with_the_friction_it_failed_at(fake):
    system = fake(max_jump=preload.MIN_FRICTION_STAGE / 4)
    with pytest.raises(SimulationError, match=r"failed at \d+% friction"):
        preload._solve_preload(system)
    assert min(b - a for a, b in zip(system.tried, system.tried[1:]) if b > a) >= preload.MIN_FRICTION_STAGE - 1e-12


def test_the_first_stage_is_not_halved(fake):
    system = fake(max_jump=-1.0)  # even friction 0 fails: there is no equilibrium to halve from
    with pytest.raises(SimulationError, match="failed at 0% friction"):
        preload._solve_preload(system)
    assert system.tried == [0.0]


class FakeRamp:
    """A system whose static solve fails when the interference share jumps more than ``max_jump``."""

    def __init__(self, max_jump: float, interference: float = 2e-3):
        self.max_jump, self.interference, self.reached, self.tried, self.now = max_jump, interference, 0.25, [], None
        self.config = SimpleNamespace(
            disc=SimpleNamespace(interference=interference), drive=SimpleNamespace(velocity=1.5)
        )
        data = SimpleNamespace(SetODE2Coordinates=lambda q, configuration: None)
        self.mbs = SimpleNamespace(SolveStatic=self._solve, systemData=data)

    @contextmanager
    def contact_phase(self, phase):
        self.now = phase
        yield

    def _solve(self, settings):
        share = 1.0 - self.now.wall_offset / self.interference
        self.tried.append(round(share, 6))
        if share - self.reached > self.max_jump + 1e-12:
            raise exu.ExudynError("SolveStatic terminated due to errors")
        self.reached = share


@pytest.fixture
def ramp(monkeypatch):
    monkeypatch.setattr(preload, "static_settings", lambda cfg: None)
    monkeypatch.setattr(preload, "_make_initial", lambda mbs: None)
    monkeypatch.setattr(preload, "folding_hint", lambda cfg: "")
    first = []
    monkeypatch.setattr(preload, "_precompress_discs", lambda system, interference=None: first.append(interference))
    monkeypatch.setattr(preload, "_solve_preload", lambda system, wall_offset=0.0: first.append(wall_offset))
    return FakeRamp, first


def test_the_interference_ramp_starts_at_a_quarter_and_halves_a_stage_that_fails(ramp):
    fake, first = ramp
    system = fake(max_jump=0.2)
    preload._ramp_interference(system, None)
    assert first == [pytest.approx(0.5e-3), pytest.approx(1.5e-3)]  # a quarter pressed, the friction ramped there
    assert system.reached == 1.0 and system.now.friction_scale == 1.0  # full friction at every stage
    # every step of 0.25 fails and is halved: 0.375 then 0.5; 0.625 then 0.75; 0.875 then 1.0
    assert system.tried == [0.5, 0.375, 0.5, 0.75, 0.625, 0.75, 1.0, 0.875, 1.0]


def test_the_interference_ramp_gives_up_naming_the_share_it_failed_at(ramp):
    fake, _ = ramp
    # halved from 0.5 towards the quarter: 0.375, 0.3125, 0.28125, 0.265625, the next step under 1/64
    with pytest.raises(SimulationError, match=r"failed at 27% of the interference"):
        preload._ramp_interference(fake(max_jump=0.0), None)
