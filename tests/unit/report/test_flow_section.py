"""The flow drive in the reports: the study report's section on the medium's push and the speed metrics of a sweep."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pig_exudyn.analysis.case_analysis import CaseAnalysis, ReportOptions
from pig_exudyn.analysis.flow_pulse import triangle
from pig_exudyn.report import flow_section
from pig_exudyn.report.study_table import write_study_table
from pig_exudyn.report.sweep_report import write_sweep_report
from pig_exudyn.report.sweep_speed import PANEL_FIGURE, metric_numbers
from pig_exudyn.results.study_folder import CaseRecord
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, write_study_summary
from pig_exudyn.results.timeseries import TimeSeries

TIME = np.arange(0.0, 0.5, 1e-4)  # [s]
CONTACTS = {"front disc": 0.2, "rear disc": 0.3}  # [s]


def flow_case(name: str, medium: str, height_n: float, flow: bool = True, mode: str | None = "flow") -> CaseAnalysis:
    """A made-up flow-driven case: two triangular force pulses 100 ms apart, pressures to match."""
    pulse = triangle(TIME, 0.195, 0.2, 0.205, height_n) + triangle(TIME, 0.295, 0.3, 0.305, height_n)
    area = 0.0177  # [m^2]
    columns = {
        "time_s": TIME,
        "axial_velocity_m_s": 1.5 - 1e-3 * pulse,
        "flow_force_n": 70.0 + pulse,
        "pressure_upstream_pa": 5e6 + (70.0 + pulse) / (2 * area),
        "pressure_downstream_pa": 5e6 - (70.0 + pulse) / (2 * area),
    }
    if not flow:
        columns = {k: v for k, v in columns.items() if not k.startswith("pressure")}
    entry = CaseSummary(
        name,
        parameters={"flow.medium": medium, "drive.velocity": 1.5, **({"drive.mode": mode} if mode else {})},
        metrics=CaseMetrics({}, front_disc_bead_peak_force_time_s=0.2, rear_disc_bead_peak_force_time_s=0.3),
    )
    windows = {"front disc": (0.19, 0.29), "rear disc": (0.29, float(TIME[-1]))}
    speed = {
        "speed_excursion_ratio": 1.0,
        "min_speed_m_s": 1.4,
        "stalled": False,
        "largest_pressure_difference_pa": 4e3,
    }
    return CaseAnalysis(entry, TimeSeries(columns), windows, {}, {}, speed=speed)


def write_case(folder: Path, entry: CaseSummary, values: dict[str, float]) -> None:
    """A case folder as pig-exudyn run leaves it (config.json, a stub series, case.json)."""
    case = folder / entry.name
    case.mkdir(parents=True)
    (case / "config.json").write_text(json.dumps({k: {"value": v, "source": "test"} for k, v in values.items()}))
    (case / "timeseries.csv").write_text("time_s\n0\n")
    (case / "case.json").write_text(json.dumps(CaseRecord(entry, f"hash-{entry.name}", "now", {}).to_dict()))


def test_a_study_without_flow_driven_cases_has_no_section(tmp_path):
    cases = [flow_case("paper", "natural_gas", 40.0, flow=False, mode="paper")]
    assert flow_section.flow_cases(cases) == []
    assert flow_section.flow_cases([flow_case("zeros", "natural_gas", 40.0, mode="paper")]) == []
    older = flow_case("older", "natural_gas", 40.0, mode=None)  # drive.mode not listed: read from the series
    assert flow_section.flow_cases([older]) == [older]
    assert flow_section.write_flow_figures(cases, tmp_path, ReportOptions()) == []
    assert flow_section.flow_context(cases, [], ReportOptions()) is None


def test_the_section_draws_a_figure_per_medium_and_the_whole_run(tmp_path):
    cases = [flow_case("gas", "natural_gas", 40.0), flow_case("water", "water", 120.0)]
    figures = flow_section.write_flow_figures(cases, tmp_path / "report_figures", ReportOptions())
    names = [f["path"].split("/")[-1] for f in figures]
    assert names == ["flow_welds_0.png", "flow_welds_1.png", "flow_record.png"]
    assert {f["key"] for f in figures} == {flow_section.FLOW_KEY}
    assert all("[kPa]" in f["caption"] for f in figures)
    for name in names:
        assert Image.open(tmp_path / "report_figures" / name).size[0] > 300


def test_the_pulse_table_reads_each_disc_and_the_first_spectral_peak(tmp_path):
    cases = [flow_case("gas", "natural_gas", 40.0)]
    context = flow_section.flow_context(cases, [], ReportOptions())
    pulses, speed = context["tables"]
    assert pulses.title == "Drive force at the welds"
    assert [row[:2] for row in pulses.rows] == [["gas", "front disc"], ["gas", "rear disc"]]
    row = dict(zip(pulses.columns, pulses.rows[0]))
    assert row["F0 [N]"] == pytest.approx(70.0)
    assert row["peak F - F0 [N]"] == pytest.approx(40.0)
    assert row["peak time from contact [ms]"] == pytest.approx(0.0, abs=1e-6)
    assert row["duration at half height [ms]"] == pytest.approx(5.0, abs=1e-6)
    assert row["triangle R², symmetric [-]"] == pytest.approx(1.0, abs=1e-9)
    assert row["first spectral peak [Hz]"] == pytest.approx(10.0)
    assert "coefficient of determination" in pulses.note
    assert speed.rows[0][:2] == ["gas", 1.0]
    assert dict(zip(speed.columns, speed.rows[0]))["largest pressure difference [kPa]"] == pytest.approx(4.0)


def test_metric_numbers_count_a_switch_as_one_or_zero():
    assert metric_numbers([2.0, True, False]).tolist() == [2.0, 1.0, 0.0]
    assert np.isnan(metric_numbers([None, "text"])).all()


PRESSURES = (1e6, 5e6)  # [Pa]
SPEEDS = (1.5, 3.5)  # [m/s]
HEIGHTS = (1e-3, 2e-3, 3e-3)  # [m]


def flow_sweep_folder(tmp_path):
    """A three-key flow sweep (12 cases, more than a handful) whose entries hold the speed metrics."""
    folder = tmp_path / "flow_sweep"
    folder.mkdir()
    (folder / "study.yaml").write_text(
        "name: flow_sweep\nparameters: paper\nset: {drive.mode: flow}\n"
        "sweep: {flow.pressure: [1 MPa, 5 MPa], drive.velocity: [1.5 m/s, 3.5 m/s], "
        "weld.height: [1 mm, 2 mm, 3 mm]}\n"
    )
    entries = []
    for p in PRESSURES:
        for v in SPEEDS:
            for h in HEIGHTS:
                stalled = h == 3e-3 and p == 1e6
                extra = {
                    "speed_excursion_ratio": 1.0 + 10 * h * v,
                    "min_speed_m_s": v * (1 - 100 * h),
                    "stalled": stalled,
                    "time_held_s": 0.02 if stalled else 0.0,
                    "largest_pressure_difference_pa": 1e3 * v + 1e-3 * p,
                    "front_disc_stalled": stalled,
                }
                entry = CaseSummary(
                    f"p{p / 1e6:g}_v{v:g}_h{h * 1e3:g}",
                    metrics=CaseMetrics({"peak_axial_acc_com_g": 1e3 * h * v}, min_axial_velocity_m_s=v * 0.9),
                    extra=extra,
                )
                write_case(folder, entry, {"flow.pressure": p, "drive.velocity": v, "weld.height": h})
                entries.append(entry)
    write_study_summary(folder, StudySummary("flow_sweep", tuple(entries), "a flow sweep", "paper"))
    return folder


def test_the_speed_metrics_are_columns_of_the_tidy_table(tmp_path):
    paths = write_study_table(flow_sweep_folder(tmp_path))
    rows = list(csv.reader(paths["csv"].open()))
    header = rows[0]
    for column in (
        "speed_excursion_ratio [-]",
        "stalled",
        "time_held_s [s]",
        "largest_pressure_difference_pa [Pa]",
        "front_disc_stalled",
    ):
        assert column in header, column
    assert header.index("largest_pressure_difference_pa [Pa]") < header.index("front_disc_stalled")
    last = dict(zip(header, rows[-1]))  # p 5 MPa, v 3.5 m/s, h 3 mm
    assert last["stalled"] == "False" and float(last["speed_excursion_ratio [-]"]) == pytest.approx(1.105)


@pytest.mark.slow  # a whole sweep report with its figures: in CI, not in a plain pytest
def test_a_three_key_flow_sweep_has_speed_heat_maps_per_third_key(tmp_path):
    folder = flow_sweep_folder(tmp_path)
    out = write_sweep_report(folder, {"dpi": 40})
    names = [p.name for p in out["figures"]]
    assert PANEL_FIGURE in names
    caption = next(f["caption"] for f in out["context"]["figures"] if f["path"].endswith(PANEL_FIGURE))
    assert "a panel per weld.height [mm]" in caption
    findings = out["context"]["findings"]
    labels = [row[0] for row in findings.rows]
    assert any(label.startswith("Stalled") for label in labels)
    assert "Largest pressure difference across the PIG" in labels
    stalled = next(row for row in findings.rows if row[0].startswith("Stalled"))
    assert (stalled[2], stalled[4]) == (0.0, 1.0)  # least, largest: a switch counted 0 / 1


def test_a_flow_case_that_never_met_the_bead_says_why_its_figures_and_table_are_left_out(tmp_path):
    case = flow_case("short", "natural_gas", 0.0)
    case = CaseAnalysis(
        CaseSummary("short", parameters=case.entry.parameters, metrics=CaseMetrics({})), case.series, {}, {}, {}
    )
    figures = flow_section.write_flow_figures([case], tmp_path, ReportOptions())
    assert [f["path"].split("/")[-1] for f in figures] == ["flow_record.png"]
    context = flow_section.flow_context([case], figures, ReportOptions())
    assert [t.title for t in context["tables"]] == ["Speed through the welds"]
    assert any("no drive force pulse" in n for n in context["notes"])
    assert any("weld-passage figure is left out" in n for n in context["notes"])
