"""The repository passes ``ruff check`` (rules and line length from pyproject.toml)."""

from __future__ import annotations

import importlib.util
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _ruff_command() -> list[str]:
    """The ruff executable on PATH, else the ``ruff`` module of this interpreter; skip when neither exists."""
    executable = shutil.which("ruff")
    if executable:
        return [executable]
    if importlib.util.find_spec("ruff") is not None:
        return [sys.executable, "-m", "ruff"]
    pytest.skip("ruff is not installed")


def test_ruff_check_passes():
    done = subprocess.run(
        [*_ruff_command(), "check", "--no-cache", "."], cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, f"ruff check found problems:\n{done.stdout}{done.stderr}"
