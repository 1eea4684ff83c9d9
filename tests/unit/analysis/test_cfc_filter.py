"""The SAE J211-1 / ISO 6487 channel frequency class filter (pig_exudyn.analysis.filters) against its definition."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal as sps

from pig_exudyn.analysis.filters import (
    CFC_CLASSES,
    LowPassFilter,
    SamplingError,
    cfc_coefficients,
    cfc_filter,
    cfc_gain,
    low_pass_filter,
)

FS = 20_000.0  # [Hz] the project's sampling (5e-5 s steps)


def j211_coefficients(cfc: float, fs: float) -> tuple[float, float, float, float, float]:
    """a0, a1, a2, b1, b2 as printed in SAE J211-1 (Appendix C), written out independently here."""
    wd = 2.0 * math.pi * cfc * 2.0775
    t = 1.0 / fs
    wa = math.sin(wd * t / 2.0) / math.cos(wd * t / 2.0)
    a0 = wa**2 / (1.0 + math.sqrt(2.0) * wa + wa**2)
    b1 = -2.0 * (wa**2 - 1.0) / (1.0 + math.sqrt(2.0) * wa + wa**2)
    b2 = (-1.0 + math.sqrt(2.0) * wa - wa**2) / (1.0 + math.sqrt(2.0) * wa + wa**2)
    return a0, 2.0 * a0, a0, b1, b2


def j211_pass(x: np.ndarray, coefficients) -> np.ndarray:
    """One pass of J211's difference equation Y[t] = a0 X[t] + a1 X[t-1] + a2 X[t-2] + b1 Y[t-1] + b2 Y[t-2]."""
    a0, a1, a2, b1, b2 = coefficients
    y = np.zeros_like(x)
    for i in range(x.size):
        y[i] = (
            a0 * x[i]
            + (a1 * x[i - 1] if i >= 1 else 0.0)
            + (a2 * x[i - 2] if i >= 2 else 0.0)
            + (b1 * y[i - 1] if i >= 1 else 0.0)
            + (b2 * y[i - 2] if i >= 2 else 0.0)
        )
    return y


@pytest.mark.parametrize("cfc", sorted(CFC_CLASSES))
def test_coefficients_are_j211s_and_a_butterworth(cfc):
    b, a = cfc_coefficients(cfc, FS)
    a0, a1, a2, b1, b2 = j211_coefficients(cfc, FS)
    np.testing.assert_allclose(b, [a0, a1, a2], rtol=1e-12)
    np.testing.assert_allclose(a, [1.0, -b1, -b2], rtol=1e-12)
    bb, ab = sps.butter(2, 2.0775 * cfc, fs=FS)  # scipy pre-warps the bilinear transform the same way
    np.testing.assert_allclose(b, bb, rtol=1e-10)
    np.testing.assert_allclose(a, ab, rtol=1e-10)


def test_forward_backward_equals_two_j211_passes_away_from_the_ends():
    rng = np.random.default_rng(3)
    x = rng.normal(size=4000)
    coefficients = j211_coefficients(180, FS)
    twice = j211_pass(j211_pass(x, coefficients)[::-1], coefficients)[::-1]
    ours = cfc_filter(x, FS, 180)
    middle = slice(1000, 3000)  # the ends differ by the start-up transient J211 leaves to the user
    np.testing.assert_allclose(ours[middle], twice[middle], atol=1e-6 * np.max(np.abs(x)))


@pytest.mark.parametrize("cfc", sorted(CFC_CLASSES))
def test_sine_gain_equals_the_cascade_response(cfc):
    """Steady sines through the filter: gain = 1 / (1 + (tan(pi f T) / wa)^4), i.e. |H_2pole|^2."""
    t = np.arange(int(0.5 * FS)) / FS
    for f in (0.25 * cfc, cfc, CFC_CLASSES[cfc], 3.0 * cfc):
        y = cfc_filter(np.sin(2 * np.pi * f * t), FS, cfc)
        middle = slice(t.size // 4, 3 * t.size // 4)
        basis = np.column_stack([np.sin(2 * np.pi * f * t[middle]), np.cos(2 * np.pi * f * t[middle])])
        gain = float(np.hypot(*np.linalg.lstsq(basis, y[middle], rcond=None)[0]))
        assert gain == pytest.approx(float(cfc_gain(f, cfc, FS)), rel=2e-3, abs=2e-4), f


@pytest.mark.parametrize("cfc", sorted(CFC_CLASSES))
def test_minus_3_db_at_the_standards_corner_frequency(cfc):
    """J211-1 Table 1: F_N (-3 dB) = 100, 300, 1000, 1650 Hz; pass band flat to F_H = CFC (+0.5 / -1 dB)."""
    fs = 1000.0 * cfc  # sampled finely, the digital filter is the analog 4-pole cascade
    db = lambda f, rate: 20 * math.log10(float(cfc_gain(f, cfc, rate)))  # noqa: E731
    assert db(CFC_CLASSES[cfc], fs) == pytest.approx(-3.0, abs=0.15)
    assert db(5.0 / 3.0 * cfc, fs) == pytest.approx(-3.01, abs=0.02)
    assert -1.0 <= db(cfc, fs) <= 0.5
    assert -4.0 <= db(CFC_CLASSES[cfc], FS) <= -2.5  # at the project's 20 kHz still within J211's corridor
    assert -1.0 <= db(cfc, FS) <= 0.5


def test_phaseless_and_dc_preserving():
    t = np.arange(4000) / FS
    pulse = np.exp(-0.5 * ((t - 0.1) / 2e-3) ** 2)
    y = cfc_filter(pulse + 3.0, FS, 60)
    assert t[np.argmax(y)] == pytest.approx(0.1, abs=1.0 / FS)  # no delay
    assert y[:200].mean() == pytest.approx(3.0, abs=1e-3)
    assert y.max() < pulse.max() + 3.0  # the narrow pulse is read lower


def test_filter_names_and_refusals():
    assert low_pass_filter("cfc 180") == LowPassFilter("CFC180")
    assert low_pass_filter("none").cfc is None and low_pass_filter("CFC60").corner_hz == 100.0
    assert "J211" in low_pass_filter("CFC600").label
    with pytest.raises(SamplingError, match="CFC60, CFC180"):
        low_pass_filter("CFC200")
    with pytest.raises(SamplingError, match="sampling rate"):
        cfc_filter(np.zeros(100), 250.0, 180)  # 2.0775 x 180 Hz is above 125 Hz
