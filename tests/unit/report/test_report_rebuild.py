"""A report rebuilt from what a clean checkout holds: no time series, the figures and chart data of the run."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pig_exudyn.report import interactive, plots
from pig_exudyn.report import study_report as rep
from pig_exudyn.results.layout import FIGURE_DIR, TIMESERIES_FILE
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries

STEP, END, HITS = 5e-4, 0.5, (0.25, 0.36)  # [s]
OPTIONS = {"first_screen": False}


def series(scale: float) -> TimeSeries:
    t = np.arange(0.0, END + 0.5 * STEP, STEP)
    bump = sum(np.exp(-0.5 * ((t - hit) / 2e-3) ** 2) for hit in HITS)
    columns = {name: scale * bump for name in COLUMNS}
    columns.update(time_s=t, axial_position_m=1.5 * t, axial_velocity_m_s=np.full_like(t, 1.5))
    return TimeSeries(columns)


def entry(name: str, data: TimeSeries) -> dict:
    return {
        "name": name,
        "status": "ok",
        "error": None,
        "parameters": {"drive.velocity": 1.5, "solver.step": STEP, "solver.end_time": END},
        "solver": {"type": "generalized_alpha", "step": STEP, "end_time": END, "output_step": 0.0},
        "peak_axial_acc_com_g": float(np.max(data["axial_acc_com_m_s2"])) / 9.80665,
        "front_disc_weld_time_s": HITS[0],
        "rear_disc_weld_time_s": HITS[1],
    }


@pytest.fixture
def folder(tmp_path):
    entries = []
    for i, name in enumerate(("a", "b")):
        data = series(10.0 + i)
        (tmp_path / name).mkdir()
        data.to_parquet(tmp_path / name / TIMESERIES_FILE)
        (tmp_path / name / "config.json").write_text(json.dumps({"drive.velocity": {"value": 1.5, "source": "t"}}))
        entries.append(entry(name, data))
    (tmp_path / "summary.json").write_text(json.dumps({"study": "rebuild", "cases": entries}))
    return tmp_path


@pytest.mark.slow  # a full report built twice: in CI, not in a plain pytest
def test_a_report_without_series_keeps_the_figures_and_charts_of_the_run(folder):
    first = rep.write_report(folder, OPTIONS)
    figures = sorted(p.name for p in (folder / FIGURE_DIR).glob("*.png"))
    chart_data = (folder / "report_assets" / interactive.DATA_FILE).read_text()
    assert figures and plots.read_figure_index(folder / FIGURE_DIR) == first["context"]["figures"]
    for name in ("a", "b"):  # what a clean checkout holds: no series
        (folder / name / TIMESERIES_FILE).unlink()
    again = rep.write_report(folder, OPTIONS)
    assert sorted(p.name for p in (folder / FIGURE_DIR).glob("*.png")) == figures
    assert (folder / "report_assets" / interactive.DATA_FILE).read_text() == chart_data
    assert again["context"]["figures"] == first["context"]["figures"]
    assert again["context"]["charts"]["charts"] == first["context"]["charts"]["charts"]
    page = again["html"].read_text()
    assert "time series is in this folder" in page and all(f"{FIGURE_DIR}/{name}" in page for name in figures)
    assert 'src="report_assets/uPlot.iife.min.js"' in page or "uPlot" in page


@pytest.mark.slow  # a full report built twice: in CI, not in a plain pytest
def test_a_study_whose_cases_all_failed_writes_no_stale_figures(folder):
    rep.write_report(folder, OPTIONS)
    data = json.loads((folder / "summary.json").read_text())
    for case in data["cases"]:
        case.update(status="failed", error="it broke")
    (folder / "summary.json").write_text(json.dumps(data))
    rep.write_report(folder, OPTIONS)
    assert not list((folder / FIGURE_DIR).glob("*.png")) and not (folder / "report_assets").exists()


def _page_and_figures(folder) -> dict[str, bytes]:
    names = ["report.html", "report.md", *(f"{FIGURE_DIR}/{p.name}" for p in (folder / FIGURE_DIR).iterdir())]
    names += [f"report_assets/{p.name}" for p in (folder / "report_assets").iterdir()]
    return {name: (folder / name).read_bytes() for name in names}


def _full_disk_on_call(monkeypatch, module, name: str, call: int) -> None:
    """Make ``module.name`` raise ENOSPC from its ``call``-th call on (a disk that fills up mid-report)."""
    import errno

    real, calls = getattr(module, name), []

    def filling(*args, **kwargs):
        calls.append(1)
        if len(calls) >= call:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(*args, **kwargs)

    monkeypatch.setattr(module, name, filling)


FAST = {"first_screen": False, "grid_max_cases": 1}  # no browser, fewer figures


def _cheap_save(fig, path, dpi=80):
    """Stand-in for plots.save_figure: the file without drawing it (drawing is most of a report's time)."""
    import matplotlib.pyplot as plt

    plt.close(fig)
    path = Path(path)
    path.write_bytes(b"PNG of " + path.name.encode())
    return path


@pytest.fixture
def reported(tmp_path, monkeypatch):
    """A result folder with its report written (figures as stand-ins, not drawn)."""
    monkeypatch.setattr(plots, "save_figure", _cheap_save)
    folder = tmp_path / "RES"
    folder.mkdir()
    for i, name in enumerate(("a", "b")):
        (folder / name).mkdir()
        series(10.0 + i).to_parquet(folder / name / TIMESERIES_FILE)
    entries = [entry(name, series(10.0 + i)) for i, name in enumerate(("a", "b"))]
    (folder / "summary.json").write_text(json.dumps({"study": "rebuild", "cases": entries}))
    rep.write_report(folder, FAST)
    return folder


@pytest.mark.parametrize("where", ["figures", "charts", "page"])
def test_a_full_disk_leaves_the_old_report_whole_and_says_so_in_one_line(reported, monkeypatch, capsys, where):
    from pig_exudyn.cli import main

    folder = reported
    before = _page_and_figures(folder)
    assert len([n for n in before if n.endswith(".png")]) >= 3
    if where == "figures":
        _full_disk_on_call(monkeypatch, plots, "save_figure", 3)
    elif where == "charts":
        _full_disk_on_call(monkeypatch, interactive, "write_chart_data", 1)
    else:
        _full_disk_on_call(monkeypatch, rep, "write_text_atomic", 1)
    argv = ["report", str(folder), *(w for k, v in FAST.items() for w in ("--option", f"{k}={v}"))]
    code = main(argv)
    if where != "page":  # the disk filled before anything was renamed over: the old report, byte for byte
        assert _page_and_figures(folder) == before
    else:  # the new figures are in place whole; the old page names each of them
        page = (folder / "report.html").read_bytes()
        assert page == before["report.html"]
        pngs = sorted(Path(n).name for n in before if n.endswith(".png"))
        assert sorted(p.name for p in (folder / FIGURE_DIR).glob("*.png")) == pngs
        assert all(f"{FIGURE_DIR}/{name}".encode() in page for name in pngs)
    assert not [p.name for p in folder.iterdir() if p.name.startswith(".")]  # nothing staged is left
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"no space left on the device of {folder}" in err[0], err
    assert err[0].endswith(" ".join(["pig-exudyn", *argv]))
