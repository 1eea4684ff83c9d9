"""Fixtures shared by the unit and integration tests."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
STUDIES_DIR = REPO_ROOT / "studies"


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The checkout's top folder (pyproject.toml, studies/, results/)."""
    return REPO_ROOT


@pytest.fixture(scope="session")
def studies_dir() -> Path:
    """The shipped study files."""
    return STUDIES_DIR


@pytest.fixture(scope="session")
def paper_set():
    """The shipped parameter set ``paper`` (raw values with units and sources)."""
    from pig_exudyn.config.parameter_sets import load_parameter_set

    return load_parameter_set("paper")


@pytest.fixture(scope="session")
def paper_config(paper_set):
    """The ``paper`` set resolved to SI (a :class:`~pig_exudyn.config.records.PigConfig`)."""
    from pig_exudyn.config.resolve import resolve_config

    return resolve_config(paper_set)
