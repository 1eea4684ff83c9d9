"""What a study's cases are: ``--set`` of a varied key refused, ``--sweep``, per-case ``parameters:``.

Validate-level only (no Exudyn solve). Reference values are the shipped files: studies/*.yaml and
pig_exudyn/config/parameters/paper.yaml (disc.k_radial 50 N/mm, Table 1 of the paper).
"""

from __future__ import annotations

import argparse
import re
import textwrap
from pathlib import Path

import pytest

from pig_exudyn.cli import main, resume_command
from pig_exudyn.config.study import load_study
from pig_exudyn.config.study_cases import parse_cli_sweep
from pig_exudyn.errors import ConfigError

STUDIES = Path(__file__).resolve().parents[3] / "studies"
DOCS = Path(__file__).resolve().parents[3] / "docs"
VELOCITY = STUDIES / "paper_velocity.yaml"  # sweep: {drive.velocity: [1.5 m/s, 2.5 m/s, 3.5 m/s]}
RTOL = 1e-12


def cli(capsys, *argv) -> tuple[int, str, list[str]]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err.splitlines()


def one_line_error(code: int, err: list[str], *fragments: str) -> str:
    assert code == 2 and len(err) == 1, (code, err)
    for fragment in fragments:
        assert fragment in err[0], (fragment, err[0])
    return err[0]


def write(folder: Path, text: str, name: str = "study.yaml") -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text))
    return path


# ----------------------------------------------------------------- --set of a varied key


@pytest.mark.parametrize(
    "command",
    [
        ["validate"],
        ["run", "--no-progress", "--no-report"],
        ["modes", "--no-sliding"],
        ["animate-modes"],
    ],
    ids=lambda c: c[0],
)
def test_set_of_the_swept_key_is_one_line_naming_the_ways_that_work(capsys, tmp_path, command):
    # the README's old example: three 2 m/s cases named velocity-1.5m_s, -2.5m_s, -3.5m_s
    argv = [command[0], VELOCITY, *command[1:], "--set", "drive.velocity=2 m/s"]
    if command[0] in ("run", "modes", "animate-modes"):
        argv += ["--out", tmp_path / "out"]
    line = one_line_error(*cli(capsys, *argv)[::2], "--set: drive.velocity:", "sweep", "--case NAME")
    assert "--sweep drive.velocity=" in line
    assert not (tmp_path / "out").exists()  # refused before anything is written


@pytest.mark.parametrize(
    ("study", "key", "value", "what"),
    [
        ("fidelity_screening.yaml", "contact.stiffness", "1e5 N/m", "design"),  # a sampled range
        ("fidelity_screening.yaml", "drive.velocity", "2 m/s", "design"),  # the design's at: conditions
        ("coordinate_comparison.yaml", "model.coordinates", "minimal", "cases"),  # a cases list
        ("coordinate_comparison.yaml", "weld.height", "3 mm", "cases"),  # set: 2 mm, two cases 3 mm
        ("weld_speed_sweep.yaml", "weld.height", "2 mm", "sweep"),  # the other key of a two-key sweep
    ],
)
def test_set_of_any_varied_key_is_refused(study, key, value, what):
    with pytest.raises(ConfigError) as info:
        load_study(STUDIES / study, {key: value})
    assert info.value.source == "--set" and info.value.key == key
    assert what in str(info.value) and "--case NAME" in str(info.value)


def test_set_of_a_key_no_case_varies_still_reaches_every_case():
    study = load_study(VELOCITY, {"weld.height": "3 mm"})  # set: 2 mm in the study, not swept
    assert [c.config.weld.height for c in study.cases] == pytest.approx([3e-3] * 3, rel=RTOL)
    assert [c.config.drive.velocity for c in study.cases] == pytest.approx([1.5, 2.5, 3.5], rel=RTOL)


def test_set_over_cases_that_share_the_value_is_allowed_and_said():
    # weld_sweep_step_convergence: end_time 1.5 s in the v0.5 cases, 0.5 s in the v4 cases
    path = STUDIES / "weld_sweep_step_convergence.yaml"
    with pytest.raises(ConfigError, match="cases give it different values"):
        load_study(path, {"solver.end_time": "0.01 s"})
    study = load_study(path, {"solver.end_time": "0.01 s"}, cases=["v0.5_h5e-5", "v0.5_h2.5e-5"])
    assert [c.name for c in study.cases] == ["v0.5_h5e-5", "v0.5_h2.5e-5"]
    assert all(c.config.solver.end_time == pytest.approx(0.01, rel=RTOL) for c in study.cases)
    assert all(any("replaces the case's own '1.5 s'" in w for w in c.warnings) for c in study.cases)


