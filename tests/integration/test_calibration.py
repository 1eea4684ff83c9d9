"""Calibration (pig_exudyn.workflows.calibrate).

Recovering known parameters, the file format, the CLI, the shipped set.
"""

from __future__ import annotations

import argparse
import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
import yaml

from pig_exudyn.cli.modes import MODES_COMMANDS, add_modes_commands
from pig_exudyn.config.parameter_sets import (
    ENVIRONMENT_VARIABLE,
    ParameterSet,
    available_parameter_sets,
    load_parameter_set,
    package_folder,
)
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.errors import ConfigError
from pig_exudyn.workflows.calibrate import calibrate, evaluate_point, load_calibration
from pig_exudyn.workflows.modes import compute_modes

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "studies" / "calibrate_table2.yaml"
TRUE = {"contact.stiffness": 6.0e4, "disc.rod_mass": 2.5e-3}  # SI, what the fit must find


def write(tmp_path: Path, text: str, name: str = "calibration.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def synthetic_targets() -> dict[str, float]:
    """Frequencies [Hz] the model itself gives at TRUE."""
    cfg = resolve_config(load_parameter_set("paper")).replace(**TRUE)
    modes = compute_modes(cfg, sliding=False).modes
    heave = next(m for m in modes if m.kind in ("heave", "lateral"))
    tilt = next(m for m in modes if m.kind in ("pitch", "yaw"))
    disc = next(m for m in modes if m.kind in ("rod flapping", "disc breathing", "disc radial"))
    return {"heave": heave.frequency_hz, "tilt": tilt.frequency_hz, "disc": disc.frequency_hz}


def synthetic_file(
    tmp_path: Path, targets: dict[str, float], name: str = "recovered", max_evaluations: int = 40
) -> Path:
    return write(
        tmp_path,
        f"""\
        name: {name}
        description: synthetic targets made by the model at known parameters
        parameters: paper
        fit:
          contact.stiffness: {{start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}}
          disc.rod_mass: {{start: 5 g, min: 0.5 g, max: 20 g}}
        targets:
          - {{name: heave, frequency: {targets["heave"]!r} Hz, modes: [heave, lateral], rank: 1, source: model}}
          - {{name: tilt, frequency: {targets["tilt"]!r} Hz, modes: [pitch, yaw], rank: 1, source: model}}
          - {{name: disc, frequency: {targets["disc"]!r} Hz, modes: [disc], rank: 1, source: model}}
        optimizer: {{max_evaluations: {max_evaluations}, relative_step: 0.01, tolerance: 1e-8}}
        """,
    )


def test_calibration_recovers_known_parameters_from_the_models_own_frequencies(tmp_path):
    spec = load_calibration(synthetic_file(tmp_path, synthetic_targets()))
    result = calibrate(spec, jobs=0)  # in this process: the test's time budget, not the CLI's process isolation
    for key, value in TRUE.items():
        assert result.values[key] == pytest.approx(value, rel=5e-3), key
    assert result.weighted_rms() < 1e-3
    sensitivity = np.array(result.sensitivity)
    # the body modes hang on the contact stiffness, the disc (rod flapping) mode on the rod mass (~ -1/2)
    assert sensitivity[0, 0] > 0.1 and abs(sensitivity[0, 1]) < 0.05
    assert sensitivity[2, 1] == pytest.approx(-0.5, abs=0.1)


def test_calibration_file_errors_name_the_key(tmp_path):
    base = (
        "name: x1\nparameters: paper\nfit: {disc.rod_mass: {start: 5 g, min: 1 g, max: 9 g}}\n"
        "targets: [{name: t, frequency: 40 Hz, modes: [heave]}]\n"
    )
    cases = [
        (base + "fits: 1\n", "unknown calibration key"),
        (base.replace("min: 1 g", "min: 6 g"), "outside"),
        (base.replace("disc.rod_mass", "disc.segments"), "fittable"),
        (base.replace("modes: [heave]", "modes: [wobble]"), "modes must list kinds"),
        (base.replace("40 Hz", "40 m"), "wrong dimension"),
        (base.replace("name: x1", "name: paper"), "overwrite the base"),
        (base.replace("frequency: 40 Hz, modes: [heave]", "metric: peak_axial_acc_com_g, value: 9"), None),  # valid
        (base.replace("frequency: 40 Hz, modes: [heave]", "metric: peak_jerk, value: 9"), "not a peak metric"),
        (base.replace("modes: [heave]", "modes: [heave], weight: 0"), "weight > 0"),
        (
            base.replace(
                "{start: 5 g, min: 1 g, max: 9 g}", "{start: 5 g, min: 1 g, max: 9 g, link: {disc.rod_length: 1}}"
            ),
            "linked key must be a quantity in kg",
        ),
    ]
    for text, message in cases:
        path = write(tmp_path, text)
        if message is None:
            assert load_calibration(path).targets[0].metric == "peak_axial_acc_com_g"
            continue
        with pytest.raises(ConfigError, match=message) as info:
            load_calibration(path)
        assert str(path) in str(info.value)


def test_linked_parameter_moves_both_discs(tmp_path):
    path = write(
        tmp_path,
        """\
        name: linked
        parameters: paper
        fit: {disc.front_position: {start: 90 mm, min: 60 mm, max: 99 mm, link: {disc.rear_position: -1}}}
        targets: [{name: tilt, frequency: 70 Hz, modes: [pitch]}]
        """,
    )
    spec = load_calibration(path)
    assert spec.config.disc.rear_position == pytest.approx(-0.09)
    assert spec.parameters[0].expand(0.095) == {"disc.front_position": 0.095, "disc.rear_position": -0.095}
    model = evaluate_point(spec.config, spec.parameters[0].expand(0.095), spec.targets)["model"][0]
    shorter = evaluate_point(spec.config, spec.parameters[0].expand(0.085), spec.targets)["model"][0]
    assert model > shorter  # longer arms


def run_cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="pig-exudyn")
    add_modes_commands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args([str(a) for a in argv])
    return MODES_COMMANDS[args.command](args)


