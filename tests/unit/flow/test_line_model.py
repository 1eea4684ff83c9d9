"""The reduced line: a rigid PIG in the flow over a whole line, braked by its features' passage work."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.flow import GasMedium, PigFlowLine, PipeWall
from pig_exudyn.flow.line_model import LineDrive, LineFeatureWindow, run_line

GAS = GasMedium(molar_mass=0.0174, compressibility_factor=0.88, heat_capacity_ratio=1.3, temperature=288.0,
                viscosity=1.1e-5, process="isentropic")  # fmt: skip
PIPE = PipeWall(inner_diameter=0.1, roughness=4.5e-5)
MASS, FRICTION, V0 = 3.3, 70.0, 2.0  # [kg], [N], [m/s]: the paper's PIG at its steady friction
OFFSETS = (0.08, -0.08)  # [m] the paper set's discs


def _flow(length: float, slope_force: float = 0.0, cell: float = 2.0) -> PigFlowLine:
    flow = PigFlowLine(GAS, PIPE, upstream_length=50.0, downstream_length=length + 50.0,
                       upstream_cells=math.ceil(50.0 / cell), downstream_cells=math.ceil((length + 50.0) / cell),
                       pig_length=0.2, reference_pressure=5e6, resolve_pig=False)  # fmt: skip
    flow.set_steady(V0, (FRICTION + slope_force) / PIPE.area, 5e6)
    return flow


def _drive(angle: float = 0.0) -> LineDrive:
    return LineDrive(MASS, FRICTION, OFFSETS, lambda x: angle, 9.81)


def _run(length, features=(), work=lambda f, v: (0.0, 0.0), flow=None, drive=None, max_time=None):
    return run_line(
        flow or _flow(length), drive or _drive(), list(features), work, start_velocity=V0, length=length,
        max_time=max_time or 10.0 * length / V0,
    )  # fmt: skip


def test_a_line_without_features_runs_at_its_steady_speed():
    history = _run(100.0)
    drift = np.max(np.abs(history.velocity / V0 - 1.0))
    print(f"100 m, no features: arrival {history.arrival_time_s:.6f} s (L / v0 = 50 s), drift {drift:.2e}")
    assert drift < 0.005
    assert history.arrival_time_s == pytest.approx(100.0 / V0, rel=0.005)
    assert history.crossings == ()


def test_a_feature_of_no_work_changes_nothing_but_the_steps():
    plain = _run(30.0)
    window = LineFeatureWindow(0, "girth_weld", 12.2, 0.006)
    with_feature = _run(30.0, [window])
    assert len(with_feature.crossings) == 1 and with_feature.steps > plain.steps
    assert with_feature.arrival_time_s == pytest.approx(plain.arrival_time_s, rel=1e-4)


def test_the_brake_takes_the_tables_work_and_its_momentum_is_work_over_speed():
    window = LineFeatureWindow(0, "girth_weld", 12.2, 0.006)
    history = _run(30.0, [window], work=lambda f, v: (0.5, 0.3))
    crossing = history.crossings[0]
    assert crossing.work_j == (0.5, 0.3)
    assert crossing.entry_speed_m_s == pytest.approx(V0, rel=0.005)
    # at a near-steady speed through both 12 mm windows the impulse is the work over the speed
    print(f"impulse {crossing.impulse_n_s:.5f} N s against W / v = {0.8 / crossing.entry_speed_m_s:.5f} N s")
    assert crossing.impulse_n_s == pytest.approx(0.8 / crossing.entry_speed_m_s, rel=0.03)
    assert crossing.exit_speed_m_s < crossing.entry_speed_m_s  # the PIG came out slower
    assert history.arrival_time_s > _run(30.0).arrival_time_s  # and arrived later


def test_gravity_acts_along_an_inclined_line():
    angle, length = math.radians(2.0), 20.0
    slope = MASS * 9.81 * math.sin(angle)
    balanced = _run(length, flow=_flow(length, slope), drive=_drive(angle))
    assert np.max(np.abs(balanced.velocity / V0 - 1.0)) < 0.005  # a steady state that includes the slope holds
    level_start = _flow(length, 0.0)
    c = level_start.face_coefficients()
    # the same PIG started as if level slows uphill; the medium answers by A (Z_up + Z_dn) per m/s
    answer = slope / (PIPE.area * (c.upstream_impedance + c.downstream_impedance))
    unbalanced = _run(length, flow=level_start, drive=_drive(angle))
    drop = balanced.velocity.min() - unbalanced.velocity.min()
    print(f"uphill 2 deg: slowed by {drop:.2e} m/s, the medium's answer to the slope {answer:.2e} m/s")
    assert 0.5 * answer < drop < 3.0 * answer


def test_a_feature_the_drive_cannot_pay_holds_the_pig_until_the_pressure_builds_then_it_surges():
    window = LineFeatureWindow(0, "girth_weld", 5.0, 0.006)
    # 20 J over 12 mm is a 1.7 kN brake, 24 times the steady drive: the PIG stops in the window
    history = _run(12.0, [window], work=lambda f, v: (20.0, 0.0), max_time=120.0)
    crossing = history.crossings[0]
    assert history.velocity.min() < 0.01 * V0
    assert math.isfinite(history.arrival_time_s)  # the inlet kept delivering: the pressure pushed it over
    assert history.velocity.max() > 1.2 * V0  # and the compressed gas drove it above its set speed
    held = history.pressure_rear - history.pressure_front
    assert held.max() > 10.0 * FRICTION / PIPE.area
    assert crossing.exit_time_s > crossing.entry_time_s


def test_regridding_keeps_the_cells_and_the_step_near_the_target():
    length, margin, cell = 160.0, 20.0, 4.0  # [m]: the outlet's margin short, so the downstream cells would shrink 9x

    def flow(target):
        line = PigFlowLine(GAS, PIPE, upstream_length=margin, downstream_length=length + margin,
                           upstream_cells=round(margin / target), downstream_cells=round((length + margin) / target),
                           pig_length=0.2, reference_pressure=5e6, resolve_pig=False)  # fmt: skip
        line.set_steady(V0, FRICTION / PIPE.area, 5e6)
        return line

    def run(target, regrid):
        return run_line(flow(target), _drive(), [], lambda f, v: (0.0, 0.0), start_velocity=V0, length=length,
                        max_time=10.0 * length / V0, cell_length=target if regrid else None)  # fmt: skip

    start = flow(cell)
    fastest = np.max(np.abs(start.velocities()) + start.eos.sound_speed(start.densities())) + V0  # |u| + c + |w|
    regridded, fine, stretched = run(cell, True), run(0.5 * cell, True), run(cell, False)
    # CFL: a step is cfl dx / (|u| + c + |w|); regridded, the smallest cells (downstream) shrink from the target
    # to target / 1.5 between regrids, the mean of 1 / dx over that linear shrink is 1.5 ln(1.5) / (0.5 target)
    # = 1.22 / target, so 1.3 / target bounds it
    bound = 1.3 * regridded.arrival_time_s / (0.9 * cell / fastest)
    change = abs(regridded.arrival_time_s / fine.arrival_time_s - 1.0)
    print(f"regridded: {regridded.steps} steps (bound {bound:.0f}), {regridded.regrids} regrids, arrival "
          f"{regridded.arrival_time_s:.6f} s; half cells {fine.arrival_time_s:.6f} s (change {change:.1e}); "
          f"stretched: {stretched.steps} steps, arrival {stretched.arrival_time_s:.6f} s")  # fmt: skip
    assert regridded.regrids > 0 and stretched.regrids == 0
    assert change < 1e-4
    assert regridded.steps <= bound
    assert regridded.steps < 0.6 * stretched.steps


def test_past_a_bore_step_each_disc_slides_at_its_new_friction_and_the_pressure_carries_it():
    """A step adding 12 N to the front disc's friction and 18 N to the rear's at 20 m: each disc's share
    changes as it passes the step's centre, and once the line has settled the PIG runs at the inlet's
    speed again, pushed by the pressure difference of the new friction, (F0 + 30 N) / A."""
    step = LineFeatureWindow(0, "bore_step", 20.0, 1e-3)
    drive = LineDrive(MASS, FRICTION, OFFSETS, lambda x: 0.0, 9.81, friction_steps=((20.0, (12.0, 18.0)),))
    for centre, friction in ((19.0, FRICTION), (19.95, FRICTION + 12.0), (20.1, FRICTION + 30.0)):
        drive.position = centre
        assert drive.friction() == pytest.approx(friction), centre
    history = _run(100.0, [step], drive=drive)
    slowest = float(np.min(history.velocity))
    settled = history.position > 90.0
    speed = float(np.mean(history.velocity[settled]))
    push = float(np.mean((history.pressure_rear - history.pressure_front)[settled])) * PIPE.area
    print(f"slowest {slowest:.4f} m/s past the step, settled {speed:.4f} m/s, push {push:.3f} N")
    assert slowest < 0.97 * V0  # the higher friction first slows the PIG (the gas behind must compress)
    assert speed == pytest.approx(V0, rel=0.01)
    assert push == pytest.approx(FRICTION + 30.0, rel=0.01)
