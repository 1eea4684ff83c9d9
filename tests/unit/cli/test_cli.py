"""The command line in-process (`pig_exudyn.cli.main`): exit codes and one-line errors (no simulation)."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest

from pig_exudyn.cli import main
from pig_exudyn.errors import ConfigError

STUDIES = Path(__file__).resolve().parents[3] / "studies"
SHIPPED = sorted(STUDIES.glob("*.yaml"))


def cli(capsys, argv: list[str]) -> tuple[int, str, list[str]]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err.splitlines()


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad_study.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def assert_one_line_error(code: int, err: list[str], *fragments: str) -> str:
    assert code == 2
    assert len(err) == 1, err
    line = err[0]
    assert line.startswith("pig-exudyn: error: ")
    assert "Traceback" not in line
    for fragment in fragments:
        assert fragment in line, (fragment, line)
    return line


# ----------------------------------------------------------------- validate


def test_shipped_studies_are_the_ones_expected():
    assert {p.name for p in SHIPPED} >= {"paper_velocity.yaml", "paper_com_position.yaml"}


@pytest.mark.parametrize("study", ["paper_velocity.yaml", "paper_com_position.yaml"])
def test_validate_shipped_study(capsys, study):
    code, out, err = cli(capsys, ["validate", STUDIES / study])
    assert code == 0
    assert err == []
    assert "valid, 3 case(s)" in out


def test_validate_with_set(capsys):
    code, out, err = cli(
        capsys,
        ["validate", STUDIES / "paper_velocity.yaml", "--set", "solver.end_time=0.5 s", "--set", "disc.segments=6"],
    )
    assert (code, err) == (0, [])
    assert "valid" in out


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_validate_accepts_every_shipped_yaml(capsys, path):
    code, out, err = cli(capsys, ["validate", path])
    assert (code, err) == (0, [])
    assert out.startswith(f"{path}: valid")


def test_validate_recognises_the_calibration_file(capsys):
    code, out, err = cli(capsys, ["validate", STUDIES / "calibrate_table2.yaml"])
    assert (code, err) == (0, [])
    assert "valid calibration 'paper_table2'" in out
    assert "contact.stiffness, disc.rod_mass, disc.front_position" in out and "6 target(s)" in out


def test_validate_checks_a_calibration_file_as_one(capsys, tmp_path):
    path = write(
        tmp_path,
        """\
        name: bad_fit
        parameters: paper
        fit: {disc.rod_mass: {start: 5 g, min: 1 g, max: 9 g, step: 1 g}}
        targets: [{name: t, frequency: 40 Hz, modes: [heave]}]
        """,
    )
    code, out, err = cli(capsys, ["validate", path])
    assert_one_line_error(code, err, str(path), "fit.disc.rod_mass", "needs start, min, max")
    code, out, err = cli(capsys, ["validate", STUDIES / "calibrate_table2.yaml", "--set", "body.mass=3 kg"])
    assert_one_line_error(code, err, "--set", "calibration file")


def test_validate_show_prints_every_si_value_with_unit_and_source(capsys):
    from pig_exudyn.config.specs import PARAMETER_SPECS

    study = STUDIES / "paper_velocity.yaml"
    code, out, err = cli(capsys, ["validate", study, "--show", "--set", "solver.end_time=0.5 s"])
    assert (code, err) == (0, [])
    lines = out.splitlines()
    assert any(line.startswith("parameter set paper: ") and line.endswith("paper.yaml") for line in lines)
    titles = [i for i, line in enumerate(lines) if line.startswith("case ")]
    assert [lines[i] for i in titles] == ["case velocity-1.5m_s", "case velocity-2.5m_s", "case velocity-3.5m_s"]
    first = lines[titles[0] + 2 : titles[1]]  # after the title and the column header
    rows = {line.split()[0]: line for line in first}
    assert list(rows) == list(PARAMETER_SPECS)  # one line per key, in the keys' order
    assert rows["body.mass"].split()[:4] == ["body.mass", "3.14", "kg", "3.14"]
    assert "parameter set paper: Table 1" in rows["body.mass"]
    assert rows["disc.k_radial"].split()[:5] == ["disc.k_radial", "50000", "N/m", "50", "N/mm"]  # a unit string, in SI
    assert rows["drive.velocity"].split()[:3] == ["drive.velocity", "1.5", "m/s"]
    assert rows["drive.velocity"].endswith(f"{study}: sweep")
    assert rows["solver.end_time"].split()[1] == "0.5" and rows["solver.end_time"].endswith("--set")
    assert rows["weld.height"].endswith(f"{study}: set")


def test_validate_show_on_a_calibration_file_prints_its_start_point(capsys):
    path = STUDIES / "calibrate_table2.yaml"
    code, out, err = cli(capsys, ["validate", path, "--show"])
    assert (code, err) == (0, [])
    rows = {line.split()[0]: line for line in out.splitlines() if line.startswith("  ")}
    assert rows["contact.stiffness"].split()[:3] == ["contact.stiffness", "100000", "N/m"]
    assert rows["contact.stiffness"].endswith(f"{path}: fit (start value)")
    assert rows["disc.rear_position"].split()[1] == "-0.08"  # linked to the fitted front position
    assert rows["body.com_offset"].endswith(f"{path}: set")


# ----------------------------------------------------------------- bad input: one line, exit 2

BAD_FILES = [
    # (id, study text, fragments the error line must contain besides the file name: key and value)
    ("unknown key", "name: x\nset: {bdy.mass: 3 kg}\n", ["bdy.mass", "body.mass"]),
    ("unknown top-level key", "name: x\nsweeps: {drive.velocity: [1 m/s]}\n", ["sweeps", "unknown study key"]),
    ("unknown parameter set", "name: x\nparameters: papr\n", ["parameters", "'papr'", "paper"]),
    ("unknown unit", "name: x\nset: {body.mass: 3 klg}\n", ["body.mass", "'3 klg'", "unknown unit"]),
    ("wrong dimension", "name: x\nset: {body.mass: 3 m}\n", ["body.mass", "'3 m'", "wrong dimension"]),
    ("not a number", "name: x\nset: {body.mass: heavy}\n", ["body.mass", "'heavy'", "not a number"]),
    ("missing unit", "name: x\nset: {body.mass: 3}\n", ["body.mass", "3", "no unit"]),
    ("nan", "name: x\nset: {contact.mu_static: .nan}\n", ["contact.mu_static", "nan", "not a finite"]),
    ("negative mass", "name: x\nset: {body.mass: -1 kg}\n", ["body.mass", "'-1 kg'", "out of range"]),
    ("zero segments", "name: x\nset: {disc.segments: 0}\n", ["disc.segments", "0 is out of range"]),
    ("negative step", "name: x\nsolver: {step: -1e-5 s}\n", ["solver.step", "'-1e-5 s'", "out of range"]),
    ("weld above radius", "name: x\nset: {weld.height: 80 mm}\n", ["weld.height", "0.08 m", "pipe radius"]),
    ("unknown solver", "name: x\nsolver: {type: rk4}\n", ["solver.type", "'rk4'", "generalized_alpha"]),
    ("unknown drive mode", "name: x\nset: {drive.mode: turbo}\n", ["drive.mode", "'turbo'", "velocity"]),
    ("sweep and cases", "name: x\nsweep: {drive.velocity: [1 m/s]}\ncases: [{name: a}]\n", ["sweep", "cases"]),
    ("bad case value", "name: x\ncases: [{name: a, set: {drive.velocity: 0 m/s}}]\n", ["drive.velocity", "'0 m/s'"]),
    (
        "contact stiffness not in N/m^e",
        "name: x\nset: {contact.law: impact, contact.exponent: 2.2, contact.stiffness: 1e5 N/m}\n",
        ["contact.stiffness", "'1e5 N/m'", "wrong dimension", "N/m^2.2"],
    ),
    ("yaml syntax", "name: x\nset: {body.mass: 3 kg\n", ["YAML syntax error at line 3"]),
    ("yaml control character", "name: x\nset: {a: \x01}\n", ["YAML syntax error", "#x0001"]),
]


@pytest.mark.parametrize("command", ["validate", "run"])
@pytest.mark.parametrize(("text", "fragments"), [b[1:] for b in BAD_FILES], ids=[b[0] for b in BAD_FILES])
def test_bad_study_file_one_line_exit_2(capsys, tmp_path, command, text, fragments):
    path = write(tmp_path, text)
    extra = ["--out", tmp_path / "out", "--no-progress"] if command == "run" else []
    code, out, err = cli(capsys, [command, path, *extra])
    assert_one_line_error(code, err, str(path), *fragments)
    assert out == ""
    assert not (tmp_path / "out").exists()  # validation fails before any result folder is made


def test_missing_file_one_line(capsys, tmp_path):
    path = tmp_path / "nowhere.yaml"
    code, _, err = cli(capsys, ["validate", path])
    assert_one_line_error(code, err, str(path), "not found")


def test_binary_file_one_line(capsys, tmp_path):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"\xff\xfe\x00garbage")
    code, _, err = cli(capsys, ["validate", path])
    assert_one_line_error(code, err, str(path), "cannot read")


@pytest.mark.parametrize(
    ("item", "fragments"),
    [
        ("body.mass=-2 kg", ["--set", "body.mass", "'-2 kg'", "out of range"]),
        ("bdy.mass=2 kg", ["--set", "bdy.mass", "body.mass"]),
        ("solver.type=rk4", ["--set", "solver.type", "'rk4'"]),
        ("body.mass", ["--set", "'body.mass'", "KEY=VALUE"]),
    ],
)
def test_bad_set_one_line(capsys, item, fragments):
    code, _, err = cli(capsys, ["validate", STUDIES / "paper_velocity.yaml", "--set", item])
    assert_one_line_error(code, err, *fragments)


def test_jobs_below_one_one_line(capsys, tmp_path):
    code, _, err = cli(capsys, ["run", STUDIES / "paper_velocity.yaml", "--out", tmp_path / "out", "--jobs", "0"])
    assert_one_line_error(code, err, "--jobs", "0 is out of range")
    assert not (tmp_path / "out").exists()


def test_debug_shows_the_exception(tmp_path):
    with pytest.raises(ConfigError):
        main(["--debug", "validate", str(tmp_path / "nowhere.yaml")])


def test_usage_errors_exit_2(capsys):
    assert main(["validate"]) == 2  # argparse: the study argument is missing
    missing = capsys.readouterr().err.strip().splitlines()
    assert main(["frobnicate"]) == 2  # argparse: unknown subcommand
    unknown = capsys.readouterr().err.strip().splitlines()
    # one line each, like every other error, pointing at the help that has the usage
    assert len(missing) == 1 and "required: study" in missing[0] and "pig-exudyn validate --help" in missing[0]
    assert len(unknown) == 1 and "invalid choice: 'frobnicate'" in unknown[0] and "--help" in unknown[0]


# ----------------------------------------------------------------- run into an existing folder


def test_run_leaves_an_existing_result_folder_untouched(capsys, tmp_path):
    folder = tmp_path / "results" / "paper_velocity"
    folder.mkdir(parents=True)
    kept = folder / "summary.json"
    kept.write_bytes(b'{"study": "an earlier run"}\n')
    os.utime(kept, ns=(1_000_000_000_000_000_000, 1_000_000_000_000_000_000))  # a fixed, recognisable mtime
    before = (kept.read_bytes(), kept.stat().st_mtime_ns, folder.stat().st_mtime_ns)
    listing = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))

    code, out, err = cli(capsys, ["run", STUDIES / "paper_velocity.yaml", "--out", folder, "--no-progress"])

    assert_one_line_error(code, err, "--force", str(folder), "exists")
    assert out == ""
    assert (kept.read_bytes(), kept.stat().st_mtime_ns, folder.stat().st_mtime_ns) == before
    assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == listing  # no staging folder left
