"""A short line over a bore step, both ways: the step's passage, the weld past it in the narrower bore, the
line's friction before and past the step, and the two scales against the continuous run over the stepped wall.

References: the preload of the nominal bore for the line's start (its force balance: the pressure
difference carries F0) and of the narrower one past the step (the pressure carries the new friction once
the line has settled); the continuous run (one multibody case over the whole line) for the two scales'
per-feature peaks and arrival (the method's targets: 5 % and 1 %).
"""

from __future__ import annotations

import json
import math
import textwrap

import numpy as np
import pytest

from pig_exudyn.cli import main

pytestmark = pytest.mark.slow

STUDY = """\
name: short_step_line
description: a narrowing of 0.5 mm at 4 m and a weld at 12.2 m in 14 m of gas line
parameters: paper
set: {drive.mode: flow, flow.medium: natural_gas, flow.pressure: 5 MPa, drive.velocity: 2 m/s,
      flow.upstream_length: 20 m, flow.downstream_length: 20 m}
solver: {type: generalized_alpha, spectral_radius: 0.8, window_margin: 20 ms}
line: {length: 14 m, bead_height: 1.2 mm, table_speeds: [1.5 m/s, 2.5 m/s], method: both,
       features: [{kind: bore_step, position: 4 m, step: -0.5 mm}]}
"""


def test_a_line_over_a_bore_step_carries_each_bores_friction_and_agrees_with_the_continuous_run(tmp_path):
    study = tmp_path / "short_step_line.yaml"
    study.write_text(textwrap.dedent(STUDY))
    out = tmp_path / "out"
    assert main(["run", str(study), "--out", str(out), "--jobs", "2", "--no-progress"]) == 0
    summary = json.loads((out / "line_summary.json").read_text())
    step, weld = summary["features"]
    assert step["kind"] == "bore_step" and step["position_m"] == pytest.approx(4.0, abs=2e-3)
    assert weld["kind"] == "girth_weld" and weld["position_m"] == pytest.approx(12.2)
    # the weld past the step is passed (and tabled) in the narrower bore: 0.5 mm more interference
    passage = json.loads((out / "passages" / "f0001_girth_weld" / "config.json").read_text())
    assert passage["disc.interference"]["value"] == pytest.approx(1e-3)
    table = json.loads((out / "passage_table" / "summary.json").read_text())
    names = [case["name"] for case in table["cases"]]
    assert sorted(names) == [
        "step_0000_v1.5",
        "step_0000_v2.5",
        "weld_1200um_in1000um_v1.5",
        "weld_1200um_in1000um_v2.5",
    ]
    frictions = {c["name"]: c["steady_friction_force_n"] for c in table["cases"]}
    nominal, narrower = frictions["step_0000_v1.5"], frictions["weld_1200um_in1000um_v1.5"]
    assert narrower > 1.3 * nominal  # the narrower bore's preload: ~117 N against ~72 N
    # force balance of the line: the medium's pressure difference carries F0 at the start, and past the step
    # (settled before the weld) the narrower bore's friction
    series = np.load(out / "line_series.npz")
    push = (series["pressure_rear_pa"] - series["pressure_front_pa"]) * math.pi * 0.15**2 / 4.0
    x = series["position_m"]
    assert push[0] == pytest.approx(nominal, rel=0.01)
    settled = (x > 10.0) & (x < 11.0)
    assert np.mean(push[settled]) == pytest.approx(narrower, rel=0.02)
    comparison = summary["method_comparison"]
    assert comparison["compared"] == 2
    assert comparison["met"]["peak_axial_acc_com_g"] and comparison["met"]["arrival_time_s"], comparison["largest"]
    assert summary["convergence"]["passage_step"]["passages"][-1] == "f0000_bore_step"  # its step checked too
