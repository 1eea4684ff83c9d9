"""The one YAML reader (config/_yaml.py): YAML 1.2 scalars, refused duplicates, aliases, depth and size."""

from __future__ import annotations

import time

import pytest

from pig_exudyn.cli import main
from pig_exudyn.config._yaml import MAX_DEPTH, parse_yaml, read_yaml_mapping
from pig_exudyn.config.study import parse_cli_overrides
from pig_exudyn.errors import ConfigError


@pytest.mark.parametrize(
    "text, value",
    [
        ("1e5", 1e5),
        ("7.01e4", 7.01e4),
        ("010", 10),
        ("0o10", 8),
        ("0x1F", 31),
        ("-3", -3),
        ("3.", 3.0),
        ("true", True),
        ("false", False),
        ("no", "no"),
        ("on", "on"),
        ("y", "y"),
        ("1:00", "1:00"),
        ("2026-01-01", "2026-01-01"),
        ("~", None),
        ("1.5 m/s", "1.5 m/s"),
        (".inf", float("inf")),
    ],
)
def test_yaml_1_2_core_scalars(text, value):
    assert parse_yaml(f"a: {text}", "t.yaml") == {"a": value}


def test_duplicate_key_is_refused_with_its_line():
    with pytest.raises(ConfigError, match=r"t.yaml: YAML at line 3, column 1: duplicate key 'name'"):
        parse_yaml("name: a\nparameters: paper\nname: b\n", "t.yaml")


def test_alias_bomb_is_refused_at_once():
    levels = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    levels += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" for i in range(1, 9)]
    started = time.perf_counter()
    with pytest.raises(ConfigError, match=r"more than 250,000 values \(aliases expanded\)"):
        parse_yaml("description:\n  " + "\n  ".join(levels) + "\n", "bomb.yaml")
    assert time.perf_counter() - started < 1.0


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 500, 5000])
def test_deep_nesting_is_one_error_not_a_recursion(depth):
    with pytest.raises(ConfigError, match=f"nested deeper than {MAX_DEPTH} levels"):
        parse_yaml("set: {drive.velocity: " + "[" * depth + "]" * depth + "}", "deep.yaml")


def test_deep_nesting_through_set_option_is_refused():
    with pytest.raises(ConfigError, match="--set drive.velocity.*nested deeper"):
        parse_cli_overrides(["drive.velocity=" + "[" * 600 + "]" * 600])


def test_set_option_keeps_plain_text_that_is_not_yaml():
    assert parse_cli_overrides(["drive.mode=[velocity"]) == {"drive.mode": "[velocity"}


def test_a_file_that_is_not_a_mapping(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="list.yaml: a study file must be a mapping"):
        read_yaml_mapping(path, "study file", "name, ...")


def test_cli_duplicate_key_is_exit_2_one_line(tmp_path, capsys):
    study = tmp_path / "dup.yaml"
    study.write_text("name: dup\nparameters: paper\nsolver: {end_time: 0.1 s}\nsolver: {end_time: 0.2 s}\n")
    assert main(["validate", str(study)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "duplicate key 'solver'" in err and "dup.yaml" in err
