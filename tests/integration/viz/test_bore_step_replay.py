"""Replay of a case whose front disc passes a bore step: the stepped wall in a rendered frame's side view,
in the zoom's wall contact, and in the Exudyn graphics of the rebuilt system. No test needs a display.

One short case (26 ms at 1.5 m/s): a 2 mm narrowing at 0.09 m, just ahead of the front disc's tips
(0.08 m), so the front disc is past the taper at the end; the bead at 0.3 m, past the step, is never reached.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import same_color

from pig_exudyn.cli import main
from pig_exudyn.geometry import BoreStep
from pig_exudyn.viz.exudyn_graphics import _ground_object, add_graphics
from pig_exudyn.viz.renderers import MatplotlibRenderer
from pig_exudyn.viz.replay import pipe_extent
from pig_exudyn.workflows.viz import AnimationOptions, load_case

STUDY = """\
name: bore_step_viewer_test
parameters: paper
set: {weld.position: 0.3 m, drive.velocity: 1.5 m/s, pipe.step: -2 mm, pipe.step_position: 0.09 m}
solver: {end_time: 0.026 s}
cases:
  - {name: step}
"""
E = 10.0  #: [-] the side view's exaggeration


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    root = tmp_path_factory.mktemp("bore_step_viewer")
    study = root / "bore_step_viewer_test.yaml"
    study.write_text(STUDY)
    out = root / "result"
    assert main(["run", str(study), "--out", str(out), "--solution", "--no-progress", "--no-report"]) == 0
    return load_case(Path(out) / "step")


@pytest.fixture(scope="module")
def last_frame(case):
    """The renderer after drawing the case's last frame (the front disc past the taper)."""
    renderer = MatplotlibRenderer(case, AnimationOptions(view="both", exaggeration=E))
    image = renderer.render(float(case.times[-1]))
    yield renderer, image
    renderer.close()


def test_the_side_view_draws_the_narrower_bore_past_the_taper_and_marks_it(case, last_frame):
    renderer, image = last_frame
    step, r = BoreStep.from_config(case.config), case.config.pipe.radius
    x, z = (np.asarray(v) for v in renderer.side_ax.lines[0].get_data())
    assert np.allclose(z[x < step.start], r, rtol=0.0, atol=1e-12)
    assert np.allclose(z[(x > step.end) & (x < 0.25)], r + E * step.step, rtol=0.0, atol=1e-12)
    marks = [
        line.get_xdata()[0]
        for line in renderer.side_ax.lines
        if line.get_linestyle() == ":" and same_color(line.get_color(), "tab:purple")
    ]
    assert marks == [pytest.approx(0.5 * (step.start + step.end))]
    assert "step" in renderer.side_ax.get_title() and image.shape == (720, 960, 3)


def test_the_front_discs_top_tip_past_the_step_is_drawn_on_the_narrower_wall(case, last_frame):
    """Its drawn radial deviation is exaggerated like the wall's: a wall drawn at R0 would lie 18 mm off."""
    renderer, _ = last_frame
    x, z = (np.asarray(v) for v in renderer.side_ax.lines[0].get_data())
    step, tip_radius = BoreStep.from_config(case.config), case.config.contact.tip_radius
    top = [i for i in renderer.highlight if renderer.tip_patches[i].center[1] > 0.0]
    front = max(top, key=lambda i: renderer.tip_patches[i].center[0])
    tip_x, tip_z = renderer.tip_patches[front].center
    assert tip_x > step.end + tip_radius  # past the taper
    wall = np.interp(tip_x, x, z)
    assert wall - 2.0 * tip_radius < tip_z < wall  # the drawn tip reaches the drawn wall, not through it


def test_the_zoom_measures_the_tips_push_from_the_stepped_wall(last_frame):
    """True scale: the tip past the step is pushed into the 2 mm narrower bore by a fraction of a millimetre."""
    renderer, _ = last_frame
    pushed = float(re.search(r"pushed in (-?[\d.]+) mm", renderer.zoom_text.get_text()).group(1))
    assert abs(pushed) < 1.0  # measured from R0 it would be about 1.6 mm


def test_the_exudyn_pipe_has_the_cone_between_the_two_walls(case):
    add_graphics(case.system, pipe_extent(case))
    (drawn,) = case.system.mbs.GetObjectParameter(_ground_object(case.system.mbs), "VgraphicsData")
    points = np.asarray(drawn["points"], dtype=float).reshape(-1, 3)  # Exudyn keeps them in single precision
    x, rho, tol = points[:, 0], np.hypot(points[:, 1], points[:, 2]), 1e-7
    step, r = BoreStep.from_config(case.config), case.config.pipe.radius
    assert np.allclose(rho[x < step.start - tol], r, rtol=0.0, atol=tol)
    assert np.allclose(rho[(x > step.end + tol) & (x < 0.29)], r + step.step, rtol=0.0, atol=tol)
    on_taper = (x > step.start - tol) & (x < step.end + tol)
    at_start, at_end = np.abs(x - step.start) < tol, np.abs(x - step.end) < tol
    assert np.all(at_start[on_taper] | at_end[on_taper])  # one cone: stations at its two ends only
    assert np.isclose(rho[at_end], r + step.step, rtol=0.0, atol=tol).any()  # the cone's downstream edge
    assert np.allclose(rho[at_start], r, rtol=0.0, atol=tol) and at_start.any()  # upstream wall and cone meet at R0
