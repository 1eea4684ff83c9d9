"""A bore step's drawings: the Exudyn pipe graphics' upstream cylinder, taper cone and downstream cylinder,
and the matplotlib side view's and zoom's wall line on the stepped bore; a case without a step drawn as
before. No solved case (the graphics data and bare matplotlib axes only, no window)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.geometry import BoreStep, weld_beads
from pig_exudyn.viz.exudyn_graphics import (
    BEAD_COLOR,
    PIPE_COLOR,
    bead_heights,
    pipe_graphics,
    wall_pieces,
    wall_radii,
)
from pig_exudyn.viz.renderers import draw_side_wall, draw_zoom_wall, side_view_wall, step_in_view

PAPER = resolve_config(load_parameter_set("paper"))
STEPPED = resolve_config(load_parameter_set("paper"), {"pipe.step": "-2 mm", "pipe.step_position": "0.3 m"})
STEP = BoreStep.from_config(STEPPED)
R, DS = PAPER.pipe.radius, -2e-3  #: [m] R0 and the step
H, L = PAPER.weld.height, PAPER.weld.length  #: [m] the bead (crest at 0.5 m, past the step)
PURPLE = "tab:purple"


def radius(points: np.ndarray) -> np.ndarray:
    """Distance [m] of each point from the pipe axis."""
    return np.hypot(points[:, 1], points[:, 2])


def far_halves(graphics: list[dict], color) -> list[np.ndarray]:
    """The points (n, 3) [m] of the opaque far halves drawn in ``color``, by increasing x."""
    return [
        np.asarray(g["points"], dtype=float)
        for g in graphics
        if np.allclose(g["colors"][0][:3], color[:3]) and g["colors"][0][3] == 1.0
    ]


def test_the_step_case_resolves_to_a_narrowing_taper_of_30_degrees():
    assert STEP.exists and STEP.step == pytest.approx(DS) and STEP.start == pytest.approx(0.3)
    assert STEP.end - STEP.start == pytest.approx(2e-3 / math.tan(math.radians(30.0)))


# ----------------------------------------------------------------- the Exudyn pipe graphics


def test_pipe_graphics_draw_the_upstream_wall_the_cone_and_the_downstream_wall():
    graphics = pipe_graphics(STEPPED, (-0.25, 0.75))
    walls = far_halves(graphics, PIPE_COLOR)
    assert len(graphics) == 2 * 5 and len(walls) == 4  # upstream wall, cone, downstream wall, bead ring, wall
    upstream, cone, downstream, _ = walls
    assert upstream[:, 0].min() == -0.25 and upstream[:, 0].max() == STEP.start
    assert np.allclose(radius(upstream), R, rtol=0.0, atol=1e-12)
    assert cone[:, 0].min() == STEP.start and cone[:, 0].max() == STEP.end
    at_start, at_end = cone[cone[:, 0] == STEP.start], cone[cone[:, 0] == STEP.end]
    assert np.allclose(radius(at_start), R, atol=1e-12) and np.allclose(radius(at_end), R + DS, atol=1e-12)
    assert downstream[:, 0].min() == STEP.end and downstream[:, 0].max() == pytest.approx(0.5 - 0.5 * L)
    assert np.allclose(radius(downstream), R + DS, rtol=0.0, atol=1e-12)


def test_the_bead_past_the_step_sits_on_the_narrower_bore():
    graphics = pipe_graphics(STEPPED, (-0.25, 0.75))
    (ring,) = far_halves(graphics, BEAD_COLOR)
    assert (R + DS) - radius(ring).min() == pytest.approx(H, rel=1e-9)  # its crest H above the downstream wall
    assert np.allclose(radius(far_halves(graphics, PIPE_COLOR)[-1]), R + DS, atol=1e-12)  # the wall after it too
    far = [np.asarray(g["points"])[:, 0] for g in graphics[::2]]  # every piece's far half, by increasing x
    assert np.allclose([x.min() for x in far[1:]], [x.max() for x in far[:-1]], rtol=0.0, atol=1e-15)  # no gap


def test_a_widening_step_draws_a_wider_downstream_wall():
    widening = STEPPED.replace(**{"pipe.step": 0.4e-3})
    walls = far_halves(pipe_graphics(widening, (-0.25, 0.75)), PIPE_COLOR)
    assert np.allclose(radius(walls[0]), R) and np.allclose(radius(walls[2]), R + 0.4e-3, atol=1e-12)


def test_a_step_outside_the_drawn_pipe_leaves_the_plain_wall():
    """A step beyond the pipe's end draws exactly the pipe of no step; one before its start only narrows it."""
    later, plain = pipe_graphics(STEPPED, (-0.25, 0.25)), pipe_graphics(PAPER, (-0.25, 0.25))
    for got, before in zip(later, plain, strict=True):
        assert all(np.array_equal(np.asarray(got[k]), np.asarray(before[k])) for k in before)
    walls = far_halves(pipe_graphics(STEPPED, (0.31, 0.75)), PIPE_COLOR)
    assert len(walls) == 2 and all(np.allclose(radius(w), R + DS, atol=1e-12) for w in walls)


