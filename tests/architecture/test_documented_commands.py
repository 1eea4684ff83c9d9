"""The commands the README and the documentation show with --set, --sweep or --case do what they say.

Each such ``pig-exudyn run|validate studies/...`` line is validated in-process (a ``run`` as the
``validate`` of the same study, overrides and cases: no simulation). A line followed by a comment
``# pig-exudyn: error: ...`` shows a refusal: it must exit 2 with that line's text. Every other
line must be valid, and each of its cases' names must tell the truth about its settings
(``tests/name_truth.py``): the getting-started page once showed ``--set drive.velocity="2 m/s"``
over the velocity sweep, three 2 m/s cases named 1.5, 2.5 and 3.5 m/s.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from name_truth import name_lies

from pig_exudyn.cli import main
from pig_exudyn.config.study import load_study, parse_cli_overrides
from pig_exudyn.config.study_cases import parse_cli_sweep

ROOT = Path(__file__).resolve().parents[2]
PAGES = [
    ROOT / "README.md",
    *sorted((ROOT / "docs").glob("*.rst")),
    *sorted((ROOT / "docs" / "user_guide").glob("*.rst")),
]
OPTIONS = ("--set", "--sweep", "--case")  #: the options of a command that choose what its cases are
COMMAND = re.compile(r"^\s*(pig-exudyn (?:run|validate) studies/\S+\.yaml.*)$")


def documented_commands() -> list[tuple[str, str, str | None]]:
    """(page:line, command, the error the next comment line shows or None) of every checked line."""
    found = []
    for page in PAGES:
        lines = page.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines):
            match = COMMAND.match(line)
            if match is None or not any(f" {o} " in f" {line} " or f" {o}=" in line for o in OPTIONS):
                continue
            following = lines[i + 1].strip() if i + 1 < len(lines) else ""
            error = following.removeprefix("# ") if following.startswith("# pig-exudyn: error:") else None
            found.append((f"{page.relative_to(ROOT)}:{i + 1}", match[1], error))
    return found


COMMANDS = documented_commands()


def as_validate(command: str) -> tuple[str, dict[str, list[str]]]:
    """The study and the --set, --sweep and --case items of a documented command (its comment dropped)."""
    words = shlex.split(command, comments=True)
    study, items = words[2], {o: [] for o in OPTIONS}
    for option, value in zip(words[3:], words[4:]):
        if option in items:
            items[option].append(value)
    return study, items


def test_the_documents_show_the_command_line_choices():
    where = {c.split(":")[0] for c, _, _ in COMMANDS}
    assert "docs/getting_started.rst" in where  # the first steps: a study run at another speed
    assert any(error for _, _, error in COMMANDS)  # and the refusal of --set over a swept key


@pytest.mark.parametrize(("where", "command", "error"), COMMANDS, ids=[c[0] for c in COMMANDS])
def test_a_documented_command_does_what_it_says(capsys, monkeypatch, where, command, error):
    monkeypatch.chdir(ROOT)
    study, items = as_validate(command)
    argv = ["validate", study, *(w for o, values in items.items() for v in values for w in (o, v))]
    code = main(argv)
    err = capsys.readouterr().err
    if error is not None:
        assert code == 2 and err.startswith(error), (where, err)
        return
    assert code == 0, (where, err)
    loaded = load_study(
        study, parse_cli_overrides(items["--set"]), parse_cli_sweep(items["--sweep"]), cases=items["--case"]
    )
    assert name_lies(loaded) == {}, where