def test_an_unknown_case_is_refused_listing_the_cases(capsys):
    line = one_line_error(*cli(capsys, "validate", VELOCITY, "--case", "velocity-2m_s")[::2], "--case")
    assert "velocity-1.5m_s" in line


# ----------------------------------------------------------------- --sweep


def test_sweep_replaces_the_studys_values_of_its_key(capsys):
    code, out, err = cli(capsys, "validate", VELOCITY, "--sweep", "drive.velocity=2 m/s,3 m/s")
    assert code == 0, err
    assert "2 case(s): velocity-2m_s, velocity-3m_s" in out
    study = load_study(VELOCITY, None, {"drive.velocity": ["2 m/s", "3 m/s"]})
    assert [c.config.drive.velocity for c in study.cases] == pytest.approx([2.0, 3.0], rel=RTOL)
    assert study.cases[0].value_sources()["drive.velocity"] == "--sweep: '2 m/s'"
    assert study.kind == "sweep"


def test_sweep_keeps_the_other_swept_key_as_a_product():
    # weld_speed_sweep: weld.height [1, 2, 3, 4 mm] x drive.velocity [0.5 ... 4 m/s]
    study = load_study(STUDIES / "weld_speed_sweep.yaml", None, {"drive.velocity": ["2 m/s", "3 m/s"]})
    assert len(study.cases) == 4 * 2
    assert study.cases[1].name == "height-1mm_velocity-3m_s"
    assert study.cases[1].config.weld.height == pytest.approx(1e-3, rel=RTOL)


def test_sweep_of_a_new_key_is_one_more_factor():
    study = load_study(VELOCITY, None, {"weld.height": ["1 mm", "3 mm"]})
    assert [c.name for c in study.cases][:2] == ["velocity-1.5m_s_height-1mm", "velocity-1.5m_s_height-3mm"]
    assert len(study.cases) == 3 * 2


def test_sweep_of_a_study_without_variation_makes_it_a_sweep(tmp_path):
    study = load_study(write(tmp_path, "name: one\n"), None, {"body.com_offset": ["-40 mm", "40 mm"]})
    assert study.kind == "sweep"
    assert [c.name for c in study.cases] == ["com_offset--40mm", "com_offset-40mm"]


def test_sweep_runs_every_case_of_a_cases_list_at_every_value():
    study = load_study(STUDIES / "paper_com_position.yaml", None, {"drive.velocity": ["2 m/s", "3 m/s"]})
    assert [c.name for c in study.cases][:2] == ["com_front_velocity-2m_s", "com_front_velocity-3m_s"]
    assert study.cases[0].config.body.com_offset == pytest.approx(0.04, rel=RTOL)  # the case's own set
    assert study.cases[1].config.drive.velocity == pytest.approx(3.0, rel=RTOL)  # over the study's 1.5 m/s


@pytest.mark.parametrize(
    ("study", "item", "fragments"),
    [
        ("coordinate_comparison.yaml", "drive.velocity=2 m/s", ["case v1.5_redundant", "sets it"]),
        ("fidelity_screening.yaml", "drive.velocity=2 m/s", ["design", "design.at"]),
        ("paper_velocity.yaml", "drive.velocty=2 m/s", ["drive.velocty", "did you mean drive.velocity"]),
        ("paper_velocity.yaml", "drive.velocity=2 m/s,-3 m/s", ["'-3 m/s' is out of range"]),
        ("paper_velocity.yaml", "drive.velocity", ["KEY=V1,V2"]),
        ("paper_velocity.yaml", "drive.velocity=2 m/s,,3 m/s", ["distinct values, none empty"]),
        ("paper_velocity.yaml", "drive.velocity=2 m/s,2 m/s", ["distinct values"]),
        ("paper_velocity.yaml", "parameters=paper,papr", ["parameters", "unknown parameter set 'papr'"]),
    ],
)
def test_bad_sweep_is_one_line_naming_the_option_and_key(capsys, study, item, fragments):
    code, _, err = cli(capsys, "validate", STUDIES / study, "--sweep", item)
    one_line_error(code, err, "pig-exudyn: error: --sweep", *fragments)


