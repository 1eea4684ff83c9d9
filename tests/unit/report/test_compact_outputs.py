"""Compact written outputs: palette PNG figures with their index, and summary.json within its size."""

from __future__ import annotations

import json

import numpy as np
from matplotlib.figure import Figure
from PIL import Image

from pig_exudyn.report import plots
from pig_exudyn.results import summary as summary_module
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, read_study_summary


def line_figure() -> Figure:
    fig = Figure(figsize=(6, 8))
    t = np.linspace(0, 1, 20000)
    for i in range(6):
        ax = fig.add_subplot(6, 1, i + 1)
        ax.plot(t, np.sin(50 * t * (i + 1)) + 0.1 * np.random.default_rng(i).normal(size=t.size), lw=0.6)
        ax.set_title(f"panel {i}")
    return fig


def test_figures_are_palette_pngs_smaller_than_the_rgba_rendering(tmp_path):
    path = plots.save_figure(line_figure(), tmp_path / "fig.png", dpi=100)
    rgba = tmp_path / "rgba.png"
    line_figure().savefig(rgba, dpi=100)
    with Image.open(path) as image, Image.open(rgba) as reference:
        assert image.mode == "P" and image.size == reference.size
        # the palette keeps the picture: every pixel within a few levels of the full-colour one
        error = np.abs(np.asarray(image.convert("RGB"), float) - np.asarray(reference.convert("RGB"), float))
        assert np.percentile(error, 99) <= 16
    assert path.stat().st_size < 0.6 * rgba.stat().st_size


def test_the_figure_index_lists_what_is_there(tmp_path):
    folder = tmp_path / "report_figures"
    folder.mkdir()
    plots.save_figure(line_figure(), folder / "weld_events.png")
    plots.save_figure(line_figure(), folder / "grid_axial_com.png")
    listed = [
        {"path": "report_figures/weld_events.png", "caption": "story", "key": "story"},
        {"path": "report_figures/gone.png", "caption": "removed since", "key": "record"},
    ]
    plots.write_figure_index(folder, listed)
    assert plots.read_figure_index(folder) == listed[:1]
    (folder / plots.FIGURE_INDEX).unlink()  # a folder written before the index: keyed by the names
    found = {f["path"]: f["key"] for f in plots.read_figure_index(folder)}
    assert found == {"report_figures/grid_axial_com.png": "record", "report_figures/weld_events.png": "story"}
    assert plots.read_figure_index(tmp_path / "none") is None


def entry(name: str, peaks_per_disc: int) -> CaseSummary:
    event = {f"peak_{i}": 1.0 / (i + 3) for i in range(peaks_per_disc)}
    metrics = CaseMetrics(peaks={"peak_axial_acc_com_g": 3.7}, event_peaks={"front disc": {"raw": event}})
    return CaseSummary(name, "ok", None, parameters={"drive.velocity": 1.5}, metrics=metrics)


def write_cases(tmp_path, count: int, peaks_per_disc: int) -> StudySummary:
    study = StudySummary("s", tuple(entry(f"c{i:03d}", peaks_per_disc) for i in range(count)))
    for case in study.cases:  # each case's own record, as run writes it
        (tmp_path / case.name).mkdir()
        (tmp_path / case.name / "case.json").write_text(json.dumps({"config_hash": "x", "summary": case.to_dict()}))
    summary_module.write_study_summary(tmp_path, study)
    return study


def test_a_small_summary_keeps_everything_one_line_per_case(tmp_path):
    study = write_cases(tmp_path, 3, 4)
    text = (tmp_path / "summary.json").read_text()
    assert sum(line.startswith('    {"name":') for line in text.splitlines()) == 3
    data = json.loads(text)
    assert "event_peaks" in data["cases"][0] and summary_module.EVENT_PEAKS_IN not in data
    assert read_study_summary(tmp_path) == study


def test_a_large_summary_leaves_event_peaks_to_the_case_records_and_reads_them_back(tmp_path, monkeypatch):
    monkeypatch.setattr(summary_module, "SUMMARY_MAX_BYTES", 20_000)
    study = write_cases(tmp_path, 30, 30)
    data = json.loads((tmp_path / "summary.json").read_text())
    assert (tmp_path / "summary.json").stat().st_size <= 20_000
    assert data[summary_module.EVENT_PEAKS_IN] == "case.json" and "event_peaks" not in data["cases"][0]
    back = read_study_summary(tmp_path)
    assert back.cases == study.cases
    (tmp_path / "c000" / "case.json").unlink()  # a case without its record reads without event peaks
    assert read_study_summary(tmp_path).cases[0].metrics.event_peaks is None


def test_a_large_summary_leaves_the_per_tip_lift_off_too_and_its_table_leaves_them_out(tmp_path, monkeypatch):
    from dataclasses import replace

    from pig_exudyn.report.study_table import study_table

    tips = tuple(
        {"tip": i, "angle_deg": 45.0 * i, "first_s": 0.28, "longest_s": 1e-3, "total_s": 2e-3} for i in range(8)
    )
    monkeypatch.setattr(summary_module, "SUMMARY_MAX_BYTES", 20_000)
    study = StudySummary(
        "s",
        tuple(
            replace(e, metrics=replace(e.metrics, front_disc_lift_off_by_tip=tips, rear_disc_lift_off_by_tip=tips))
            for e in (entry(f"c{i:03d}", 10) for i in range(30))
        ),
    )
    for case in study.cases:
        (tmp_path / case.name).mkdir()
        (tmp_path / case.name / "case.json").write_text(json.dumps({"config_hash": "x", "summary": case.to_dict()}))
    summary_module.write_study_summary(tmp_path, study)
    data = json.loads((tmp_path / "summary.json").read_text())
    assert not {"event_peaks", "front_disc_lift_off_by_tip", "rear_disc_lift_off_by_tip"} & set(data["cases"][0])
    assert read_study_summary(tmp_path).cases == study.cases  # filled back from each case.json
    headers = [c.key for c in study_table(tmp_path).columns]
    assert "front_disc_lift_off_by_tip" not in headers and "event_peaks" not in headers
    assert "peak_axial_acc_com_g" in headers  # the scalars stay
