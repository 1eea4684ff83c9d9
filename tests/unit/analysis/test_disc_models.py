"""The disc-model comparison tables (pig_exudyn.analysis.disc_models) on a synthetic result folder (no Exudyn)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from pig_exudyn.analysis.disc_models import (
    comparison_table,
    convergence_table,
    disc_model_report,
    disc_model_rows,
    ring_mesh_convergence,
)
from pig_exudyn.results.timeseries import TimeSeries

RADIUS = 0.0725  # m


def peak(elements: int | None) -> float:
    """A ring peak converging at second order in the element length to 4.0 g; the segment disc at 3.0 g."""
    return 3.0 if elements is None else 4.0 + 50.0 * (2.0 * math.pi * RADIUS / elements) ** 2


def write_case(folder, name, velocity, elements):
    config = {"drive.velocity": {"value": velocity, "source": "test"}}
    if elements is not None:
        config.update(
            {
                "disc.model": {"value": "ancf_ring", "source": "test"},
                "disc.ancf.elements": {"value": elements, "source": "test"},
            }
        )
    (folder / name).mkdir()
    (folder / name / "config.json").write_text(json.dumps(config))
    time = np.arange(0.0, 0.5, 1e-4)
    frequency = 80.0 if elements is None else 75.0
    TimeSeries({"time_s": time, "axial_acc_com_m_s2": 9.80665 * np.sin(2 * np.pi * frequency * time)}).to_csv(
        folder / name / "timeseries.csv"
    )
    return {
        "name": name,
        "status": "ok",
        "error": None,
        "parameters": {"drive.velocity": velocity},
        "wall_time_s": 10.0,
        "steps": 100,
        "newton_iterations": 100,
        "jacobian_updates": 1,
        "rejected_steps": 0,
        "peak_axial_acc_com_g": peak(elements),
        "steady_friction_force_n": 72.0 if elements is None else 76.0,
    }


@pytest.fixture
def result_folder(tmp_path):
    cases = [
        write_case(tmp_path, f"v{v}_{'segments' if n is None else f'ring{n}'}", v, n)
        for v in (1.5, 3.5)
        for n in (None, 8, 16, 32, 64)
    ]
    (tmp_path / "summary.json").write_text(json.dumps({"study": "disc_model_comparison", "cases": cases}))
    return tmp_path


def test_rows_are_grouped_by_velocity_with_the_segment_disc_first(result_folder):
    rows = disc_model_rows(result_folder)
    assert [(r.velocity_m_s, r.model, r.elements) for r in rows[:5]] == [
        (1.5, "segments", None),
        (1.5, "ancf_ring", 8),
        (1.5, "ancf_ring", 16),
        (1.5, "ancf_ring", 32),
        (1.5, "ancf_ring", 64),
    ]
    assert rows[0].spectral_peak_hz == pytest.approx(80.0, abs=2.0)
    assert rows[0].spectral_peak_g == pytest.approx(1.0, rel=0.05)
    table = comparison_table(rows)
    assert "| 1.5 | ring 8 | " in table and f"(+{100 * (peak(8) - 3.0) / 3.0:.1f} %)" in table


def test_mesh_convergence_recovers_the_order_and_the_limit(result_folder):
    rows = disc_model_rows(result_folder)
    convergence = ring_mesh_convergence(rows, RADIUS, noise_floor=0.0)  # the clean power law, no noise floor
    assert set(convergence) == {1.5, 3.5}
    assert convergence[1.5].order == pytest.approx(2.0, rel=1e-3)
    assert convergence[1.5].extrapolated == pytest.approx(4.0, rel=1e-6)
    assert "| 1.5 | 8: " in convergence_table(convergence, rows)
    assert disc_model_report(result_folder, RADIUS).count("## ") == 2


def test_peaks_equal_within_the_noise_are_called_mesh_independent(result_folder):
    rows = disc_model_rows(result_folder)
    flat = [
        r.__class__(**{**r.__dict__, "peaks": {**r.peaks, "peak_axial_acc_com_g": 5.826 + 1e-4 * (r.elements % 3)}})
        if r.elements
        else r
        for r in rows
    ]
    convergence = ring_mesh_convergence(flat, RADIUS)
    assert "mesh independent from 8 elements" in convergence_table(convergence, flat)