def test_set_of_a_key_sweep_varies_is_refused(capsys):
    code, _, err = cli(capsys, "validate", VELOCITY, "--sweep", "weld.height=1 mm,3 mm", "--set", "weld.height=2 mm")
    one_line_error(code, err, "--set: weld.height: --sweep varies it")


def test_parse_cli_sweep_reads_scalars_and_refuses_a_key_twice():
    assert parse_cli_sweep(["disc.segments=6, 8", "contact.law=kelvin,impact"]) == {
        "disc.segments": [6, 8],
        "contact.law": ["kelvin", "impact"],
    }
    with pytest.raises(ConfigError, match="given twice"):
        parse_cli_sweep(["disc.segments=6", "disc.segments=8"])


def test_a_swept_study_is_recorded_as_it_ran_and_reloads_to_the_same_cases(tmp_path):
    study = load_study(STUDIES / "paper_com_position.yaml", None, {"drive.velocity": ["2 m/s", "3 m/s"]})
    text = study.recorded_text()
    assert text.startswith("# paper_com_position.yaml with --sweep drive.velocity=2 m/s,3 m/s\n")
    again = load_study(write(tmp_path, text, "paper_com_position.yaml"))
    assert [c.name for c in again.cases] == [c.name for c in study.cases]
    assert [c.config.config_hash() for c in again.cases] == [c.config.config_hash() for c in study.cases]
    assert load_study(VELOCITY).recorded_text() == VELOCITY.read_text()  # no --sweep: the file itself


def test_resume_command_repeats_the_sweep(tmp_path):
    args = argparse.Namespace(
        study=VELOCITY,
        overrides=[],
        sweeps=["drive.velocity=2 m/s,3 m/s"],
        cases=[],
        solution=False,
        no_report=False,
        jobs=1,
        executor="local",
        scheduler=None,
        case_timeout=None,
    )
    assert "--sweep 'drive.velocity=2 m/s,3 m/s'" in resume_command(args, tmp_path)


# ----------------------------------------------------------------- per-case parameters:

SOFT_SET = """\
    name: my_soft
    description: the paper's PIG with discs of half the radial stiffness
    base: paper
    parameters:
      disc: {k_radial: {value: 25 N/mm, source: "halved, a what-if"}}
"""


@pytest.fixture
def soft_folder(tmp_path) -> Path:
    write(tmp_path, SOFT_SET, "my_soft.yaml")
    return tmp_path


def test_cases_compare_parameter_sets(soft_folder):
    path = write(
        soft_folder,
        """
        name: compare_sets
        set: {weld.height: 3 mm}
        cases:
          - {name: stock, parameters: paper}
          - {name: soft, parameters: my_soft, set: {drive.velocity: 2 m/s}}
          - {name: default}
        """,
    )
    study = load_study(path)
    stock, soft, default = study.cases
    assert stock.config.disc.k_radial == pytest.approx(50e3, rel=RTOL)  # paper.yaml, Table 1: 50 N/mm
    assert soft.config.disc.k_radial == pytest.approx(25e3, rel=RTOL)  # my_soft.yaml: 25 N/mm
    assert default.parameter_set.name == "paper" and soft.parameter_set.name == "my_soft"
    assert soft.value_sources()["disc.k_radial"] == "halved, a what-if"  # the set's own source text
    assert soft.origins["disc.k_radial"].layer == "parameter set my_soft"
    assert soft.origins["disc.k_axial"].layer == "parameter set paper"  # from the base
    assert soft.config.weld.height == pytest.approx(3e-3, rel=RTOL)  # the study's set: over each set
    assert stock.config.config_hash() != soft.config.config_hash()
    assert stock.config.config_hash() == default.config.config_hash()  # the same values
    assert study.parameter_set_names == ("paper", "my_soft")


