"""Study files (`pig_exudyn.config.study`): sweeps, explicit cases, --set overrides and bad input (no simulation)."""

from __future__ import annotations

import itertools
import textwrap
from pathlib import Path

import pytest

from pig_exudyn.config.study import load_study, parse_cli_overrides
from pig_exudyn.errors import ConfigError

RTOL = 1e-12
STUDIES = Path(__file__).resolve().parents[3] / "studies"


def write(tmp_path: Path, text: str, name: str = "study.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def config_error(path, cli=None) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        load_study(path, cli)
    return info.value


# ----------------------------------------------------------------- sweeps and cases


def test_sweep_is_the_cartesian_product(tmp_path):
    velocities = ["1.5 m/s", "2.5 m/s", "3.5 m/s"]
    heights = ["1 mm", "2 mm"]
    path = write(
        tmp_path,
        f"""
        name: grid
        sweep: {{drive.velocity: [{", ".join(velocities)}], weld.height: [{", ".join(heights)}]}}
    """,
    )
    study = load_study(path)
    assert len(study.cases) == len(velocities) * len(heights)
    assert len({case.name for case in study.cases}) == len(study.cases)
    pairs = {(case.config.drive.velocity, case.config.weld.height) for case in study.cases}
    expected = set(itertools.product([1.5, 2.5, 3.5], [1e-3, 2e-3]))  # the listed values in SI
    assert pairs == expected
    for case in study.cases:
        assert set(case.overrides) == {"drive.velocity", "weld.height"}


def test_sweep_case_names_are_folder_safe_labels(tmp_path):
    path = write(
        tmp_path,
        """
        name: v
        sweep: {drive.velocity: [1.5 m/s, 2.5 m/s]}
    """,
    )
    assert [c.name for c in load_study(path).cases] == ["velocity-1.5m_s", "velocity-2.5m_s"]


def test_no_sweep_no_cases_is_one_base_case(tmp_path):
    study = load_study(write(tmp_path, "name: single\n"))
    assert [c.name for c in study.cases] == ["base"]
    assert study.parameter_set.name == "paper"  # the default parameter set
    assert study.cases[0].config.body.mass == pytest.approx(3.14, rel=RTOL, abs=0.0)  # Table 1


def test_explicit_cases_and_layer_order(tmp_path):
    path = write(
        tmp_path,
        """
        name: explicit
        description: three cases
        parameters: paper
        set: {body.mass: 4 kg, drive.velocity: 2 m/s, weld.height: 2 mm}
        solver: {type: trapezoidal, step: 1e-4 s}
        cases:
          - {name: plain}
          - {name: heavy, set: {body.mass: 5 kg}}
          - {name: fast, set: {drive.velocity: 3 m/s}}
        compare: [body.mass]
    """,
    )
    study = load_study(path, {"weld.height": "3 mm"})
    by_name = {c.name: c.config for c in study.cases}
    assert list(by_name) == ["plain", "heavy", "fast"]
    assert by_name["plain"].body.mass == pytest.approx(4.0, rel=RTOL, abs=0.0)  # study set
    assert by_name["heavy"].body.mass == pytest.approx(5.0, rel=RTOL, abs=0.0)  # case beats set
    assert by_name["fast"].drive.velocity == pytest.approx(3.0, rel=RTOL, abs=0.0)  # case beats set
    for config in by_name.values():
        assert config.weld.height == pytest.approx(3e-3, rel=RTOL, abs=0.0)  # --set beats set
        assert config.solver.type == "trapezoidal"  # solver -> solver.*
        assert config.solver.step == pytest.approx(1e-4, rel=RTOL, abs=0.0)
    assert study.description == "three cases"
    assert study.compare == ("body.mass",)
    assert study.common["solver.type"] == "trapezoidal"
    assert study.common["weld.height"] == "3 mm"
    assert study.source == str(path)


def test_shipped_velocity_study():
    study = load_study(STUDIES / "paper_velocity.yaml")
    # Sec. 5.1: 1.5, 2.5, 3.5 m/s
    assert [c.config.drive.velocity for c in study.cases] == pytest.approx([1.5, 2.5, 3.5], rel=RTOL, abs=0.0)
    assert len({c.name for c in study.cases}) == 3


def test_shipped_com_position_study():
    study = load_study(STUDIES / "paper_com_position.yaml")
    # studies/paper_com_position.yaml: +-40 mm, an assumption stated in the file
    assert [c.config.body.com_offset for c in study.cases] == pytest.approx([0.04, 0.0, -0.04], rel=RTOL, abs=0.0)
    assert [c.name for c in study.cases] == ["com_front", "com_middle", "com_rear"]


# ----------------------------------------------------------------- --set


def test_parse_cli_overrides_reads_yaml_scalars():
    overrides = parse_cli_overrides(
        [
            "drive.velocity=2 m/s",
            "disc.segments=6",
            " solver.type = trapezoidal",
            "solver.step=1e-5 s",
            "contact.mu_static=0.2",
            "weld.position=a=b",
        ]
    )
    assert overrides == {
        "drive.velocity": "2 m/s",
        "disc.segments": 6,
        "solver.type": "trapezoidal",
        "solver.step": "1e-5 s",
        "contact.mu_static": 0.2,
        "weld.position": "a=b",
    }


def test_parse_cli_overrides_later_wins():
    assert parse_cli_overrides(["body.mass=1 kg", "body.mass=2 kg"]) == {"body.mass": "2 kg"}


@pytest.mark.parametrize("item", ["body.mass", "=3 kg", " =3 kg", ""])
def test_parse_cli_overrides_rejects_malformed(item):
    with pytest.raises(ConfigError) as info:
        parse_cli_overrides([item])
    assert info.value.source == "--set"
    assert repr(item) in str(info.value)


def test_cli_overrides_reach_every_case_and_are_validated(tmp_path):
    path = write(
        tmp_path,
        """
        name: v
        sweep: {drive.velocity: [1.5 m/s, 2.5 m/s]}
    """,
    )
    study = load_study(path, parse_cli_overrides(["solver.end_time=0.1 s"]))
    assert all(c.config.solver.end_time == pytest.approx(0.1, rel=RTOL, abs=0.0) for c in study.cases)
    error = config_error(path, parse_cli_overrides(["solver.end_time=-1 s"]))
    assert error.source == "--set" and error.key == "solver.end_time"
    error = config_error(path, parse_cli_overrides(["solver.end_tme=1 s"]))
    assert error.source == "--set" and "did you mean solver.end_time" in str(error)


# ----------------------------------------------------------------- bad input

BAD = [
    # (id, study text, key the error names, fragment)
    ("unknown top-level key", "name: x\nsweeps: {drive.velocity: [1 m/s]}\n", "sweeps", "unknown study key"),
    ("int top-level keys", "name: x\n1: 2\nfoo: 3\n", "1", "unknown study key"),
    (
        "sweep and cases",
        "name: x\nsweep: {drive.velocity: [1 m/s]}\ncases: [{name: a}]\n",
        "sweep",
        "either sweep or cases",
    ),
    ("unknown key in set", "name: x\nset: {bdy.mass: 3 kg}\n", "bdy.mass", "did you mean body.mass"),
    ("unknown key in solver", "name: x\nsolver: {typ: trapezoidal}\n", "solver.typ", "did you mean solver.type"),
    ("int key in set", "name: x\nset: {1: 2}\n", "1", "unknown key"),
    ("int key in sweep", "name: x\nsweep: {1: [1, 2]}\n", "1", "unknown key"),
    ("unknown parameter set", "name: x\nparameters: papr\n", "parameters", "'papr'"),
    ("parameter set not a string", "name: x\nparameters: [paper]\n", "parameters", "must name a parameter set"),
    ("missing name", "parameters: paper\n", "name", "non-empty string"),
    ("name not a folder", "name: a/b\n", "name", "not a valid folder name"),
    ("name is ..", "name: ..\n", "name", "not a valid folder name"),
    ("set not a mapping", "name: x\nset: [body.mass]\n", "set", "must be a mapping"),
    ("sweep value not a list", "name: x\nsweep: {drive.velocity: 1 m/s}\n", "sweep.drive.velocity", "non-empty list"),
    ("sweep value empty list", "name: x\nsweep: {drive.velocity: []}\n", "sweep.drive.velocity", "non-empty list"),
    ("sweep with equal labels", "name: x\nsweep: {body.com_offset: [1 mm, 1mm]}\n", "sweep", "same case name"),
    ("cases not a list", "name: x\ncases: {name: a}\n", "cases", "non-empty list"),
    ("case without name", "name: x\ncases: [{set: {body.mass: 3 kg}}]\n", "cases[0]", "needs a name"),
    ("unknown case key", "name: x\ncases: [{name: a, sett: {}}]\n", "cases[0].sett", "unknown case key"),
    ("duplicate case names", "name: x\ncases: [{name: a}, {name: a}]\n", "cases[1].name", "unique folder name"),
    ("case name is ..", "name: x\ncases: [{name: ..}]\n", "cases[0].name", "unique folder name"),
    (
        "bad value in a case",
        "name: x\ncases: [{name: a, set: {body.mass: -1 kg}}]\n",
        "body.mass",
        "'-1 kg' is out of range",
    ),
    ("bad unit", "name: x\nset: {disc.k_radial: 50 N/mmm}\n", "disc.k_radial", "unknown unit"),
    ("wrong dimension", "name: x\nset: {disc.k_radial: 50 N*s/mm}\n", "disc.k_radial", "wrong dimension"),
    ("nan", "name: x\nset: {contact.mu_static: .nan}\n", "contact.mu_static", "not a finite number"),
    ("decimal comma", "name: x\nset: {weld.height: '1,5 mm'}\n", "weld.height", "not a number"),
    ("compare not a list", "name: x\ncompare: solver.type\n", "compare", "must be a list"),
    ("compare unknown key", "name: x\ncompare: [solver.typ]\n", "solver.typ", "unknown key in compare"),
    ("compare entry a mapping", "name: x\ncompare: [{a: 1}]\n", "{'a': 1}", "unknown key in compare"),
]


@pytest.mark.parametrize(("text", "key", "fragment"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_study_raises_config_error_naming_file_and_key(tmp_path, text, key, fragment):
    path = write(tmp_path, text)
    error = config_error(path)
    message = str(error)
    assert error.source == str(path)
    assert str(error.key) == key
    assert message.startswith(f"{path}: {key}: ")
    assert fragment in message
    assert "\n" not in message


def test_missing_file(tmp_path):
    path = tmp_path / "nowhere.yaml"
    error = config_error(path)
    assert error.source == str(path)
    assert "not found" in str(error)


def test_directory_is_not_a_study(tmp_path):
    error = config_error(tmp_path)
    assert "not found" in str(error)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("name: x\nset: {body.mass: 3 kg\n", "YAML syntax error at line 3"),  # unclosed flow mapping
        ("name: x\n  bad: indent\n", "YAML syntax error at line 2, column 6"),
        ('name: "abc\n', "YAML syntax error"),  # unclosed quote
        ("name: x\nset: {a: \x01}\n", "YAML syntax error"),  # control character
    ],
)
def test_yaml_syntax_error_names_file_and_line(tmp_path, text, fragment):
    path = write(tmp_path, text)
    error = config_error(path)
    assert str(error).startswith(f"{path}: ")
    assert fragment in str(error)
    assert "\n" not in str(error)


@pytest.mark.parametrize("text", ["", "- a\n- b\n", "just a string\n"])
def test_study_must_be_a_mapping(tmp_path, text):
    error = config_error(write(tmp_path, text))
    assert "must be a mapping" in str(error)


def test_binary_file_is_a_config_error(tmp_path):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"\xff\xfe\x00garbage")  # not UTF-8
    error = config_error(path)
    assert error.source == str(path)
    assert "cannot read" in str(error)