@pytest.mark.slow  # a calibration through the command line: in CI, not in a plain pytest
def test_calibrate_command_one_evaluation_per_process(tmp_path):
    targets = synthetic_targets()
    path = synthetic_file(tmp_path, targets, name="cli_set", max_evaluations=2)
    out, params = tmp_path / "report", tmp_path / "parameters"
    assert run_cli(["calibrate", path, "--out", out, "--jobs", "2", "--parameters-dir", params]) == 0
    record = json.loads((out / "calibration.json").read_text())
    assert [t["name"] for t in record["targets"]] == ["heave", "tilt", "disc"]
    assert set(record["sensitivity"]["rows"]) == {"heave", "tilt", "disc"}
    assert (out / "calibration.md").exists() and (out / "calibration.yaml").exists()
    document = yaml.safe_load((params / "cli_set.yaml").read_text())
    # the written set names its base and holds what was fitted or fixed, each with a unit and a source
    assert document["base"] == "paper"
    values = {f"{s}.{k}": e["value"] for s, entries in document["parameters"].items() for k, e in entries.items()}
    sources = {f"{s}.{k}": e["source"] for s, entries in document["parameters"].items() for k, e in entries.items()}
    assert "contact.stiffness" in values and set(values) <= set(PARAMETER_SPECS)
    assert "calibrated" in sources["contact.stiffness"] and "residual" in sources["contact.stiffness"]
    base = load_parameter_set("paper")
    merged = ParameterSet("cli_set", document["description"], {**base.values, **values}, {**base.sources, **sources})
    cfg = resolve_config(merged)
    assert cfg.contact.stiffness == pytest.approx(record["parameters"][0]["fitted"], rel=1e-5)
    # nothing is replaced without --force, and the check comes before the work
    with pytest.raises(ConfigError, match="--force"):
        run_cli(["calibrate", path, "--out", out, "--jobs", "1", "--parameters-dir", params])
    with pytest.raises(ConfigError, match="--jobs"):
        run_cli(["calibrate", path, "--out", tmp_path / "other", "--jobs", "0"])


