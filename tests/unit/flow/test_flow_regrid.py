"""Regridding the two columns: conservative remap of the cell averages onto new uniform cells."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.flow import GasMedium, PigFlowLine, PipeWall
from pig_exudyn.flow.remap import remap_uniform

GAS = GasMedium(molar_mass=0.0174, compressibility_factor=0.88, heat_capacity_ratio=1.3, temperature=288.0,
                viscosity=1.1e-5, process="isentropic")  # fmt: skip
PIPE = PipeWall(inner_diameter=0.6, roughness=4.5e-5)


def _line(resolve_pig: bool = False) -> PigFlowLine:
    """Two 120 m columns of 60 cells, a bypass PIG, the inlet's mass flow ramped up by half over 0.1 s."""
    return PigFlowLine(GAS, PIPE, upstream_length=120.0, downstream_length=120.0, upstream_cells=60,
                       downstream_cells=60, pig_length=2.5, reference_pressure=5e6, bypass_area=0.02,
                       ramp_factor=1.5, ramp_time=0.1, resolve_pig=resolve_pig)  # fmt: skip


def _moved(steps: int = 300) -> PigFlowLine:
    """A flow far from uniform: the PIG runs at 5 m/s, then brakes to 1 m/s, while the inlet ramps up."""
    line = _line()
    line.set_steady(5.0, 5e4, 5e6)
    dt = 1e-3
    for k in range(steps):
        v = 5.0 - 4.0 * min(1.0, k / 150.0)
        line.advance((k + 1) * dt, line.displacement + v * dt)
    return line


def _totals(line: PigFlowLine) -> tuple[float, float, float, float]:
    """Mass [kg] and momentum [kg m/s] of the upstream and of the downstream column."""
    dx_u, dx_d = line.cell_lengths()
    nu, rho, u = line.upstream_cells, line.densities(), line.velocities()
    mom = rho * u
    area = line.area
    return (area * dx_u * rho[:nu].sum(), area * dx_u * mom[:nu].sum(),
            area * dx_d * rho[nu:].sum(), area * dx_d * mom[nu:].sum())  # fmt: skip


@pytest.mark.parametrize(("up", "down"), [(97, 211), (23, 41), (180, 60)])
def test_regrid_keeps_each_columns_mass_and_momentum(up, down):
    line = _moved()
    before = _totals(line)
    rho = line.densities()
    assert np.ptp(rho) > 1e-3 * rho.mean()  # the state is far from uniform: the remap has work to do
    assert all(abs(m) > 0.0 for m in before[1::2])
    line.regrid(up, down)
    assert (line.upstream_cells, line.downstream_cells) == (up, down)
    after = _totals(line)
    worst = max(abs(a / b - 1.0) for a, b in zip(after, before))
    print(f"{up}/{down} cells: largest relative change of a column's mass or momentum {worst:.1e}")
    assert worst < 1e-12


def test_the_next_step_after_a_regrid_reads_the_new_cells():
    line = _moved()
    coarse_step = line.stable_step
    line.regrid(2 * line.upstream_cells, 3 * line.downstream_cells)
    nu = line.upstream_cells
    c, rho = line.face_coefficients(), line.densities()
    assert (c.upstream_density, c.downstream_density) == (rho[nu - 1], rho[nu])  # the face cells' new values
    assert line.stable_step < 0.5 * coarse_step  # cells a third as long: a third of the step, about
    # the stable step is the kernel's own limit at the last wall velocity: just below it one sub-step, above two
    v = line.wall_velocity
    for share, substeps in ((0.99, 1), (1.01, 2)):
        trial = _moved()
        trial.regrid(line.upstream_cells, line.downstream_cells)
        dt = share * trial.stable_step
        trial.advance(trial.time + dt, trial.displacement + v * dt)
        assert trial.last_substeps == substeps


def test_a_uniform_column_is_unchanged_by_a_regrid():
    line = _line()
    line.set_steady(0.0, 0.0, 5e6)  # the PIG at rest, no pressure difference: both columns uniform at rest
    p0 = line.pressures()
    assert np.ptp(p0) == 0.0
    line.regrid(37, 113)
    p1 = line.pressures()
    assert p1.size == 150
    assert np.max(np.abs(p1 / p0[0] - 1.0)) < 1e-14
    assert np.all(line.velocities() == 0.0)


@pytest.mark.parametrize("factor", [2, 3, 5])
def test_refining_then_coarsening_back_returns_the_cells(factor):
    line = _moved()
    nu, nd = line.upstream_cells, line.downstream_cells
    rho, u = line.densities(), line.velocities()
    line.regrid(factor * nu, factor * nd)
    fine = line.densities()
    assert np.array_equal(fine[: factor * nu], np.repeat(rho[:nu], factor))  # nested: refining copies the cells
    line.regrid(nu, nd)
    worst = np.max(np.abs(line.densities() / rho - 1.0))
    print(f"factor {factor}: largest relative change of a density {worst:.1e}")
    assert worst < 1e-14
    np.testing.assert_allclose(line.velocities(), u, rtol=1e-13, atol=1e-15 * np.max(np.abs(u)))


def test_remap_is_the_exact_overlap_average():
    values = np.array([1.0, 4.0, 2.0])
    # 3 cells onto 2: the middle cell splits in halves
    assert remap_uniform(values, 2) == pytest.approx([(1.0 + 0.5 * 4.0) / 1.5, (0.5 * 4.0 + 2.0) / 1.5], rel=1e-15)
    assert remap_uniform(values, 1) == pytest.approx([values.mean()], rel=1e-15)
    assert remap_uniform(values, 3) is not values and np.array_equal(remap_uniform(values, 3), values)
    rng = np.random.default_rng(3)
    field = rng.random(101)
    for cells in (1, 7, 100, 102, 1000):
        assert math.fsum(remap_uniform(field, cells)) / cells == pytest.approx(math.fsum(field) / 101, rel=1e-14)


@pytest.mark.parametrize(("up", "down", "quantity"), [(1, 50, "upstream"), (50, 1.5, "downstream")])
def test_regrid_refuses_a_column_of_too_few_cells(up, down, quantity):
    line = _line()
    line.set_steady(2.0, 1e4, 5e6)
    with pytest.raises(ValueError, match=quantity):
        line.regrid(up, down)


def test_regrid_refuses_cells_longer_than_the_pig_and_a_flow_without_state():
    with pytest.raises(ValueError, match="no state"):
        _line().regrid(60, 60)
    line = _line(resolve_pig=True)
    line.set_steady(2.0, 1e4, 5e6)
    with pytest.raises(ValueError, match="PIG length"):
        line.regrid(40, 60)  # 3 m cells, the PIG 2.5 m
