"""The fit of workflows.calibrate.Calibration driven by a known model instead of the real cases.

The stand-in model is linear in ln(k): its cost is a quadratic with its minimum at K_TRUE and two
targets that agree there, so the fit must land on K_TRUE; a point is evaluated once however often
the fit asks for it.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np
import pytest

from pig_exudyn.workflows.calibrate import Calibration, load_calibration

K_TRUE = 6.0e4  #: [N/m] where the stand-in model meets both targets
SLOPES = {"heave": 0.5, "pitch": 1.5}  #: d ln(model) / d ln(k) near the optimum, per target


def spec_file(tmp_path: Path) -> Path:
    path = tmp_path / "calibration.yaml"
    path.write_text(
        textwrap.dedent("""\
        name: fitted
        parameters: paper
        fit: {contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}}
        targets:
          - {name: heave, frequency: 40 Hz, modes: [heave]}
          - {name: pitch, frequency: 60 Hz, modes: [pitch]}
        """)
    )
    return path


class QuadraticModel:
    """model_t(k) = value_t (1 + s_t ln(k / K_TRUE)): a quadratic cost in ln k, zero at K_TRUE."""

    def __init__(self):
        self.points: list[dict[str, float]] = []  #: every point asked for, in order

    def __call__(self, points, targets):
        self.points.extend(points)
        return [
            np.array([t.value * (1.0 + SLOPES[t.name] * math.log(p["contact.stiffness"] / K_TRUE)) for t in targets])
            for p in points
        ]


@pytest.fixture
def spec(tmp_path):
    return load_calibration(spec_file(tmp_path))


def test_the_fit_finds_the_optimum_of_a_known_quadratic(spec):
    model = QuadraticModel()
    result = Calibration(spec, model).run()
    assert result.values["contact.stiffness"] == pytest.approx(K_TRUE, rel=1e-6)
    assert result.final_model == pytest.approx([40.0, 60.0], rel=1e-6)
    assert result.weighted_rms() < 1e-6
    assert result.start_model[0] == pytest.approx(40.0 * (1 + 0.5 * math.log(1e5 / K_TRUE)))
    # d ln(model) / d ln(k) at the optimum is the slope (model = target there)
    assert [row[0] for row in result.sensitivity] == pytest.approx([0.5, 1.5], rel=2e-2)


def test_every_point_is_evaluated_once(spec):
    model = QuadraticModel()
    result = Calibration(spec, model).run()
    asked = [round(p["contact.stiffness"], 6) for p in model.points]
    assert result.evaluations == len(model.points) == len(result.history) > 3
    # the optimum is asked for by the fit and again for the final values: the cache answers the second time
    assert len(set(asked)) == len(asked)


def test_a_repeated_residual_is_answered_from_the_cache(spec):
    model = QuadraticModel()
    fit = Calibration(spec, model)
    z = np.array([0.1])
    first = fit.residual(z)
    again = fit.residual(z.copy())
    assert len(model.points) == 1 and fit.count == 1
    assert np.array_equal(first, again)
    fit.residual(np.array([0.2]))
    assert len(model.points) == 2


def test_the_evaluator_s_error_reaches_the_caller(spec):
    from pig_exudyn.errors import SimulationError

    def failing(points, targets):
        raise SimulationError("no mode of kind heave")

    with pytest.raises(SimulationError, match="no mode of kind heave"):
        Calibration(spec, failing).run()
