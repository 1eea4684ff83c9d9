"""The HTML report as a browser shows it: headless Chromium renders report.html and the DOM is measured.

Checks what a reader meets at 1280 px: the findings block comes before the appendix, no table is
wider than the page (so nothing scrolls sideways), every image loads, the zoomable charts are drawn
offline, the table of contents points at existing sections; and the first-screen screenshot is
written. Skipped where no Chromium is installed (``.ci/run`` installs Debian's ``chromium``).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from pig_exudyn.analysis.metrics import STANDARD_GRAVITY
from pig_exudyn.report import browser, html
from pig_exudyn.report.study_report import FIRST_SCREEN_PNG, write_report
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries, tip_column

pytestmark = pytest.mark.skipif(browser.find_chromium() is None, reason="no Chromium (apt-get install chromium)")

STEP, END, HITS = 2e-4, 0.6, (0.25, 0.39)  # [s]


def _pulse(t, t0, amp, freq=60.0):
    after = t >= t0
    return np.where(after, amp * np.exp(-40 * (t - t0)) * np.sin(2 * np.pi * freq * (t - t0)), 0.0) + amp * np.exp(
        -0.5 * ((t - t0) / 1e-3) ** 2
    )


def _series(scale: float) -> TimeSeries:
    t = np.arange(0.0, END + 0.5 * STEP, STEP)
    c = {name: np.zeros_like(t) for name in COLUMNS}
    c["time_s"] = t
    for column, amp in (
        ("axial_acc_com_m_s2", 40),
        ("vertical_acc_com_m_s2", 30),
        ("pitch_acc_com_rad_s2", 800),
        ("axial_acc_front_m_s2", 41),
        ("vertical_acc_front_m_s2", 60),
        ("pitch_angle_rad", 2e-3),
        ("vertical_displacement_m", 2e-4),
        ("drive_force_n", 100),
    ):
        c[column] = scale * (_pulse(t, HITS[0], amp) + 0.7 * _pulse(t, HITS[1], amp, 75))
    for disc, hit in zip(("front", "rear"), HITS):
        for i in range(4):
            force = np.full_like(t, 9.0)
            force[(t > hit) & (t < hit + 0.002 * (i == 0))] = 0.0
            c[tip_column(disc, i)] = force
    return TimeSeries(c)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """A three-case result folder with a long case name and its report."""
    folder = tmp_path_factory.mktemp("browser") / "study"
    folder.mkdir()
    cases = []
    for i, (name, velocity) in enumerate(
        (("velocity-1.5m_s", 1.5), ("velocity-2.5m_s_with_a_long_name", 2.5), ("velocity-3.5m_s", 3.5))
    ):
        series = _series(1.0 + 0.4 * i)
        (folder / name).mkdir()
        series.to_csv(folder / name / "timeseries.csv")
        (folder / name / "config.json").write_text(
            json.dumps(
                {
                    "drive.velocity": {"value": velocity, "source": "a deliberately long source text " * 6},
                    "body.com_offset": {"value": 0.0, "source": "Table 1"},
                }
            )
        )
        peak = lambda col, series=series: float(np.max(np.abs(series[col])))  # noqa: E731
        cases.append(
            {
                "name": name,
                "status": "ok",
                "error": None,
                "parameters": {"drive.velocity": velocity, "body.com_offset": 0.0, "solver.step": STEP},
                "solver": {"type": "generalized_alpha", "step": STEP, "end_time": END},
                "wall_time_s": 3.0,
                "steps": 3000,
                "newton_iterations": 9000,
                "jacobian_updates": 10,
                "rejected_steps": 0,
                "peak_axial_acc_com_g": peak("axial_acc_com_m_s2") / STANDARD_GRAVITY,
                "peak_vertical_acc_com_g": peak("vertical_acc_com_m_s2") / STANDARD_GRAVITY,
                "peak_pitch_acc_com_deg_s2": math.degrees(peak("pitch_acc_com_rad_s2")),
                "peak_axial_acc_front_g": peak("axial_acc_front_m_s2") / STANDARD_GRAVITY,
                "peak_vertical_acc_front_g": peak("vertical_acc_front_m_s2") / STANDARD_GRAVITY,
                "front_disc_weld_time_s": HITS[0],
                "rear_disc_weld_time_s": HITS[1],
                "front_disc_lift_off_s": HITS[0],
                "front_disc_lift_off_duration_s": 0.002,
                "front_disc_lift_off_tips": 1,
            }
        )
    (folder / "summary.json").write_text(
        json.dumps({"study": "browser", "description": "browser test", "cases": cases})
    )
    written = write_report(folder)
    return written


def test_first_screen_is_written(report):
    png = report["first_screen"]
    assert png is not None and png.name == FIRST_SCREEN_PNG and png.parent == report["html"].parent
    from PIL import Image

    with Image.open(png) as image:
        assert image.size == browser.SCREEN


def test_the_page_as_chromium_lays_it_out(report):
    found = browser.probe_page(report["html"])
    assert found["viewport_width"] == 1280
    assert found["findings_before_appendix"] is True
    assert found["findings_top"] < 300  # the answer starts on the first screen
    assert found["tables"] >= 10 and found["wide_tables"] == []
    assert found["page_width"] <= 1280  # nothing scrolls sideways
    assert found["images"] >= 10 and found["broken_images"] == []
    assert found["charts"] >= 6  # uPlot drew the zoomable charts, offline
    assert found["missing_anchors"] == [] and "#findings" in found["toc_links"] and "#appendix" in found["toc_links"]


def test_the_charts_come_from_the_result_folder_not_a_cdn(report):
    text = report["html"].read_text()
    assert "http://" not in text.replace("http://www.w3.org", "") and "https://" not in text
    assets = report["html"].parent / html.ASSET_DIR
    assert {p.name for p in assets.iterdir()} == {*html.CHART_LIBRARY, "timeseries.js"}
    assert (assets / "uPlot.iife.min.js").stat().st_size < 60_000
    assert (assets / "timeseries.js").stat().st_size < 400_000
    assert "kB of JavaScript" in text
