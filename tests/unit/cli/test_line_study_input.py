"""A line study on the command line: it validates, and bad line input is one line, exit 2, the key named."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from pig_exudyn.cli import main
from pig_exudyn.config.study import load_study

HEAD = """\
name: a_line
parameters: paper
set: {drive.mode: flow, flow.medium: natural_gas, flow.pressure: 5 MPa, drive.velocity: 2 m/s}
"""


def _study(tmp_path: Path, line: str) -> Path:
    path = tmp_path / "a_line.yaml"
    path.write_text(HEAD + textwrap.dedent(line))
    return path


def test_a_line_study_loads_with_its_line_in_si(tmp_path):
    study = load_study(_study(tmp_path, "line: {length: 1 km, seed: 7, speed_window: [0.5 m/s, 4 m/s]}\n"))
    assert study.line.length == 1000.0 and study.line.seed == 7
    assert study.line.speed_window == (0.5, 4.0)


@pytest.mark.parametrize(
    ("line", "key"),
    [
        (
            "line: {length: 100 m, features: [{kind: dent, position: 120 m, depth: 6 mm, length: 150 mm, "
            "clock: 0 deg}]}\n",
            "line.features[0].position",
        ),
        (
            "line: {length: 100 m, features: [{kind: girth_weld, position: 50 m, height: 2 mm}, "
            "{kind: dent, position: 50.05 m, depth: 6 mm, length: 150 mm, clock: 0 deg}]}\n",
            "line.features[1]",
        ),
        ("line: {length: 100 m, joint_length: 12.2 m, joint_jitter: 13 m}\n", "line.joint_jitter"),
        ("line: {length: 2000 km}\n", "line.length"),
        ("line: {length: 100 m, table_speeds: [2 m/s]}\n", "line.table_speeds"),
        ("line: {length: 100 m, passages: 0}\n", "line.passages"),
        ("line: {length: 100 m, cell_length: 2 blorps}\n", "line.cell_length"),
    ],
    ids=["beyond_end", "overlap", "jitter", "too_long", "one_speed", "no_passages", "unknown_unit"],
)
def test_bad_line_input_is_one_line_naming_the_key(tmp_path, capsys, line, key):
    code = main(["validate", str(_study(tmp_path, line))])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("pig-exudyn: error: ") and key in err[0], err[0]


@pytest.mark.parametrize("command", ["run", "validate"])
def test_a_feature_the_model_cannot_pass_is_refused_before_anything_runs(tmp_path, capsys, command):
    # a widening of 0.6 mm is wider than the paper set's 0.5 mm interference: the discs would leave the wall
    path = _study(tmp_path, "line: {length: 100 m, features: [{kind: bore_step, position: 50 m, step: 0.6 mm}]}\n")
    code = main([command, str(path)] + (["--out", str(tmp_path / "out"), "--no-progress"] if command == "run" else []))
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1 and "line.features[0].step" in err[0], err
    assert not (tmp_path / "out").exists()  # refused before a folder was made


@pytest.mark.parametrize(
    ("line", "key"),
    [
        (
            "line: {length: 100 m, method: continuous, features: [{kind: dent, position: 50 m, depth: 3 mm, "
            "length: 150 mm, clock: 180 deg}]}\n",
            "line.features[0].kind",
        ),
        ("line: {length: 100 m, method: both, inclination: [[0 m, 0 deg], [50 m, 1 deg]]}\n", "line.inclination"),
    ],
    ids=["dent", "inclined"],
)
def test_what_the_continuous_run_cannot_take_is_refused_before_anything_runs(tmp_path, capsys, line, key):
    code = main(["run", str(_study(tmp_path, line)), "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1 and key in err[0], err
    assert not (tmp_path / "out").exists()


def test_line_keys_sweep_and_set_like_every_other_key(tmp_path):
    path = _study(tmp_path, "line: {length: 1 km, seed: 7}\nsweep: {line.bead_height: [1 mm, 2 mm]}\n")
    study = load_study(path, {"line.seed": 8})
    heights = [c.line.bead_height.mean for c in study.cases]
    assert heights == [pytest.approx(1e-3), pytest.approx(2e-3)]
    assert {c.line.seed for c in study.cases} == {8} and study.line.seed == 8  # --set over the study's line
    assert all(not any(k.startswith("line.") for k in c.overrides) for c in study.cases)
    only_set = load_study(_study(tmp_path, "line: {length: 1 km}\n").with_name("a_line.yaml"))
    assert only_set.cases[0].line.length == 1000.0


def test_a_line_given_by_dotted_keys_alone_needs_its_length(tmp_path, capsys):
    path = tmp_path / "a_line.yaml"
    path.write_text(HEAD.replace("drive.velocity: 2 m/s}", "drive.velocity: 2 m/s, line.seed: 3}"))
    code = main(["validate", str(path)])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1 and "line.length" in err[0], err
