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
