"""The bead's impulse split by face (analysis.bead_faces), on series with a known answer."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pig_exudyn.analysis.bead_faces import face_column, face_impulses
from pig_exudyn.results.timeseries import TimeSeries

TIME = np.linspace(0.0, 0.02, 20001)


def series(front: np.ndarray, rear: np.ndarray | None = None) -> TimeSeries:
    columns = {"time_s": TIME, face_column("front"): front}
    if rear is not None:
        columns[face_column("rear")] = rear
    return TimeSeries(columns)


def test_a_tip_that_follows_the_back_face_gets_back_what_the_front_face_took():
    # a half sine pushing back over 0-5 ms, the same half sine pushing forward over 5-10 ms
    t = TIME
    push = np.where(t < 0.005, -200 * np.sin(np.pi * t / 0.005), 0.0)
    push += np.where((t >= 0.005) & (t < 0.01), 200 * np.sin(np.pi * (t - 0.005) / 0.005), 0.0)
    (faces,) = face_impulses(series(push)).values()
    impulse = 200 * 2 * 0.005 / np.pi  # the integral of a half sine: 2 A T / pi
    assert faces.front_face_n_s == pytest.approx(-impulse, rel=1e-6)
    assert faces.back_face_n_s == pytest.approx(impulse, rel=1e-6)
    assert faces.back_share == pytest.approx(1.0, rel=1e-6) and faces.peak_back_n == pytest.approx(200.0, rel=1e-6)


def test_a_lip_that_jumps_the_bead_gets_nothing_back():
    held = np.where(TIME < 0.005, -150.0, 0.0)
    faces = face_impulses(series(held, rear=np.zeros_like(TIME)))
    assert faces["front"].back_share == 0.0 and faces["front"].peak_back_n == 0.0
    assert math.isnan(faces["rear"].back_share)  # never held back: nothing to return


def test_no_split_without_the_column_or_with_a_ring_disc():
    assert face_impulses(TimeSeries({"time_s": TIME, "drive_force_n": np.zeros_like(TIME)})) == {}
    assert face_impulses(series(np.full_like(TIME, np.nan))) == {}  # a ring disc's column is NaN
