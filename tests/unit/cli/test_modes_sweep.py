"""``--sweep KEY=V1,V2`` on ``pig-exudyn modes`` and ``pig-exudyn animate-modes``, as ``run`` and ``validate`` have it.

No linearisation: the modes workflow's ``compute_modes`` is replaced by one that stops each case
before it (a failed case, as a real failure is recorded), and ``animate_modes`` by one that only
keeps the study it is given. Reference values: studies/paper_velocity.yaml (sweep: drive.velocity
1.5, 2.5, 3.5 m/s; set: weld.height 2 mm).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import pig_exudyn.workflows.mode_animation as mode_animation
import pig_exudyn.workflows.modes as modes_workflow
from pig_exudyn.cli import build_parser, main
from pig_exudyn.errors import ConfigError

STUDIES = Path(__file__).resolve().parents[3] / "studies"
VELOCITY = STUDIES / "paper_velocity.yaml"
SWEEP = "drive.velocity=2 m/s,3 m/s"
RTOL = 1e-12


@pytest.fixture
def no_linearising(monkeypatch):
    """``compute_modes`` stops every case before linearising; returns the (name, velocity [m/s]) it was given."""
    seen = []

    def stop(config, name, sliding=True):
        seen.append((name, config.drive.velocity))
        raise ConfigError("stopped before linearising (test)")

    monkeypatch.setattr(modes_workflow, "compute_modes", stop)
    return seen


@pytest.mark.parametrize("command", ["modes", "animate-modes"])
def test_the_parser_takes_sweep_and_set_help_points_to_it(command):
    parser = build_parser()
    args = parser.parse_args([command, str(VELOCITY), "--sweep", SWEEP, "--sweep", "weld.height=1 mm,3 mm"])
    assert args.sweeps == [SWEEP, "weld.height=1 mm,3 mm"] and args.overrides == []
    sub = next(a for a in parser._actions if a.dest == "command").choices[command]
    text = " ".join(sub.format_help().split())
    assert "--sweep KEY=V1,V2" in text and "not one the study varies: see --sweep" in text


def test_modes_runs_the_swept_cases_and_keeps_the_study_as_it_ran(capsys, tmp_path, no_linearising):
    out = tmp_path / "m"
    code = main(["modes", str(VELOCITY), "--sweep", SWEEP, "--no-sliding", "--out", str(out)])
    assert code == 1  # every case "failed": stopped before linearising
    assert [name for name, _ in no_linearising] == ["velocity-2m_s", "velocity-3m_s"]
    assert [v for _, v in no_linearising] == pytest.approx([2.0, 3.0], rel=RTOL)
    record = json.loads((out / "modes.json").read_text())
    assert [c["name"] for c in record["cases"]] == ["velocity-2m_s", "velocity-3m_s"]
    kept = (out / "study.yaml").read_text()
    assert kept.startswith("# paper_velocity.yaml with --sweep drive.velocity=2 m/s,3 m/s\n")
    assert "velocity-2m_s" in capsys.readouterr().err


def test_animate_modes_gets_the_swept_study(capsys, tmp_path, monkeypatch):
    given = []
    monkeypatch.setattr(mode_animation, "animate_modes", lambda study, out, **kwargs: given.append(study) or [])
    code = main(["animate-modes", str(VELOCITY), "--sweep", SWEEP, "--out", str(tmp_path / "a")])
    assert code == 0, capsys.readouterr().err
    (study,) = given
    assert [c.name for c in study.cases] == ["velocity-2m_s", "velocity-3m_s"]
    assert [c.config.drive.velocity for c in study.cases] == pytest.approx([2.0, 3.0], rel=RTOL)
    assert [c.config.weld.height for c in study.cases] == pytest.approx([2e-3, 2e-3], rel=RTOL)


@pytest.mark.parametrize("command", [["modes", "--no-sliding"], ["animate-modes"]], ids=lambda c: c[0])
def test_set_of_a_key_the_sweep_option_varies_is_refused_naming_sweep(capsys, tmp_path, command, no_linearising):
    argv = [command[0], str(VELOCITY), *command[1:], "--sweep", "weld.height=1 mm,3 mm", "--set", "weld.height=2 mm"]
    code = main([*argv, "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 1, err
    assert "--set: weld.height: --sweep varies it" in err[0] and "--sweep weld.height=V1,V2" in err[0]
    assert not (tmp_path / "out").exists() and no_linearising == []
