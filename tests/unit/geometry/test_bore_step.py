"""The bore step's wall (pig_exudyn.geometry.bore_step): a tip sphere's contacts are its exact distance.

Reference: the distance of a point to the wall's meridian profile (two half-lines and the taper), found
by brute force on a 0.1 um grid; the tip sphere's penetration is ``r_t`` less it wherever it touches.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.geometry import BoreStep, bore_step_surfaces

RADIUS, TIP, START = 0.075, 3e-3, 0.1  #: [m] the paper's bore (Table 1) and tip (paper.yaml), a step at 0.1 m
TAPER = math.radians(30.0)  #: the steepest taper ASME B31.4/B31.8 allow


def _exact_penetration(step: BoreStep, x: float, r: float) -> float:
    """r_t less the distance of (x, r) to the wall profile, by brute force (a 0.1 um grid over +-6 mm)."""
    xs = np.linspace(x - 6e-3, x + 6e-3, 120_001)
    return TIP - float(np.min(np.hypot(xs - x, step.radius_at(xs) - r)))


@pytest.mark.parametrize("height", [-2e-3, -0.5e-3, 0.4e-3])
def test_the_deepest_contact_is_the_tip_spheres_exact_penetration_of_the_stepped_wall(height):
    step = BoreStep(height, START, TAPER, RADIUS)
    rng = np.random.default_rng(5)
    for _ in range(300):
        x = rng.uniform(START - 5e-3, step.end + 5e-3)
        r = step.radius_at(x) - TIP + rng.uniform(-1e-4, 3e-4)  # about a tip lying on the wall there
        first, second = bore_step_surfaces(x, r, TIP, RADIUS, height, START, TAPER)
        deepest = max(first[0], second[0])
        exact = _exact_penetration(step, x, r)
        if exact > 0.0 or deepest > 0.0:
            assert deepest == pytest.approx(exact, abs=2e-8), (x, r)


def test_each_contact_pushes_along_its_normal_into_the_pipe_with_a_unit_gradient():
    """The penetration of each term is a distance: its gradient (finite differences) is its unit normal."""
    for height in (-1e-3, 0.4e-3):
        step = BoreStep(height, START, TAPER, RADIUS)
        rng = np.random.default_rng(2)
        for _ in range(200):
            x = rng.uniform(START - 4e-3, step.end + 4e-3)
            r = step.radius_at(x) - TIP + rng.uniform(0.0, 2e-4)
            terms = bore_step_surfaces(x, r, TIP, RADIUS, height, START, TAPER)
            h = 1e-9
            for k, (pen, nx, nr, _) in enumerate(terms):
                if pen <= 1e-7:
                    continue
                dx = (bore_step_surfaces(x + h, r, TIP, RADIUS, height, START, TAPER)[k][0] - pen) / h
                dr = (bore_step_surfaces(x, r + h, TIP, RADIUS, height, START, TAPER)[k][0] - pen) / h
                assert math.hypot(nx, nr) == pytest.approx(1.0)
                assert (dx, dr) == pytest.approx((-nx, -nr), abs=1e-5)  # deeper against the normal
                assert nr < 0.0  # towards the axis: the wall pushes the tip inwards


def test_without_a_step_and_far_from_it_the_wall_is_the_plain_cylinder():
    for x, r in ((0.0, RADIUS - TIP + 1e-4), (0.2, RADIUS - TIP - 1e-4)):
        plain = (r + TIP - RADIUS, 0.0, -1.0, 0.0)
        assert bore_step_surfaces(x, r, TIP, RADIUS, 0.0, START, TAPER)[0] == plain
    narrowed = BoreStep(-1e-3, START, TAPER, RADIUS)
    first, second = bore_step_surfaces(
        narrowed.end + 2 * TIP, RADIUS - 1e-3 - TIP + 1e-4, TIP, RADIUS, -1e-3, START, TAPER
    )
    assert first == pytest.approx((1e-4, 0.0, -1.0, 0.0)) and second[0] <= 0.0


def _on_taper(x: float, r: float, height: float) -> bool:
    return any(t[0] > 0.0 and t[3] == 1.0 for t in bore_step_surfaces(x, r, TIP, RADIUS, height, START, TAPER))


@pytest.mark.parametrize("height", [-1e-3, 0.4e-3])
def test_a_tip_on_the_wall_touches_the_taper_exactly_over_its_contact_span(height):
    """A tip lying 0.1 um deep on the wall meets the taper at ``contact_span``'s first point and leaves it at
    its last: a narrowing's concave corner ``r_t tan(alpha/2)`` early, its convex edge rolled over; a
    widening's edge rolled over at the start, its concave corner ``r_t tan(alpha/2)`` late."""
    step, eps, deep = BoreStep(height, START, TAPER, RADIUS), 1e-6, 1e-7
    enter, leave = step.contact_span(TIP)
    upstream, downstream = RADIUS - TIP + deep, RADIUS + height - TIP + deep
    if height < 0.0:
        assert not _on_taper(enter - eps, upstream, height) and _on_taper(enter + eps, upstream, height)
        over_edge = RADIUS + height - math.sqrt(TIP**2 - eps**2) + deep  # rolling over the edge at the end
        assert _on_taper(leave - eps, over_edge, height) and not _on_taper(leave + eps, downstream, height)
    else:
        over_edge = RADIUS - math.sqrt(TIP**2 - eps**2) + deep  # rolling over the edge at the start
        assert not _on_taper(enter - eps, upstream, height) and _on_taper(enter + eps, over_edge, height)
        assert _on_taper(leave - eps, downstream, height) and not _on_taper(leave + eps, downstream, height)
    assert leave - enter == pytest.approx(abs(height) / math.tan(TAPER) + TIP * math.tan(0.5 * TAPER))


def test_the_radius_is_r0_before_the_taper_and_r0_plus_step_past_it():
    step = BoreStep(-2e-3, START, TAPER, RADIUS)
    assert step.radius_at(START - 1e-3) == RADIUS and step.radius_at(step.end + 1e-3) == pytest.approx(RADIUS - 2e-3)
    assert step.end - START == pytest.approx(2e-3 / math.tan(TAPER))  # 3.46 mm at 30 deg
    assert not BoreStep(0.0, START, TAPER, RADIUS).exists
