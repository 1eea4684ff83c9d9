"""The 250 Hz reading over every phase of the output clock (analysis.sampling_phase)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.analysis.filters import SamplingError, sample_at_rate
from pig_exudyn.analysis.sampling_phase import MAX_PHASES, PhaseBand, phase_band

STEP = 1.25e-5  # [s] the converged fine step of the paper set: 4 ms is 320 steps
TIME = np.arange(0.0, 1.0 + STEP / 2, STEP)


def spike(centre: float, width: float, height: float) -> np.ndarray:
    """A Gaussian pulse on zero, ``width`` [s] its standard deviation."""
    return height * np.exp(-0.5 * ((TIME - centre) / width) ** 2)


def test_phase_zero_is_the_point_sampled_reading_and_the_top_is_the_records_peak():
    values = spike(0.30131, 2e-4, 9.0) + np.sin(2 * np.pi * 9.4 * TIME)
    band = phase_band(TIME, values, 250.0)
    _, sampled = sample_at_rate(TIME, values, 250.0)
    assert band.phases == 320  # one phase per record step
    assert band.phase0 == pytest.approx(np.abs(sampled).max(), rel=1e-12)
    # 4 ms is a whole number of steps: every sample is read at some phase, so the top is the peak itself
    assert band.high == pytest.approx(np.abs(values).max(), rel=1e-12)
    assert band.low <= band.phase0 <= band.high and band.low <= band.median <= band.high


def test_a_spike_shorter_than_the_output_period_is_hit_or_missed_by_the_phase():
    band = phase_band(TIME, spike(0.5003, 1e-4, 10.0), 250.0)
    assert band.high == pytest.approx(10.0, rel=1e-3)
    # a 0.1 ms pulse is (nearly) zero 2 ms away, where most phases read it
    assert band.low < 1e-6 and band.median < 1e-3
    assert band.spread == math.inf or band.spread > 1e6


def test_a_slow_sine_is_read_within_half_a_sample_of_its_crest_at_every_phase():
    f, amplitude = 10.0, 2.0
    band = phase_band(TIME, amplitude * np.sin(2 * np.pi * f * TIME + 0.3), 250.0)
    # the nearest sample is at most half a period (2 ms) from a crest: cos(pi f / rate) of the amplitude
    assert band.low >= amplitude * math.cos(math.pi * f / 250.0) - 1e-9
    assert band.high == pytest.approx(amplitude, rel=1e-6)


def test_a_window_and_a_signed_measure():
    values = spike(0.2, 5e-4, 3.0) - spike(0.6, 5e-4, 7.0)
    late = phase_band(TIME, values, 250.0, 0.5, 0.7, measure="min")
    early = phase_band(TIME, values, 250.0, 0.0, 0.4, measure="max")
    assert late.high == pytest.approx(7.0, rel=1e-6) and early.high == pytest.approx(3.0, rel=1e-6)
    assert phase_band(TIME, values, 250.0, 0.0, 0.4, measure="min").high < 1e-3  # no dip before 0.4 s


def test_a_window_shorter_than_a_period_reads_only_the_phases_with_a_sample_in_it():
    band = phase_band(TIME, spike(0.5, 1e-4, 1.0), 250.0, 0.4995, 0.5005)
    assert 0 < band.phases < 320  # a 1 ms window holds a sample at a quarter of the phases
    assert band.high == pytest.approx(1.0, rel=1e-3)
    empty = phase_band(TIME, np.ones_like(TIME), 250.0, 2.0, 3.0)
    assert math.isnan(empty.high) and empty.text() == "-"


def test_phase_count_is_capped_and_can_be_given():
    fine = np.arange(0.0, 0.1, 1e-6)
    assert phase_band(fine, np.sin(fine), 250.0).phases == MAX_PHASES
    assert phase_band(TIME, np.sin(TIME), 250.0, phases=16).phases == 16


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [({"rate_hz": 0.0}, "positive"), ({"measure": "mean"}, "unknown measure"), ({"phases": 0}, "at least 1")],
)
def test_bad_input_is_one_line(kwargs, message):
    args = {"rate_hz": 250.0, **kwargs}
    rate = args.pop("rate_hz")
    with pytest.raises(SamplingError, match=message):
        phase_band(TIME, np.sin(TIME), rate, **args)


def test_contains_compares_magnitudes_and_widens_by_the_tolerance():
    band = PhaseBand(4.6, 7.1, 11.0, 5.0, 320, 250.0)
    assert band.contains(-7.0) and band.contains(11.0) and not band.contains(12.0)
    assert band.contains(12.0, tolerance=0.25) and band.contains(3.5, tolerance=0.25)
    assert not band.contains(math.nan) and band.text() == "4.6-11 (median 7.1)"


def test_the_share_of_phases_that_read_a_spikes_top():
    band = phase_band(TIME, spike(0.5003, 1e-4, 10.0), 250.0)
    # a Gaussian of sigma 0.1 ms is above 7.5 (within 25 % of 10) for |t| <= sigma sqrt(2 ln(4/3)):
    # 0.152 ms of the 4 ms period
    expected = 2 * 1e-4 * math.sqrt(2 * math.log(4 / 3)) / 4e-3
    assert band.share_within(10.0, 0.25) == pytest.approx(expected, abs=2 / 320)
    assert band.share_within(0.0, 0.25) != band.share_within(0.0, 0.25)  # NaN: no number to read
    assert math.isnan(PhaseBand(1, 2, 3, 1, 320, 250.0).share_within(2.0, 0.1))  # readings not kept