# ----------------------------------------------------------------------------- where the new set goes


def made_up_result(spec):
    """A CalibrationResult with invented numbers: for the output paths, not for the fit."""
    from pig_exudyn.workflows.calibrate import CalibrationResult

    values = {k: v for p in spec.parameters for k, v in p.expand(p.start).items()}
    n = len(spec.targets)
    return CalibrationResult(
        spec,
        values,
        [t.value for t in spec.targets],
        [t.value for t in spec.targets],
        [[0.0] * len(spec.parameters)] * n,
        1,
        0.1,
        "made up",
        0.0,
    )


def package_sets() -> dict[str, bytes]:
    """Every file under the package's parameter folder (media sets included), by relative path."""
    root = package_folder()
    return {str(p.relative_to(root)): p.read_bytes() for p in root.rglob("*") if p.is_file()}


def test_calibrate_writes_its_set_to_the_user_folder_not_the_package(tmp_path, monkeypatch):
    from pig_exudyn.workflows.calibration_output import check_outputs, write_calibration

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv(ENVIRONMENT_VARIABLE, raising=False)
    spec = load_calibration(synthetic_file(tmp_path, {"heave": 40.0, "tilt": 65.0, "disc": 400.0}, name="user_set"))
    before = package_sets()
    path = write_calibration(made_up_result(spec), tmp_path / "report")
    assert path == tmp_path / "parameters" / "user_set.yaml" and path.is_file()
    assert package_sets() == before  # nothing written into the installed package
    assert (tmp_path / "report" / "user_set.yaml").read_text() == path.read_text()
    loaded = load_parameter_set("user_set")  # loadable by name from this directory
    assert loaded.path == path and loaded.defined_in["contact.stiffness"] == "user_set"
    assert resolve_config(loaded).contact.stiffness == pytest.approx(1e5)
    with pytest.raises(ConfigError, match="package's own parameter folder"):
        check_outputs(tmp_path / "other", package_folder() / "user_set.yaml", force=True)
    with pytest.raises(ConfigError, match="package's own parameter folder"):
        write_calibration(made_up_result(spec), tmp_path / "other", package_folder(), force=True)
    assert package_sets() == before and not (tmp_path / "other").exists()


def test_calibrate_command_defaults_to_the_user_folder(tmp_path, monkeypatch, caplog):
    import pig_exudyn.workflows.calibrate as workflow

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv(ENVIRONMENT_VARIABLE, raising=False)
    monkeypatch.setattr(workflow, "calibrate", lambda spec, jobs, progress: made_up_result(spec))  # no fit here
    before = package_sets()
    assert run_cli(["calibrate", SHIPPED, "--out", tmp_path / "report"]) == 0
    assert (tmp_path / "parameters" / "paper_table2.yaml").is_file() and package_sets() == before
    # the shipped set of the same name is found first by name: the command says so
    assert any("found first" in r.getMessage() and "paper_table2" in r.getMessage() for r in caplog.records)


# ----------------------------------------------------------------------------- the shipped calibration


def test_shipped_calibration_file_is_valid():
    spec = load_calibration(SHIPPED)
    assert spec.name == "paper_table2" and spec.parameter_set.name == "paper"
    fitted = [t.value for t in spec.targets if t.weight > 0]
    assert fitted == [38.55, 40.77, 63.55, 67.25, 470.16]  # Table 2's non-rigid entries; 2.75 Hz has weight 0
    assert [t.value for t in spec.targets if t.weight == 0] == [2.75]


