"""Calibration targets taken from the paper's quoted numbers (config.calibration_parsing, workflows.calibrate).

No model runs here: the file format, the reading of a comparison row and, with a stand-in for the
model evaluation, which targets the fit evaluates at which point.
"""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path

import pytest

import pig_exudyn.workflows.calibrate as workflow
from pig_exudyn.analysis.paper_values import PaperComparison, load_paper_values
from pig_exudyn.errors import ConfigError
from pig_exudyn.workflows.calibrate import CalibrationResult, calibrate, load_calibration, select_reading

PAPER_CASE = "{drive.velocity: 1.5 m/s, body.com_offset: 0 mm}"
FIT = "fit: {contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}}\n"
K_TRUE = 6.0e4  #: [N/m] the stand-in model's answer


def calibration_file(tmp_path: Path, targets: str, extra: str = "", fit: str = FIT) -> Path:
    path = tmp_path / "calibration.yaml"
    path.write_text(f"name: fitted\nparameters: paper\n{fit}targets:\n{textwrap.dedent(targets)}{extra}")
    return path


def refused(tmp_path: Path, targets: str, extra: str = "", fit: str = FIT) -> ConfigError:
    path = calibration_file(tmp_path, targets, extra, fit)
    with pytest.raises(ConfigError) as info:
        load_calibration(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    return info.value


# ----------------------------------------------------------------------------- the file format


def test_paper_target_takes_value_unit_and_source_from_the_paper_values(tmp_path):
    spec = load_calibration(
        calibration_file(
            tmp_path,
            f"""\
        - {{paper: axial_peak_v1.5, case: {PAPER_CASE}, reading: step, weight: 1}}
        - {{paper: axial_amplitude_peak_v1.5, case: {PAPER_CASE}, weight: 0}}
        - {{name: axial_peak_hz, paper: axial_amplitude_peak_v1.5, part: frequency, reading: paper_rate}}
        - {{paper: axial_fundamental_v1.5, reading: filtered}}
        - {{paper: pitch_min_front_v1.5, held_out: true, weight: 2}}
        """,
        )
    )
    axial, amplitude, frequency, fundamental, pitch = spec.targets
    assert (axial.name, axial.kind, axial.value, axial.unit) == ("axial_peak_v1.5", "paper", 9.09, "g")
    assert axial.source == "Sec. 5.1 (1), Fig. 6a" and axial.reading == "step" and axial.part == "value"
    assert axial.case_config.drive.velocity == pytest.approx(1.5) and axial.runs_case
    assert (amplitude.part, amplitude.value, amplitude.unit) == ("value", 0.25, "g")  # default: the value
    assert (frequency.name, frequency.part, frequency.value, frequency.unit) == (
        "axial_peak_hz",
        "frequency",
        75.6,
        "Hz",
    )
    assert frequency.reading == "paper_rate" and fundamental.reading == "filtered"
    assert (fundamental.part, fundamental.value, fundamental.unit) == ("frequency", 9.4, "Hz")  # only a frequency
    assert pitch.value == -7.01e4 and pitch.by_magnitude
    assert pitch.held_out and pitch.weight == 0 and pitch.role == "held out"  # held out: weight forced to 0
    assert [t.role for t in spec.targets] == ["fitted", "reported", "fitted", "fitted", "held out"]
    assert [t.at_every_point for t in spec.targets] == [True, False, True, True, False]
    assert spec.target_tolerance == pytest.approx(0.25)


def test_tolerance_is_a_relative_number(tmp_path):
    target = "- {paper: axial_peak_v1.5}\n"
    assert load_calibration(calibration_file(tmp_path, target, "tolerance: 10 %\n")).target_tolerance == 0.1
    assert load_calibration(calibration_file(tmp_path, target, "tolerance: 0.3\n")).target_tolerance == 0.3
    assert refused(tmp_path, target, "tolerance: 25\n").key == "tolerance"


@pytest.mark.parametrize(
    "target, key, fragment",
    [
        (
            "{paper: axial_peak_v1.5, case: {drive.velocity: 2.5 m/s}}",
            "targets[0].case.drive.velocity",
            "not the case of paper value axial_peak_v1.5 (1.5 m/s)",
        ),
        (
            "{paper: axial_peak_v1.5, case: {body.com_offset: 10 mm}}",
            "targets[0].case.body.com_offset",
            "is for the middle",
        ),
        (
            "{paper: pitch_front_first_pulse_com_front, case: {body.com_offset: -10 mm}}",
            "targets[0].case.body.com_offset",
            "is for the front (body.com_offset > 0)",
        ),
        ("{paper: axial_peak_v1.6}", "targets[0].paper", "did you mean axial_peak_v1.5"),
        ("{paper: no_such_value}", "targets[0].paper", "not an id of the paper values"),
        ("{paper: pitch_psd_band_v1.5}", "targets[0].paper", "is a band"),
        ("{paper: axial_fundamental_v1.5, part: value}", "targets[0].part", "has no value"),
        ("{paper: axial_amplitude_peak_v1.5, part: phase}", "targets[0].part", "not a part"),
        ("{paper: axial_peak_v1.5, reading: fine}", "targets[0].reading", "not a reading"),
        ("{paper: axial_peak_v1.5, value: 9}", "targets[0].value", "from its paper value"),
        ("{paper: axial_peak_v1.5, source: me}", "targets[0].source", "from its paper value"),
        ("{metric: peak_axial_acc_com_g, value: 9, reading: step}", "targets[0].reading", "paper targets only"),
        ("{paper: axial_peak_v1.5, metric: peak_axial_acc_com_g}", "targets[0]", "give one of"),
        ("{paper: axial_peak_v1.5, held_out: yes please}", "targets[0].held_out", "true or false"),
        ("{paper: axial_peak_v1.5, held_out: true}", "targets", "weight > 0"),
    ],
)
def test_bad_paper_targets_are_refused_naming_the_key(tmp_path, target, key, fragment):
    error = refused(tmp_path, f"- {target}\n")
    assert error.key == key and fragment in str(error)


def test_at_most_four_parameters_with_run_targets(tmp_path):
    keys = ("contact.stiffness", "disc.rod_mass", "disc.rod_length", "body.mass", "disc.k_radial")
    fit = "fit:\n" + "".join(f"  {k}: {{start: 1, min: 0.1, max: 10}}\n" for k in keys)
    fit = (
        fit.replace(
            "contact.stiffness: {start: 1, min: 0.1, max: 10}",
            "contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}",
        )
        .replace("disc.rod_mass: {start: 1, min: 0.1, max: 10}", "disc.rod_mass: {start: 5 g, min: 1 g, max: 9 g}")
        .replace(
            "disc.rod_length: {start: 1, min: 0.1, max: 10}", "disc.rod_length: {start: 20 mm, min: 5 mm, max: 40 mm}"
        )
        .replace("body.mass: {start: 1, min: 0.1, max: 10}", "body.mass: {start: 3 kg, min: 1 kg, max: 9 kg}")
        .replace(
            "disc.k_radial: {start: 1, min: 0.1, max: 10}",
            "disc.k_radial: {start: 1e4 N/m, min: 1e3 N/m, max: 1e6 N/m}",
        )
    )
    frequency = "- {frequency: 40 Hz, modes: [heave]}\n"
    assert len(load_calibration(calibration_file(tmp_path, frequency, fit=fit)).parameters) == 5  # modal only: fine
    for target in (
        "- {paper: axial_peak_v1.5}\n",
        "- {metric: peak_axial_acc_com_g, value: 9}\n",
        frequency + "- {paper: axial_peak_v1.5, held_out: true}\n",
    ):
        error = refused(tmp_path, target, fit=fit)
        assert error.key == "fit" and "at most 4" in str(error)


def test_fitting_the_case_of_a_paper_value_is_refused(tmp_path):
    fit = "fit: {drive.velocity: {start: 1.5 m/s, min: 1 m/s, max: 2 m/s}}\n"
    error = refused(tmp_path, "- {paper: axial_peak_v1.5}\n", fit=fit)
    assert error.key == "fit.drive.velocity" and "off the paper's" in str(error)


# ----------------------------------------------------------------------------- residuals and readings


def test_negative_paper_values_are_compared_by_magnitude(tmp_path):
    spec = load_calibration(calibration_file(tmp_path, "- {paper: pitch_min_front_v1.5}\n- {paper: axial_peak_v1.5}\n"))
    pitch, axial = spec.targets
    assert pitch.residual(-5.0e4) == pytest.approx((5.0e4 - 7.01e4) / 7.01e4)
    assert pitch.residual(8.0e4) == pytest.approx((8.0e4 - 7.01e4) / 7.01e4)
    assert axial.residual(10.0) == pytest.approx((10.0 - 9.09) / 9.09)  # a positive value keeps its sign
    result = made_up_result(spec, start=[-8.0e4, 9.09], final=[-7.01e4, 9.09])
    assert result.residuals(result.start_model) == pytest.approx([(8.0e4 - 7.01e4) / 7.01e4, 0.0])
    assert result.residuals() == pytest.approx([0.0, 0.0])


def comparison_rows(paper_id: str) -> list[PaperComparison]:
    """Rows as compare_with_paper writes them, distinct per reading (step 1x, paper rate 2x, filtered 3x)."""
    from pig_exudyn.analysis.paper_values import measured_values
    from pig_exudyn.analysis.spectra import SpectralPeak

    pv = next(v for v in load_paper_values() if v.id == paper_id)

    class Signal:  # just what measured_values reads of a SignalAnalysis for these measures
        fundamental_hz = 10.0
        events = {"record": type("Event", (), {"peak_abs": 5.0, "max_value": 5.0, "min_value": -5.0})()}
        spectrum = type("Spectrum", (), {"frequency_hz": None, "amplitude": None})()
        amplitude_peak = SpectralPeak(70.0, 0.2)

    rows = measured_values(pv, Signal(), None)
    return [PaperComparison(pv, what, unit, paper, ours, 2 * ours, 3 * ours) for what, unit, paper, ours in rows]


@pytest.mark.parametrize("reading, factor", [("step", 1), ("paper_rate", 2), ("filtered", 3)])
def test_reading_selection_picks_the_right_field(tmp_path, reading, factor):
    spec = load_calibration(
        calibration_file(
            tmp_path,
            f"""\
        - {{paper: axial_amplitude_peak_v1.5, reading: {reading}}}
        - {{name: hz, paper: axial_amplitude_peak_v1.5, part: frequency, reading: {reading}}}
        - {{paper: axial_peak_v1.5, reading: {reading}}}
        - {{paper: axial_fundamental_v1.5, reading: {reading}}}
        """,
        )
    )
    value, frequency, peak, fundamental = spec.targets
    spectral = comparison_rows("axial_amplitude_peak_v1.5")
    assert select_reading(spectral, value) == pytest.approx(factor * 0.2)
    assert select_reading(spectral, frequency) == pytest.approx(factor * 70.0)
    assert select_reading(comparison_rows("axial_peak_v1.5"), peak) == pytest.approx(factor * 5.0)
    assert select_reading(comparison_rows("axial_fundamental_v1.5"), fundamental) == pytest.approx(factor * 10.0)
    assert math.isnan(select_reading(spectral, peak))  # rows of another paper value: no reading


# ----------------------------------------------------------------------------- which target is evaluated where


def stand_in_model(calls: list[list[str]]):
    """A model evaluation without a model: every target's value scales with sqrt(k / K_TRUE)."""

    def evaluate(config, values, targets):
        calls.append([t.name for t in targets])
        scale = math.sqrt(values["contact.stiffness"] / K_TRUE)
        return {"model": [t.value * scale for t in targets], "frequencies_hz": [], "kinds": []}

    return evaluate


def test_held_out_and_weight0_run_targets_are_evaluated_at_start_and_optimum_only(tmp_path, monkeypatch):
    calls: list[list[str]] = []
    monkeypatch.setattr(workflow, "evaluate_point", stand_in_model(calls))
    spec = load_calibration(
        calibration_file(
            tmp_path,
            """\
        - {name: heave, frequency: 40 Hz, modes: [heave]}
        - {name: disc, frequency: 400 Hz, modes: [disc], weight: 0}
        - {paper: axial_peak_v1.5}
        - {paper: pitch_min_front_v1.5, held_out: true}
        - {name: reported, metric: peak_axial_acc_com_g, value: 9.09, weight: 0}
        - {name: vertical, paper: vertical_max_front_v1.5, held_out: true}
        """,
        )
    )
    result = calibrate(spec, jobs=0)
    assert result.values["contact.stiffness"] == pytest.approx(K_TRUE, rel=1e-4)
    assert result.evaluations == len(calls) > 4
    for name in ("pitch_min_front_v1.5", "reported", "vertical"):
        assert sum(name in call for call in calls) == 2, name  # the start point and the optimum
    assert calls[0] == [t.name for t in spec.targets]  # the start point: every target in one evaluation
    assert calls[-1] == ["pitch_min_front_v1.5", "reported", "vertical"]  # the optimum: those the fit did not need
    assert all(call[:3] == ["heave", "disc", "axial_peak_v1.5"] for call in calls[:-1])
    assert result.start_model[3] == pytest.approx(-7.01e4 * math.sqrt(1e5 / K_TRUE))
    assert result.final_model[3] == pytest.approx(-7.01e4, rel=1e-4)
    assert all(math.isnan(v) for v in result.sensitivity[3]) and result.sensitivity[2][0] == pytest.approx(
        0.5, rel=1e-2
    )


def test_a_negative_fitted_paper_value_is_fitted_by_magnitude(tmp_path, monkeypatch):
    calls: list[list[str]] = []
    monkeypatch.setattr(workflow, "evaluate_point", stand_in_model(calls))
    spec = load_calibration(calibration_file(tmp_path, "- {paper: pitch_min_front_v1.5}\n"))
    result = calibrate(spec, jobs=0)
    assert result.values["contact.stiffness"] == pytest.approx(K_TRUE, rel=1e-4)
    assert result.final_model[0] == pytest.approx(-7.01e4, rel=1e-4) and result.weighted_rms() < 1e-4


# ----------------------------------------------------------------------------- the report


def made_up_result(spec, start: list[float], final: list[float], values: dict | None = None) -> CalibrationResult:
    values = values or {k: v for p in spec.parameters for k, v in p.expand(p.start).items()}
    n = len(spec.targets)
    sensitivity = [
        [0.5] * len(spec.parameters) if t.at_every_point else [math.nan] * len(spec.parameters) for t in spec.targets
    ]
    assert len(start) == len(final) == n
    return CalibrationResult(spec, values, start, final, sensitivity, 3, 0.1, "made up", 0.0)


def test_report_has_residuals_held_out_section_and_bound_flags(tmp_path):
    from pig_exudyn.report.text_reports import calibration_markdown

    spec = load_calibration(
        calibration_file(
            tmp_path,
            """\
        - {name: heave, frequency: 40 Hz, modes: [heave]}
        - {paper: axial_peak_v1.5}
        - {name: reported, paper: axial_peak_v1.5, reading: paper_rate, weight: 0}
        - {paper: pitch_min_front_v1.5, held_out: true}
        """,
            "tolerance: 10 %\n",
        )
    )
    result = made_up_result(
        spec, [44.0, 12.0, 8.0, -5.0e4], [40.0, 9.5, 8.0, -7.5e4], {"contact.stiffness": 1.005e4}
    )  # 0.5 % above its lower bound
    text = calibration_markdown(result)
    assert "## Residuals" in text and "## Held out (generalisation)" in text and "within 10 %" in text
    residuals, held_out = text.split("## Residuals")[1].split("## Held out (generalisation)")
    assert "| axial_peak_v1.5 | 9.09 g |" in residuals and "+4.5 % | yes | fitted |" in residuals
    assert "| reported |" in residuals and "-12.0 % | no | reported |" in residuals
    assert "pitch_min_front_v1.5" not in residuals
    assert "| pitch_min_front_v1.5 | -7.01e+04 deg/s² |" in held_out and "+7.0 % | yes | held out |" in held_out
    assert "**at bound**" in text.split("## Residuals")[0]

    from pig_exudyn.workflows.calibration_output import calibration_record

    record = calibration_record(result)
    assert [t["name"] for t in record["targets"]] == ["heave", "axial_peak_v1.5", "reported"]
    assert [t["name"] for t in record["held_out"]] == ["pitch_min_front_v1.5"]
    assert [t["within_tolerance"] for t in record["targets"]] == [True, True, False]
    assert record["held_out"][0]["paper"]["id"] == "pitch_min_front_v1.5"
    assert record["held_out"][0]["residual_fitted"] == pytest.approx((7.5e4 - 7.01e4) / 7.01e4)
    assert record["parameters"][0]["at_bound"] is True and record["tolerance"] == 0.1
    assert set(record["sensitivity"]["rows"]) == {"heave", "axial_peak_v1.5"}  # the targets the fit evaluated


def test_written_report_carries_the_held_out_section(tmp_path):
    from pig_exudyn.workflows.calibration_output import write_calibration

    spec = load_calibration(
        calibration_file(
            tmp_path,
            """\
        - {paper: axial_peak_v1.5}
        - {paper: pitch_min_front_v1.5, held_out: true}
        """,
        )
    )
    out = tmp_path / "report"
    write_calibration(made_up_result(spec, [9.0, -7.0e4], [9.1, -7.0e4]), out, tmp_path / "parameters")
    record = json.loads((out / "calibration.json").read_text())
    assert [t["name"] for t in record["held_out"]] == ["pitch_min_front_v1.5"]
    assert "Held out (generalisation)" in (out / "calibration.md").read_text()
    assert "Held out (generalisation)" in (out / "calibration.html").read_text()


def test_at_bound_is_within_one_percent_in_log(tmp_path):
    spec = load_calibration(calibration_file(tmp_path, "- {paper: axial_peak_v1.5}\n"))
    parameter = spec.parameters[0]  # contact.stiffness in [1e4, 1e6] N/m
    assert parameter.at_bound(1.0e4) and parameter.at_bound(1.009e4) and parameter.at_bound(0.992e6)
    assert not parameter.at_bound(1.02e4) and not parameter.at_bound(1e5)