def test_a_sweep_over_parameter_sets(soft_folder):
    path = write(soft_folder, "name: s\nsweep: {parameters: [paper, my_soft], drive.velocity: [2 m/s]}\n")
    study = load_study(path)
    assert [c.name for c in study.cases] == ["parameters-paper_velocity-2m_s", "parameters-my_soft_velocity-2m_s"]
    assert [c.config.disc.k_radial for c in study.cases] == pytest.approx([50e3, 25e3], rel=RTOL)


def test_sweep_of_parameter_sets_from_the_command_line(soft_folder):
    path = write(soft_folder, "name: one\nset: {drive.velocity: 2 m/s}\n")
    study = load_study(path, None, parse_cli_sweep(["parameters=paper,my_soft"]))
    assert [c.name for c in study.cases] == ["parameters-paper", "parameters-my_soft"]
    assert [c.config.disc.k_radial for c in study.cases] == pytest.approx([50e3, 25e3], rel=RTOL)


@pytest.mark.parametrize(
    ("text", "key", "fragment"),
    [
        ("cases: [{name: a}, {name: soft, parameters: my_sft}]\n", "cases[1].parameters", "case soft: unknown"),
        ("cases: [{name: soft, parameters: [my_soft]}]\n", "cases[0].parameters", "must name a parameter set"),
        ("sweep: {parameters: [paper, my_sft]}\n", "sweep.parameters", "case parameters-my_sft: unknown"),
        ("cases: [{name: a, parameter: paper}]\n", "cases[0].parameter", "allowed: name, parameters, set"),
    ],
)
def test_a_bad_case_parameter_set_names_the_case_and_key(soft_folder, text, key, fragment):
    path = write(soft_folder, "name: s\n" + text)
    with pytest.raises(ConfigError) as info:
        load_study(path)
    assert info.value.source == str(path) and info.value.key == key
    assert fragment in str(info.value)


def test_a_bad_value_in_a_cases_own_set_names_that_sets_file(soft_folder):
    write(soft_folder, SOFT_SET.replace("25 N/mm", "-25 N/mm"), "my_soft.yaml")
    path = write(soft_folder, "name: s\ncases: [{name: soft, parameters: my_soft}]\n")
    with pytest.raises(ConfigError) as info:
        load_study(path)
    assert info.value.source == str(soft_folder / "my_soft.yaml") and info.value.key == "disc.k_radial"
    assert "case soft (parameter set my_soft): '-25 N/mm' is out of range" in str(info.value)


def test_validate_show_lists_every_parameter_set_of_the_study(capsys, soft_folder):
    path = write(soft_folder, "name: s\ncases: [{name: stock}, {name: soft, parameters: my_soft}]\n")
    code, out, err = cli(capsys, "validate", path, "--show")
    assert code == 0, err
    assert f"parameter set my_soft: {soft_folder / 'my_soft.yaml'}" in out
    assert "parameter set paper: " in out


def rst_yaml_blocks(page: Path, section: str) -> list[str]:
    """The ``.. code-block:: yaml`` blocks of one section of a documentation page, dedented."""
    text = page.read_text(encoding="utf-8")
    body = text.split(f"\n{section}\n", 1)[1]
    body = re.split(r"\n[^\n]+\n-{3,}\n", body, maxsplit=1)[0]  # up to the next section
    blocks = re.findall(r"\.\. code-block:: yaml\n\n((?:   .*\n|\n)+)", body)
    return [textwrap.dedent(block) for block in blocks]


def test_the_documented_comparison_of_parameter_sets_validates(tmp_path):
    study_text, set_text = rst_yaml_blocks(DOCS / "user_guide" / "studies.rst", "Comparing parameter sets")
    write(tmp_path, set_text, "my_soft.yaml")
    study = load_study(write(tmp_path, study_text, "soft_discs.yaml"))
    stock, soft = study.cases
    assert (stock.name, soft.name) == ("stock", "soft")
    # paper.yaml (Table 1): k1 = 50 N/mm, k3 = 20 N*mm/deg; the page's my_soft halves both
    assert soft.config.disc.k_radial == pytest.approx(stock.config.disc.k_radial / 2, rel=RTOL)
    assert soft.config.disc.k_axial == pytest.approx(stock.config.disc.k_axial / 2, rel=RTOL)
    assert soft.config.drive.velocity == pytest.approx(2.0, rel=RTOL)
