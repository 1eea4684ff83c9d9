"""The impact mechanism read from a step ladder (analysis.mechanisms), on stand-in cases with known peaks."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pig_exudyn.analysis.mechanisms import (
    DOES_NOT,
    EXPLAINS,
    PARTLY,
    hertz_growth_exponent,
    impact_mechanism,
    ladder_peaks,
)
from pig_exudyn.analysis.sampling_phase import PhaseBand


def case(velocity: float, step: float, raw: float, filtered: float, band: tuple[float, float, float]):
    """A stand-in analysed case: what the ladder reads of it (parameters, summary peak, filtered, band)."""
    params = {"drive.velocity": velocity, "solver.step": step}
    entry = SimpleNamespace(parameter=lambda k, d=None: params.get(k, d), peak=lambda k: raw)
    flt = SimpleNamespace(events={"record": SimpleNamespace(peak_abs=filtered)})
    return SimpleNamespace(
        entry=entry,
        filtered={"axial_com": flt},
        # its phases read the band's low edge at half of them, the median at 4 in 10, the top at 1 in 10
        phase_band=lambda key: PhaseBand(
            band[0], band[1], band[2], band[0], 10, 250.0, (band[0],) * 5 + (band[1],) * 4 + (band[2],)
        ),
    )


def ladder(velocity, raws, filtered, band):
    steps = [1e-5 / 2**i for i in range(len(raws))]
    return [case(velocity, h, r, filtered, band) for h, r in zip(steps, raws)]


@pytest.mark.parametrize(("e", "expected"), [(1.0, 1.0), (1.5, 1.2), (2.2, 1.375)])
def test_the_hertz_growth_exponent(e, expected):
    # 1/2 m v^2 = k d^(e+1)/(e+1) and F = k d^e: F ~ v^(2e/(e+1)); a linear spring's peak grows as v
    assert hertz_growth_exponent(e) == pytest.approx(expected)


def test_ladders_are_grouped_by_speed_and_ordered_coarse_to_fine():
    cases = ladder(2.5, [31.6, 48.2, 50.0], 5.0, (2.0, 9.0, 50.0))[::-1] + ladder(1.5, [53.7, 62.9], 4.0, (1, 2, 3))
    peaks = ladder_peaks(cases)
    assert [p.velocity for p in peaks] == [1.5, 2.5]
    assert peaks[1].raw == (31.6, 48.2, 50.0) and peaks[1].steps[0] > peaks[1].steps[-1]
    assert peaks[1].agreement == pytest.approx(1.8 / 50.0) and not peaks[1].converged
    assert peaks[0].agreement == pytest.approx(9.2 / 62.9)


def test_only_converged_speeds_count_and_any_reading_may_reproduce():
    held = ladder(1.5, [60.0, 65.7, 65.9], 9.0, (2.0, 8.0, 65.9))  # converged; CFC reads 9.0 ~ paper 9.09
    unconverged = ladder(2.5, [30.9, 42.2], 19.6, (5.0, 10.0, 42.2))  # 27 % apart: never counts
    missed = ladder(3.5, [70.0, 70.5], 60.0, (40.0, 50.0, 70.5))  # converged, every reading far above 20.06
    m = impact_mechanism(held + unconverged + missed, "ladder", 2.2, 0.25)
    assert m.verdict == PARTLY and m.evidence.startswith("1 of 3 speeds")
    rows = {r["velocity_m_s"]: r for r in m.table}
    assert rows[1.5]["reproduced_by"] == ["filtered", "250 Hz band"] and rows[2.5]["converged"] is False
    assert rows[2.5]["reproduced_by"] == [] and "not converged" in m.evidence
    assert "a Hertz-type impact x2.02" in m.evidence  # (2.5/1.5)^1.375
    # every speed reproduced, and the raw peak grows 9.2 -> 19.5 g (x2.1, the paper's x2.16)
    slow = ladder(1.5, [9.1, 9.2], 9.0, (2.0, 8.0, 9.2))
    allv = slow + ladder(2.5, [19.4, 19.5], 19.6, (5, 9, 19.5)) + ladder(3.5, [20.0, 20.1], 20.0, (5, 9, 20.1))
    assert impact_mechanism(allv, "ladder", 2.2, 0.25).verdict == EXPLAINS
    # every speed reproduced through the filter, but the raw peak falls with speed: not the paper's growth
    falls = held + ladder(2.5, [52.9, 53.0], 19.6, (2, 3, 53)) + ladder(3.5, [49.3, 49.6], 20.0, (2, 3, 49.6))
    assert impact_mechanism(falls, "ladder", 2.2, 0.25).verdict == PARTLY
    assert impact_mechanism(missed, "ladder", 2.2, 0.25).verdict == DOES_NOT
    # one phase in ten reading the paper's number just counts; a band that only reaches it does not
    rare = ladder(1.5, [65.7, 65.9], 30.0, (3.3, 3.7, 9.5))  # only the top tenth is within 25 % of 9.09
    assert impact_mechanism(rare, "ladder", 2.2, 0.25).table[0]["reproduced_by"] == ["250 Hz band"]
    never = ladder(1.5, [65.7, 65.9], 30.0, (3.3, 3.7, 65.9))  # reaches 9.09 between 3.7 and 65.9: no phase reads it
    assert impact_mechanism(never, "ladder", 2.2, 0.25).table[0]["reproduced_by"] == []
    assert math.isnan(ladder_peaks(ladder(1.5, [5.0], 1.0, (1, 2, 3)))[0].agreement)  # one step: no agreement


def jump_case(velocity: float, rod_mass: float, back_share: float, raw: float, step: float = 1.25e-5):
    """A stand-in case whose series gives its discs a front-face impulse of -1 N s and back_share of it back."""
    from pig_exudyn.analysis.bead_faces import face_column
    from pig_exudyn.results.timeseries import TimeSeries

    time = np.linspace(0.0, 1.0, 1001)
    force = np.where(time < 0.5, -2.0, 2.0 * back_share)
    columns = {"time_s": time, face_column("front"): force, face_column("rear"): force}
    params = {"drive.velocity": velocity, "disc.rod_mass": rod_mass, "solver.step": step}
    entry = SimpleNamespace(parameter=lambda k, d=None: params.get(k, d), peak=lambda k: raw)
    flt = SimpleNamespace(events={"record": SimpleNamespace(peak_abs=raw / 2)})
    return SimpleNamespace(entry=entry, series=TimeSeries(columns), filtered={"axial_com": flt})


def test_the_jump_explains_a_saturation_only_where_its_onset_lies_between_2_5_and_3_5_m_s():
    from pig_exudyn.analysis.mechanisms import jump_mechanism

    # 5 g: follows up to 2.5 m/s, jumps at 3.5; the peak grows 9 -> 19.6 then stops at 20: the paper's shape
    saturating = [jump_case(1.5, 0.005, 0.9, 9.0), jump_case(2.5, 0.005, 0.8, 19.6), jump_case(3.5, 0.005, 0.1, 20.0)]
    m = jump_mechanism(saturating, "s")
    assert m.verdict == EXPLAINS and "jumps from 3.5 m/s" in m.evidence
    # the stand-in's step in force falls between two samples: the trapezoid rule shares one interval
    assert [r["back_share"] for r in m.table] == pytest.approx([0.9, 0.8, 0.1], abs=0.003)
    # it jumps from the slowest speed on: nothing changes with speed, so it cannot make the saturation
    always = [jump_case(v, 0.005, 0.05, p) for v, p in ((1.5, 3.8), (2.5, 4.3), (3.5, 5.2))]
    assert jump_mechanism(always, "s").verdict == DOES_NOT
    # it jumps inside the swept speeds but the peak keeps growing
    late = [
        jump_case(v, 0.02, s, p) for v, s, p in ((1.5, 0.9, 4.0), (2.5, 0.9, 6.0), (3.5, 0.9, 8.0), (5.0, 0.2, 10.0))
    ]
    assert jump_mechanism(late, "s").verdict == PARTLY
    # a speed run at two steps is checked, the finest one read
    checked = saturating + [jump_case(3.5, 0.005, 0.1, 20.2, step=6.25e-6)]
    assert "step check: rod 5 g at 3.5 m/s" in jump_mechanism(checked, "s").evidence