def test_wall_pieces_are_cut_at_the_tapers_ends_only_when_inside():
    assert [tuple(p) for p in wall_pieces(0.0, 1.0, STEP)] == [(0.0, 0.3), (0.3, STEP.end), (STEP.end, 1.0)]
    assert [tuple(p) for p in wall_pieces(0.0, 0.2, STEP)] == [(0.0, 0.2)]
    assert [tuple(p) for p in wall_pieces(0.0, 1.0, BoreStep.from_config(PAPER))] == [(0.0, 1.0)]


def test_wall_radii_follow_the_stepped_bore_less_the_beads_and_scale_its_deviations():
    beads = weld_beads(STEPPED)
    x = np.array([0.2, STEP.start, 0.5 * (STEP.start + STEP.end), STEP.end, 0.4, 0.5])
    expected = np.array([R, R, R + 0.5 * DS, R + DS, R + DS, R + DS - H])
    assert np.allclose(wall_radii(STEP, beads, x), expected, rtol=0.0, atol=1e-12)
    assert np.allclose(wall_radii(STEP, beads, x, 10.0), R + 10.0 * (expected - R), rtol=0.0, atol=1e-12)


def test_wall_radii_without_a_step_are_the_plain_walls_arithmetic():
    beads, x = weld_beads(PAPER), np.linspace(0.45, 0.55, 101)
    plain = BoreStep.from_config(PAPER)
    assert np.array_equal(wall_radii(plain, beads, x), R - bead_heights(beads, x))
    assert np.array_equal(wall_radii(plain, beads, x, 10.0), R - 10.0 * bead_heights(beads, x))


# ----------------------------------------------------------------- the matplotlib side view and zoom


def wall_line(ax) -> tuple[np.ndarray, np.ndarray]:
    """(x [m], z [m]) of the side view's upper wall line, the first line drawn."""
    x, z = ax.lines[0].get_data()
    return np.asarray(x), np.asarray(z)


def dotted(ax, color: str) -> list[float]:
    """x [m] of the vertical dotted lines of ``color``."""
    from matplotlib.colors import same_color

    return [
        float(line.get_xdata()[0])
        for line in ax.lines
        if line.get_linestyle() == ":" and same_color(line.get_color(), color)
    ]


def test_the_side_views_wall_line_samples_the_taper_and_its_corners():
    _, x = side_view_wall(STEPPED, (-0.25, 0.75))
    across = x[(x >= STEP.start) & (x <= STEP.end)]
    assert across[0] == STEP.start and across[-1] == STEP.end and across.size >= 21
    _, plain = side_view_wall(PAPER, (-0.25, 0.75))
    assert np.array_equal(side_view_wall(STEPPED, (-0.25, 0.25))[1], side_view_wall(PAPER, (-0.25, 0.25))[1])
    assert plain.size < x.size


