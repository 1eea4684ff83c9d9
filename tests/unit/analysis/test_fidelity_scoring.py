"""Scoring against the paper: magnitudes and frequencies apart, peaks against the 250 Hz phase band."""

from __future__ import annotations

import json
import math

import pytest

from pig_exudyn.analysis.mechanisms import DOES_NOT, EXPLAINS, PARTLY, phase_mechanism
from pig_exudyn.analysis.paper_values import PaperComparison, load_paper_values
from pig_exudyn.analysis.sampling_phase import PhaseBand
from pig_exudyn.analysis.scoring import (
    IN_BAND,
    NEAR_BAND,
    OUTSIDE,
    band_verdict,
    frequency_holds,
    row_holds,
    score,
)

VALUES = {v.id: v for v in load_paper_values()}
AXIAL = {1.5: "axial_peak_v1.5", 2.5: "axial_peak_v2.5", 3.5: "axial_peak_v3.5"}


def peak(value_id: str, step: float, low: float, high: float) -> PaperComparison:
    """A peak row of the paper value ``value_id`` with our step reading and a phase band."""
    pv = VALUES[value_id]
    band = PhaseBand(low, (low + high) / 2, high, low, 320, 250.0)
    return PaperComparison(pv, "peak |x|, record", "g", pv.value, step, low, math.nan, band)


def frequency(ours: float, resolution: float = 1.0) -> PaperComparison:
    pv = VALUES["axial_fundamental_v1.5"]  # 9.4 Hz, Sec. 5.1 (1)
    return PaperComparison(pv, "fundamental frequency", "Hz", pv.frequency_hz, ours, ours, math.nan, None, resolution)


def test_a_frequency_holds_within_one_bin_not_within_a_relative_tolerance():
    assert frequency_holds(9.0, 9.4, 1.0) and frequency_holds(10.4, 9.4, 1.0)
    assert not frequency_holds(7.3, 9.4, 1.0)  # 22 % off: inside 25 %, two bins away
    assert not frequency_holds(math.nan, 9.4, 1.0) and not frequency_holds(9.4, 9.4, math.nan)
    assert row_holds(frequency(9.0), "step") and not row_holds(frequency(7.3), "step")
    assert row_holds(frequency(7.3, resolution=4.0), "step")  # a 4 Hz PSD bin cannot tell them apart


def test_the_paper_against_our_band_inside_near_outside():
    assert band_verdict(peak("axial_peak_v1.5", 9.5, 4.6, 11.0)) == IN_BAND  # paper 9.09 g
    assert band_verdict(peak("axial_peak_v1.5", 8.0, 4.0, 8.0)) == NEAR_BAND  # 9.09 <= 8.0 x 1.25
    assert band_verdict(peak("axial_peak_v1.5", 3.8, 3.3, 3.8)) == OUTSIDE
    assert band_verdict(frequency(9.0)) == ""  # a frequency has no phase band
    assert row_holds(peak("axial_peak_v1.5", 8.0, 4.0, 8.0), "band")
    assert not row_holds(peak("axial_peak_v1.5", 8.0, 4.0, 8.0), "band", tolerance=0.1)


def test_score_counts_magnitudes_frequencies_and_modes_apart():
    rows = [
        peak("axial_peak_v1.5", 9.1, 5.0, 9.1),  # step within, paper inside the band
        peak("axial_peak_v2.5", 5.0, 2.0, 5.0),  # 19.63 g: missed both ways
        frequency(9.0),
        frequency(12.0),
    ]
    sc = score(rows, [(47.6, 48.0), (67.4, 100.0)], tolerance=0.25)
    assert (sc.magnitudes, sc.magnitudes_step, sc.peaks, sc.peaks_in_band, sc.peaks_near_band) == (2, 1, 2, 1, 1)
    assert (sc.frequencies, sc.frequencies_step, sc.modes, sc.modes_within) == (2, 1, 2, 1)


