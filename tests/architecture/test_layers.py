"""The layer rules of the package (pyproject's import-linter contracts), and what they buy a user.

``config``, ``results``, ``analysis`` and ``report`` import no Exudyn, so ``pig-exudyn report`` works
on a machine that has result folders and no solver; ``model`` and ``simulate`` never import the
report, pictures, workflows or CLI layers.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]

#: a meta-path finder that makes ``exudyn`` unimportable in a child interpreter
BLOCK_EXUDYN = textwrap.dedent("""
    import sys

    class _NoExudyn:
        def find_spec(self, name, path=None, target=None):
            if name == "exudyn" or name.startswith("exudyn."):
                raise ModuleNotFoundError("No module named 'exudyn' (blocked by the test)")
            return None

    sys.meta_path.insert(0, _NoExudyn())
""")

EXUDYN_FREE_LAYERS = ("config", "results", "analysis", "report")


def _run_without_exudyn(code: str, cwd=REPO_ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", BLOCK_EXUDYN + textwrap.dedent(code)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_import_contracts_hold():
    linter = shutil.which("lint-imports")
    if linter is None:
        pytest.fail("import-linter is a test dependency (pip install -e '.[test]')")
    done = subprocess.run(
        [linter, "--config", str(REPO_ROOT / "pyproject.toml")],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "BROKEN" not in done.stdout


@pytest.mark.parametrize("layer", EXUDYN_FREE_LAYERS)
def test_layer_imports_without_exudyn(layer):
    done = _run_without_exudyn(f"""
        import importlib, pkgutil
        import pig_exudyn.{layer} as package
        for module in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
            importlib.import_module(module.name)
        assert "exudyn" not in sys.modules
    """)
    assert done.returncode == 0, done.stderr[-3000:]


def test_the_blocker_really_blocks_exudyn():
    done = _run_without_exudyn("import pig_exudyn.simulate.run")
    assert done.returncode != 0 and "blocked by the test" in done.stderr


@pytest.fixture(scope="module")
def short_result(tmp_path_factory):
    """A real result folder: the paper study shortened to 10 ms (solved with Exudyn here)."""
    from pig_exudyn.cli import main

    out = tmp_path_factory.mktemp("layers") / "paper_velocity"
    code = main(
        [
            "run",
            str(REPO_ROOT / "studies" / "paper_velocity.yaml"),
            "--out",
            str(out),
            "--set",
            "solver.end_time=0.01 s",
            "--no-progress",
        ]
    )
    assert code == 0
    return out


def test_report_rebuilds_without_exudyn(short_result):
    for name in ("report.md", "report.html"):
        (short_result / name).unlink(missing_ok=True)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    done = subprocess.run(
        [
            sys.executable,
            "-c",
            BLOCK_EXUDYN
            + textwrap.dedent(f"""
        from pig_exudyn.cli import main
        code = main(["report", {str(short_result)!r}])
        assert "exudyn" not in sys.modules
        sys.exit(code)
    """),
        ],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert (short_result / "report.md").stat().st_size > 0
    assert (short_result / "report.html").stat().st_size > 0
    summary = json.loads((short_result / "summary.json").read_text())
    assert all(case["name"] in (short_result / "report.md").read_text() for case in summary["cases"])