@pytest.mark.parametrize("exaggeration", [1.0, 10.0])
def test_the_side_views_wall_is_at_r0_before_the_step_and_r0_plus_step_after(exaggeration):
    ax = Figure().add_subplot()
    draw_side_wall(ax, STEPPED, (-0.25, 0.75), exaggeration)
    x, z = wall_line(ax)
    before, after = (x > 0.0) & (x < STEP.start), (x > STEP.end) & (x < 0.45)
    assert np.allclose(z[before], R, rtol=0.0, atol=1e-12)
    assert np.allclose(z[after], R + exaggeration * DS, rtol=0.0, atol=1e-12)
    middle = np.interp(0.5 * (STEP.start + STEP.end), x, z)
    assert middle == pytest.approx(R + 0.5 * exaggeration * DS, abs=1e-9)  # the taper between, straight
    lower_x, lower_z = ax.lines[1].get_data()
    assert np.array_equal(lower_z, -z) and np.array_equal(lower_x, x)  # the other side mirrored
    assert dotted(ax, PURPLE) == [pytest.approx(0.5 * (STEP.start + STEP.end))]
    assert dotted(ax, "tab:orange") == [pytest.approx(0.5)]  # the bead's crest still marked


def test_a_step_outside_the_side_view_is_neither_drawn_nor_marked():
    ax = Figure().add_subplot()
    draw_side_wall(ax, STEPPED, (-0.25, 0.25), 10.0)
    assert np.allclose(wall_line(ax)[1][wall_line(ax)[0] < 0.4], R) and dotted(ax, PURPLE) == []


def test_the_side_view_without_a_step_draws_as_before():
    """The artists the side view drew before the step: the fill and line of each side, a dotted line per bead."""
    e, extent = 10.0, (-0.25, 0.75)
    ax, old = Figure().add_subplot(), Figure().add_subplot()
    draw_side_wall(ax, PAPER, extent, e)
    shown, x = side_view_wall(PAPER, extent)
    bead = e * bead_heights(weld_beads(PAPER), x)
    for sign in (1.0, -1.0):
        old.fill_between(x, sign * (R - bead), sign * (R + 0.006), color="0.6", lw=0)
        old.plot(x, sign * (R - bead), color="0.3", lw=0.8)
    for b in shown:
        old.axvline(b.position, color="tab:orange", lw=0.8, ls=":")
    assert len(ax.lines) == len(old.lines) and len(ax.collections) == len(old.collections) == 2
    for got, want in zip(ax.lines, old.lines):
        assert np.array_equal(np.asarray(got.get_xydata()), np.asarray(want.get_xydata()))
    for got, want in zip(ax.collections, old.collections):
        assert all(np.array_equal(p.vertices, q.vertices) for p, q in zip(got.get_paths(), want.get_paths()))


def test_the_zoom_draws_a_step_in_its_window_at_true_scale():
    ax = Figure().add_subplot()
    draw_zoom_wall(ax, STEPPED, (0.28, 0.32))
    x, r = (np.asarray(v) for v in ax.lines[0].get_data())
    assert np.allclose(r[x < STEP.start], R, atol=1e-12) and np.allclose(r[x > STEP.end], R + DS, atol=1e-12)
    assert STEP.start in x and STEP.end in x and dotted(ax, PURPLE) == [pytest.approx(0.5 * (STEP.start + STEP.end))]


def test_the_zoom_without_a_step_draws_as_before():
    window = (0.48, 0.52)
    ax = Figure().add_subplot()
    draw_zoom_wall(ax, PAPER, window)
    x = np.linspace(*window, 800)
    assert len(ax.lines) == 1 and np.array_equal(
        ax.lines[0].get_xydata(), np.column_stack([x, R - bead_heights(weld_beads(PAPER), x)])
    )
    top = ax.collections[0].get_paths()[0].vertices[:, 1].max()
    assert top == R + 0.004


def test_step_in_view_needs_a_step_reaching_into_the_range():
    assert step_in_view(STEP, (0.0, 0.3)) and step_in_view(STEP, (0.301, 1.0)) and not step_in_view(STEP, (0.31, 1.0))
    assert not step_in_view(BoreStep.from_config(PAPER), (-1.0, 1.0))