@pytest.mark.skipif(
    "paper_table2" not in available_parameter_sets(), reason="run pig-exudyn calibrate studies/calibrate_table2.yaml"
)
def test_shipped_calibrated_set_reproduces_its_recorded_frequencies():
    parameter_set = load_parameter_set("paper_table2")
    # the calibration (2026-12-16) ran in the redundant form; the tree gives Table 2's modes within 0.34 %
    cfg = resolve_config(parameter_set, {"model.coordinates": "redundant"})
    text = (ROOT / "pig_exudyn" / "config" / "parameters" / "paper_table2.yaml").read_text()
    record = yaml.safe_load(text)["calibration"]
    spec = load_calibration(SHIPPED)
    model = evaluate_point(cfg, {}, spec.targets)["model"]
    for target, value in zip(record["targets"], model):
        assert value == pytest.approx(target["model_fitted"], rel=1e-4), target["name"]
        if target["weight"] > 0:
            assert abs(value / target["target"] - 1) < 0.05, target["name"]  # Table 2 within 5 %
    assert math.isclose(cfg.disc.rear_position, -cfg.disc.front_position)


def test_peak_target_runs_the_case(tmp_path):
    # a metric target costs a time integration; here a 10 ms run (the weld is not reached: a small peak)
    path = write(
        tmp_path,
        """\
        name: peaks
        parameters: paper
        fit: {contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}}
        targets:
          - {name: axial, metric: peak_axial_acc_com_g, value: 9.09, case: {solver.end_time: 0.01 s},
             source: "Sec. 5.1"}
        """,
    )
    spec = load_calibration(path)
    assert spec.targets[0].case_config.solver.end_time == pytest.approx(0.01)
    result = evaluate_point(spec.config, {"contact.stiffness": 2e5}, spec.targets)
    assert "error" not in result and 0.0 <= result["model"][0] < 1.0  # steady sliding before the weld [g]


def test_paper_targets_read_one_run_per_point_and_report_the_held_out(tmp_path):
    # a paper target costs a time integration per point: 0.35 s (the front disc meets the weld at ~0.28 s),
    # one fitted parameter, one Jacobian; in this process (jobs=0)
    from pig_exudyn.workflows.calibration_output import write_calibration

    path = write(
        tmp_path,
        """\
        name: paper_peaks
        parameters: paper
        set: {solver.end_time: 0.35 s}
        fit: {contact.stiffness: {start: 1e5 N/m, min: 1e4 N/m, max: 1e6 N/m}}
        targets:
          - {paper: axial_peak_v1.5, case: {drive.velocity: 1.5 m/s, body.com_offset: 0 mm}, reading: step}
          - {name: axial_metric, metric: peak_axial_acc_com_g, value: 9.09, weight: 0}
          - {name: axial_paper_rate, paper: axial_peak_v1.5, reading: paper_rate, weight: 0}
          - {paper: pitch_min_front_v1.5, held_out: true}
        optimizer: {max_evaluations: 1}
        """,
    )
    spec = load_calibration(path)
    result = calibrate(spec, jobs=0)
    ran = [entry["targets"] for entry in result.history]
    assert ran[0] == [t.name for t in spec.targets] and ran[-1] == [
        "axial_metric",
        "axial_paper_rate",
        "pitch_min_front_v1.5",
    ]
    assert all(names == ["axial_peak_v1.5"] for names in ran[1:-1]) and len(ran) <= 4
    for model in (result.start_model, result.final_model):
        step, metric, paper_rate, pitch = model
        assert step == pytest.approx(metric, rel=1e-9)  # at step resolution: the summary's own peak
        assert 0.0 < paper_rate <= step * (1 + 1e-9)  # point-sampled at 250 Hz misses part of the spike
        assert pitch < 0.0  # a minimum, compared by magnitude
    assert result.residuals()[3] == pytest.approx((abs(result.final_model[3]) - 7.01e4) / 7.01e4)
    out = tmp_path / "report"
    write_calibration(result, out, tmp_path / "parameters")
    record = json.loads((out / "calibration.json").read_text())
    assert [t["role"] for t in record["targets"]] == ["fitted", "reported", "reported"]
    assert [t["name"] for t in record["held_out"]] == ["pitch_min_front_v1.5"]
    assert "Held out (generalisation)" in (out / "calibration.md").read_text()
