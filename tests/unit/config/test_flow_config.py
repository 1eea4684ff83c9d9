"""Bad flow-drive input through ``pig-exudyn validate`` (one line, exit 2, the key named), user media, hashes.

No simulation runs here: every study is validated or resolved in-process.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pig_exudyn.cli import main
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.study import load_study
from pig_exudyn.errors import MESSAGE_LIMIT

#: a liquid medium with density and viscosity but no bulk modulus (a liquid's wave speed needs it)
THIN_OIL_NO_BULK = """\
name: thin_oil
description: a thin oil, its bulk modulus left out
parameters:
  medium:
    kind: {value: liquid, source: "test"}
    density: {value: 820 kg/m^3, source: "test"}
    viscosity: {value: 3 mPa*s, source: "test"}
"""

#: the same oil with its bulk modulus
THIN_OIL = THIN_OIL_NO_BULK + '    bulk_modulus: {value: 1.4 GPa, source: "test"}\n'


def validate(capsys, path: Path) -> tuple[int, list[str]]:
    code = main(["validate", str(path)])
    return code, capsys.readouterr().err.strip().splitlines()


def study(tmp_path: Path, settings: str, medium: str | None = None) -> Path:
    """A study of the paper set with ``settings`` (a YAML flow mapping body); ``medium`` as media/thin_oil.yaml."""
    if medium is not None:
        (tmp_path / "media").mkdir(exist_ok=True)
        (tmp_path / "media" / "thin_oil.yaml").write_text(medium, encoding="utf-8")
    path = tmp_path / "study.yaml"
    path.write_text(f"name: s\nparameters: paper\nset: {{{settings}}}\n", encoding="utf-8")
    return path


def one_line(code: int, err: list[str], source: Path, key: str, *fragments: str) -> str:
    """Exit 2, one stderr line that starts with the file and the key, no traceback, the fragments in it."""
    assert code == 2, err
    assert len(err) == 1, err
    line = err[0]
    assert line.startswith(f"pig-exudyn: error: {source}: {key}: "), line
    assert "Traceback" not in line and len(line) <= MESSAGE_LIMIT + 40
    for fragment in fragments:
        assert fragment in line, (fragment, line)
    return line


def test_a_medium_file_without_a_property_its_kind_needs(tmp_path, capsys):
    path = study(tmp_path, "drive.mode: flow, flow.medium: thin_oil", THIN_OIL_NO_BULK)
    code, err = validate(capsys, path)
    one_line(code, err, tmp_path / "media" / "thin_oil.yaml", "medium.bulk_modulus", "liquid", "bulk_modulus")


def test_an_unknown_medium_name(tmp_path, capsys):
    path = study(tmp_path, "drive.mode: flow, flow.medium: no_such_medium")
    code, err = validate(capsys, path)
    one_line(code, err, path, "flow.medium", "no_such_medium", "water")  # the known media are listed


@pytest.mark.parametrize("factor", [1.0, 2.0])
def test_a_bypass_not_smaller_than_the_bore(tmp_path, capsys, factor):
    bore = resolve_config(load_parameter_set("paper")).pipe.area  # pi D^2 / 4 of the paper's pipe
    path = study(tmp_path, f"drive.mode: flow, flow.bypass_area: {factor * bore!r} m^2")
    code, err = validate(capsys, path)
    one_line(code, err, path, "flow.bypass_area", "bore area")


def test_a_negative_line_pressure(tmp_path, capsys):
    path = study(tmp_path, "drive.mode: flow, flow.pressure: -1 MPa")
    code, err = validate(capsys, path)
    one_line(code, err, path, "flow.pressure", "must be > 0")


def test_a_grid_coarser_than_the_pig(tmp_path, capsys):
    length = resolve_config(load_parameter_set("paper")).body.length
    path = study(tmp_path, f"drive.mode: flow, flow.cell_length: {1.5 * length!r} m")
    code, err = validate(capsys, path)
    one_line(code, err, path, "flow.cell_length", "PIG's length", "body.length")


@pytest.mark.parametrize("key", ["flow.upstream_length", "flow.downstream_length"])
def test_a_column_shorter_than_two_cells(tmp_path, capsys, key):
    path = study(tmp_path, f"drive.mode: flow, flow.cell_length: 0.1 m, {key}: 0.15 m")
    code, err = validate(capsys, path)
    one_line(code, err, path, key, "two cells", "flow.cell_length")


def test_a_user_medium_beside_the_study_reaches_the_configuration(tmp_path, capsys):
    path = study(tmp_path, "drive.mode: flow, flow.medium: thin_oil", THIN_OIL)
    code, err = validate(capsys, path)
    assert code == 0, err
    medium = load_study(path).cases[0].config.medium
    assert medium.kind == "liquid"
    assert medium.density == pytest.approx(820.0, rel=1e-12)
    assert medium.viscosity == pytest.approx(3e-3, rel=1e-12)  # 3 mPa s in SI
    assert medium.bulk_modulus == pytest.approx(1.4e9, rel=1e-12)
    assert math.isnan(medium.molar_mass) and math.isnan(medium.temperature)  # a liquid needs no gas properties


def test_a_study_set_value_overrides_the_medium_file(tmp_path):
    path = study(tmp_path, "drive.mode: flow, flow.medium: thin_oil, medium.density: 850 kg/m^3", THIN_OIL)
    medium = load_study(path).cases[0].config.medium
    assert medium.density == pytest.approx(850.0, rel=1e-12) and medium.bulk_modulus == pytest.approx(1.4e9)


def test_flow_keys_leave_the_hash_of_another_drive_and_change_that_of_the_flow_drive():
    paper = load_parameter_set("paper")

    def digest(mode: str, **overrides) -> str:
        return resolve_config(paper, {"drive.mode": mode, **overrides}).config_hash()

    for changed in ({"flow.pressure": "7 MPa"}, {"flow.medium": "water"}, {"flow.cell_length": "0.05 m"}):
        assert digest("paper", **changed) == digest("paper"), changed
        assert digest("flow", **changed) != digest("flow"), changed
    assert digest("flow") != digest("paper")


@pytest.mark.parametrize("cell", ["1 um", "1e-9 m"])
def test_a_grid_of_more_cells_than_the_kernel_is_sized_for(tmp_path, capsys, cell):
    """flow.cell_length sizes the columns' arrays: 1 um over the paper set's columns is ~1e8 cells (refused
    before any array is made; issue: every setting that sizes an array has a stated range)."""
    path = study(tmp_path, f"drive.mode: flow, flow.cell_length: {cell}")
    code, err = validate(capsys, path)
    one_line(code, err, path, "flow.cell_length", "cells over the two columns", "1,000,000")
