"""A bead train's drawings: every bead of ``weld.train`` in the Exudyn pipe graphics and in the matplotlib
side view's wall, a single-bead case drawn as before. No solved case (the graphics data only, no window)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.geometry import WeldBead
from pig_exudyn.viz.exudyn_graphics import BEAD_COLOR, PIPE_COLOR, bead_heights, pipe_graphics, revolved_surface
from pig_exudyn.viz.renderers import side_view_wall

PAPER = resolve_config(load_parameter_set("paper"))
TRAIN = ((0.5, 0.002), (2.0, 0.003), (3.5, 0.0), (4.1, 0.0015))  #: crests [m] and heights [m], one of no height
TRAINED = PAPER.replace(**{"weld.train": TRAIN})
L, R = PAPER.weld.length, PAPER.pipe.radius  #: [m] bead length, pipe radius


def rings(graphics: list[dict], color) -> list[np.ndarray]:
    """The points (n, 3) [m] of the items drawn in ``color`` (either alpha), in drawing order."""
    return [np.asarray(g["points"], dtype=float) for g in graphics if np.allclose(g["colors"][0][:3], color[:3])]


def radius(points: np.ndarray) -> np.ndarray:
    """Distance [m] of each point from the pipe axis."""
    return np.hypot(points[:, 1], points[:, 2])


# ----------------------------------------------------------------- the Exudyn pipe graphics


def test_pipe_graphics_draw_a_ring_at_every_bead_of_a_train():
    graphics = pipe_graphics(TRAINED, (-0.25, 5.0))
    drawn = [(x, h) for x, h in TRAIN if h > 0.0]  # the bead of no height adds no item
    assert len(graphics) == 2 * (2 * len(drawn) + 1)  # far and near half of each ring and of the wall between
    beads = rings(graphics, BEAD_COLOR)
    assert len(beads) == 2 * len(drawn)
    for (crest, height), points in zip([b for b in drawn for _ in range(2)], beads):
        assert points[:, 0].min() == pytest.approx(crest - 0.5 * L) and points[:, 0].max() == pytest.approx(
            crest + 0.5 * L
        )
        assert R - radius(points).min() == pytest.approx(height, rel=1e-9)  # the crest's height, at the ring's middle


def test_the_wall_between_the_beads_is_plain_and_the_pieces_close_up():
    graphics = pipe_graphics(TRAINED, (-0.25, 5.0))
    walls = rings(graphics, PIPE_COLOR)
    for points in walls:
        assert np.allclose(radius(points), R, rtol=0.0, atol=1e-12)  # no bump between the beads
    far = [np.asarray(g["points"])[:, 0] for g in graphics[::2]]  # the far halves, by increasing x
    starts, ends = [x.min() for x in far], [x.max() for x in far]
    assert starts[0] == -0.25 and ends[-1] == 5.0
    assert np.allclose(starts[1:], ends[:-1], rtol=0.0, atol=1e-15)  # wall, ring, wall, ...: no gap, no overlap


def test_a_bead_not_wholly_in_the_drawn_pipe_gets_no_ring():
    beads = rings(pipe_graphics(TRAINED, (0.0, 4.1)), BEAD_COLOR)  # the last crest at the pipe's end
    crests = sorted({round(0.5 * (p[:, 0].min() + p[:, 0].max()), 9) for p in beads})
    assert crests == [0.5, 2.0]


def test_the_single_bead_is_drawn_as_before():
    """Wall, bead ring of 13 stations across the bead, wall; radii from the bead itself (the one-bead drawing)."""
    w, x0, x1 = PAPER.weld, -0.25, 0.75
    xb = np.linspace(w.position - 0.5 * w.length, w.position + 0.5 * w.length, 13)
    parts = [(np.array([x0, xb[0]]), PIPE_COLOR), (xb, BEAD_COLOR), (np.array([xb[-1], x1]), PIPE_COLOR)]
    graphics = pipe_graphics(PAPER, (x0, x1))
    assert len(graphics) == 6
    halves = (((0.0, math.pi), 1.0), ((math.pi, 2.0 * math.pi), 0.18))
    expected = [(xs, c, half) for xs, c in parts for half in halves]
    for got, (xs, color, (phi_range, alpha)) in zip(graphics, expected):
        points, triangles = revolved_surface(xs, R - WeldBead.from_config(PAPER).height_at(xs), phi_range)
        assert np.array_equal(np.asarray(got["points"]), points)
        assert np.array_equal(np.asarray(got["triangles"]), triangles)
        assert np.array_equal(np.asarray(got["colors"])[0], color[:3] + [alpha])


def test_a_one_bead_train_at_the_single_bead_draws_the_same_pipe():
    w = PAPER.weld
    one = PAPER.replace(**{"weld.train": ((w.position, w.height),)})
    for got, single in zip(pipe_graphics(one, (-0.25, 0.75)), pipe_graphics(PAPER, (-0.25, 0.75)), strict=True):
        assert all(np.array_equal(np.asarray(got[k]), np.asarray(single[k])) for k in single)


def test_no_bead_leaves_one_plain_wall():
    graphics = pipe_graphics(PAPER.replace(**{"weld.height": 0.0}), (-0.25, 0.75))
    assert len(graphics) == 2 and not rings(graphics, BEAD_COLOR)


# ----------------------------------------------------------------- the matplotlib side view's wall


def bumps(x: np.ndarray, height: np.ndarray) -> list[tuple[float, float]]:
    """(crest position [m], peak height [m]) of each run of positive height along the wall line."""
    up = np.flatnonzero(np.diff(np.r_[0, (height > 0.0).astype(int), 0]))
    return [(x[a + np.argmax(height[a:b])], height[a:b].max()) for a, b in zip(up[::2], up[1::2])]


def test_the_side_views_wall_has_a_bump_at_every_bead_in_view_and_none_between():
    extent = (-0.25, 2.5)
    shown, x = side_view_wall(TRAINED, extent)
    assert [b.position for b in shown] == [0.5, 2.0]  # 3.5 and 4.1 lie outside the drawn pipe
    assert x.min() == extent[0] and x.max() == extent[1] and np.all(np.diff(x) > 0.0)
    found = bumps(x, bead_heights(shown, x))
    assert len(found) == 2
    for (crest, peak), (x_w, h) in zip(found, TRAIN[:2]):
        assert crest == pytest.approx(x_w, abs=L / 50) and peak == pytest.approx(h, rel=1e-3)  # finely sampled


def test_the_side_views_wall_of_a_single_bead_is_unchanged():
    w, (lo, hi) = PAPER.weld, (-0.25, 0.75)
    shown, x = side_view_wall(PAPER, (lo, hi))
    before = np.union1d(np.linspace(lo, hi, 200), np.linspace(w.position - w.length, w.position + w.length, 101))
    assert np.array_equal(x, before) and [b.position for b in shown] == [w.position]
    assert np.array_equal(bead_heights(shown, x), WeldBead.from_config(PAPER).height_at(x))


def test_bead_heights_add_up_the_beads():
    beads = (WeldBead(0.002, L, 0.5), WeldBead(0.003, L, 2.0))
    x = np.array([0.5, 1.0, 2.0, 2.0 + 0.25 * L])
    assert np.array_equal(bead_heights(beads, x), beads[0].height_at(x) + beads[1].height_at(x))
    assert bead_heights(beads, 2.0) == pytest.approx(0.003) and bead_heights(beads, 1.0) == 0.0