def rows_of(*peaks: PaperComparison) -> dict[str, PaperComparison]:
    return {r.key: r for r in peaks}


def test_the_phase_mechanism_explains_only_what_the_step_reading_misses_and_the_band_holds():
    # sampling only lowers a peak (the band's top is the raw peak): the phase explains a paper number
    # below our raw peak, never one above it
    over = rows_of(peak("axial_peak_v1.5", 16.0, 3.0, 16.0), peak("axial_peak_v2.5", 30.0, 4.0, 30.0))
    m = phase_mechanism("s", over, "study", 0.25)
    assert m.verdict == EXPLAINS and "2 of 2 peaks missed" in m.evidence and "2 of them read by" in m.evidence
    some = rows_of(peak("axial_peak_v1.5", 16.0, 3.0, 16.0), peak("axial_peak_v2.5", 5.0, 2.0, 5.0))
    assert phase_mechanism("s", some, "study", 0.25).verdict == PARTLY
    none = rows_of(peak("axial_peak_v1.5", 3.8, 3.3, 3.8))
    assert phase_mechanism("s", none, "study", 0.25).verdict == DOES_NOT
    held = rows_of(peak("axial_peak_v1.5", 9.0, 3.3, 9.0))  # nothing missed: nothing to explain
    assert phase_mechanism("s", held, "study", 0.25).verdict == DOES_NOT
    # with the per-phase readings kept, one phase in 200 reaching the paper's 9.09 g does not explain it
    pv = VALUES["axial_peak_v1.5"]
    rare = PhaseBand(3.3, 3.6, 16.0, 3.3, 200, 250.0, (3.6,) * 199 + (9.1,))
    spike = PaperComparison(pv, "peak |x|, record", "g", pv.value, 16.0, 3.3, math.nan, rare)
    assert band_verdict(spike) == IN_BAND  # some phase could read it ...
    assert phase_mechanism("s", rows_of(spike), "study", 0.25).verdict == DOES_NOT  # ... but hardly one does


def test_the_plateau_is_judged_against_what_the_phase_alone_moves():
    wide = rows_of(peak("axial_peak_v2.5", 5.0, 2.0, 5.0), peak("axial_peak_v3.5", 6.0, 3.0, 6.0))
    assert "that plateau is inside the reading's scatter" in phase_mechanism("s", wide, "x", 0.25).evidence
    narrow = rows_of(peak("axial_peak_v2.5", 5.0, 4.99, 5.0), peak("axial_peak_v3.5", 6.0, 5.99, 6.0))
    assert "less than the paper's +2 % plateau" in phase_mechanism("s", narrow, "x", 0.25).evidence


def test_bands_survive_the_kept_screening_values_and_an_older_record_reads_without():
    from pig_exudyn.report.fidelity_readings import rows_from_record, rows_json, rows_record

    row = peak("axial_peak_v1.5", 9.1, 4.6, 11.0)
    again = rows_from_record(json.loads(rows_json(rows_record({"c": [row, frequency(9.0)]}))))["c"]
    assert again[0].band.low == 4.6 and again[0].band.high == 11.0 and again[0].band.phases == 320
    assert again[1].band is None and again[1].resolution_hz == 1.0
    older = {
        "cases": {"m": [{"id": "axial_peak_v1.5", "what": "w", "unit": "g", "paper": 9.09, "step": 2, "paper_rate": 3}]}
    }
    (old,) = rows_from_record(older)["m"]
    assert old.band is None and math.isnan(old.resolution_hz) and band_verdict(old) == ""


@pytest.mark.parametrize("velocity", [1.5, 2.5, 3.5])
def test_the_axial_values_are_the_papers(velocity):
    # Sec. 5.1 (1): "9.09 g, 19.63 g and 20.06 g"
    assert VALUES[AXIAL[velocity]].value == {1.5: 9.09, 2.5: 19.63, 3.5: 20.06}[velocity]
