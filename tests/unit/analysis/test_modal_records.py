"""Raw eigen data (results.modal) named by analysis.modal, without Exudyn."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.analysis.modal import modal_analysis
from pig_exudyn.results.modal import EigenSolution, RawMode


def raw(frequency_hz: float, energy: dict[str, float]) -> RawMode:
    omega = 2.0 * math.pi * frequency_hz
    patterns = {k: np.zeros(8) for k in ("front_radial", "front_rod", "rear_radial", "rear_rod")}
    patterns["front_rod"] = np.cos(2.0 * np.pi * 3 * np.arange(8) / 8)  # nodal diameter 3
    return RawMode(frequency_hz, omega**2, energy, patterns)


def test_raw_modes_are_numbered_and_named_and_sliding_roots_become_damped_modes(paper_config):
    sliding = np.array([-1.0 + 2j * math.pi * 48.0, -1.0 - 2j * math.pi * 48.0, -5.0 + 0j])
    solution = EigenSolution(
        "case",
        paper_config,
        198,
        162,
        (raw(1e-5, {"body_x": 1.0}), raw(48.0, {"body_z": 0.9, "front_rod": 0.1}), raw(188.0, {"front_rod": 1.0})),
        sliding,
        (0.001, 48.3),
        1e-9,
    )
    analysis = modal_analysis(solution)
    assert [m.order for m in analysis.modes] == [1, 2, 3]
    assert [m.kind for m in analysis.modes] == ["rigid axial", "heave", "rod flapping"]
    assert analysis.modes[2].disc == "front" and analysis.modes[2].nodal_diameter == 3
    assert analysis.frequencies_hz == [1e-5, 48.0, 188.0]
    (damped,) = analysis.sliding  # the conjugate and the real root are dropped
    assert damped.frequency_hz == pytest.approx(48.0)
    assert damped.damping_ratio == pytest.approx(1.0 / abs(sliding[0]))
    assert analysis.exudyn_frequencies_hz == (0.001, 48.3) and analysis.coordinates == 198


def test_no_sliding_eigenvalues_no_damped_modes(paper_config):
    solution = EigenSolution("case", paper_config, 10, 4, (raw(48.0, {"pitch": 1.0}),))
    analysis = modal_analysis(solution)
    assert analysis.sliding == () and analysis.modes[0].kind == "pitch"
