"""The full 1 s paper case at 1.5 m/s (paper Sec. 5.1), as shipped in studies/paper_velocity.yaml."""

from __future__ import annotations

import pytest

from pig_exudyn.analysis.metrics import case_metrics
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.simulate.run import run_case


@pytest.mark.slow
def test_full_paper_case_passes_the_weld_and_balances_energy():
    cfg = resolve_config(load_parameter_set("paper"), {"drive.velocity": "1.5 m/s"})
    result = run_case(cfg)
    m = case_metrics(result)
    assert result.series.time[-1] == pytest.approx(1.0, abs=1e-9)
    # both discs meet the weld within the run, front first, about disc spacing / velocity apart
    spacing_time = (cfg.disc.front_position - cfg.disc.rear_position) / cfg.drive.velocity
    assert 0.0 < m["front_disc_weld_time_s"] < m["rear_disc_weld_time_s"] < 1.0
    assert m["rear_disc_weld_time_s"] - m["front_disc_weld_time_s"] == pytest.approx(spacing_time, rel=0.15)
    assert m["energy_balance_residual"] < 0.01
    assert m["steady_drive_force_n"] == pytest.approx(m["steady_mu_dynamic_normal_force_n"], rel=0.02)
    # the paper's Fig. 6a shows the PIG leaves the weld still moving forward
    assert m["min_axial_velocity_m_s"] > 0.5