# ----------------------------------------------------------------- a user's parameter set, value origins


def test_a_users_parameter_set_beside_the_study(tmp_path, monkeypatch):
    project, elsewhere = tmp_path / "project", tmp_path / "elsewhere"
    project.mkdir()
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)  # neither ./parameters nor the environment variable holds it
    monkeypatch.delenv("PIG_EXUDYN_PARAMETERS", raising=False)
    write(
        project,
        """
        name: my_tool
        description: the paper's PIG with our tool's discs
        base: paper
        parameters:
          disc: {rod_mass: {value: 4 g, source: weighed}, rod_length: {value: 22 mm, source: drawing 17-3}}
    """,
        name="my_tool.yaml",
    )
    path = write(
        project,
        """
        name: tool_study
        parameters: my_tool
        set: {weld.height: 1 mm}
        solver: {step: 1e-4 s}
        sweep: {drive.velocity: [1.5 m/s, 2.5 m/s]}
    """,
    )
    study = load_study(path, {"body.mass": "3.5 kg"})
    assert study.parameter_set.name == "my_tool" and study.parameter_set.path == project / "my_tool.yaml"
    case = study.cases[0]
    assert case.config.disc.rod_mass == pytest.approx(0.004) and case.config.disc.rod_length == pytest.approx(0.022)
    origins = case.origins
    assert set(origins) == set(case.config.flat())
    assert (origins["disc.rod_mass"].given, origins["disc.rod_mass"].layer, origins["disc.rod_mass"].source) == (
        "4 g",
        "parameter set my_tool",
        "weighed",
    )
    assert origins["weld.length"].layer == "parameter set paper" and origins["weld.length"].source  # Table 1 text
    assert (origins["weld.height"].given, origins["weld.height"].layer) == ("1 mm", f"{path}: set")
    assert origins["solver.step"].layer == f"{path}: solver"
    assert (origins["drive.velocity"].given, origins["drive.velocity"].layer) == ("1.5 m/s", f"{path}: sweep")
    assert (origins["body.mass"].given, origins["body.mass"].layer) == ("3.5 kg", "--set")


def test_an_unknown_set_named_by_a_study_lists_the_study_folder(tmp_path):
    path = write(tmp_path, "name: x\nparameters: my_tool\n")
    error = config_error(path)
    assert error.source == str(path) and error.key == "parameters"
    assert "unknown parameter set 'my_tool'" in str(error) and str(tmp_path) in str(error).split("searched: ")[1]
    assert "\n" not in str(error)
