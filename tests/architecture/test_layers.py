"""The layer rules of the package (pyproject's import-linter contracts), and what they buy a user.

``config``, ``results``, ``analysis`` and ``report`` import no Exudyn, so ``pig-exudyn report`` works
on a machine that has result folders and no solver; ``model`` and ``simulate`` never import the
report, pictures, workflows or CLI layers; the CLI calls ``workflows`` only.
"""

from __future__ import annotations

import ast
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

EXUDYN_FREE_LAYERS = ("config", "flow", "results", "analysis", "report")
#: every subpackage of pig_exudyn; each must be named in the contracts
LAYERS = ("cli", "workflows", "report", "viz", "analysis", "results", "simulate", "model", "flow", "config", "geometry")
#: what the CLI must not import itself (it reaches these through workflows)
PAST_WORKFLOWS = ("report", "analysis", "viz", "simulate", "model")


def _run_without_exudyn(code: str, cwd=REPO_ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", BLOCK_EXUDYN + textwrap.dedent(code)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


def _lint_imports(root: Path) -> subprocess.CompletedProcess:
    """import-linter on the package under ``root`` with the contracts of ``root/pyproject.toml``."""
    linter = shutil.which("lint-imports")
    if linter is None:
        pytest.fail("import-linter is a test dependency (pip install -e '.[test]')")
    return subprocess.run(
        [linter, "--config", str(root / "pyproject.toml"), "--no-cache"],
        cwd=root,
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "PYTHONPATH": str(root)},
    )


def test_import_contracts_hold():
    done = _lint_imports(REPO_ROOT)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "BROKEN" not in done.stdout


def test_every_layer_is_in_a_contract():
    import tomllib

    contracts = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]
    named = set()
    for contract in contracts:
        for key in ("layers", "source_modules", "forbidden_modules"):
            for entry in contract.get(key, []):
                named.update(part.strip(" ()") for part in entry.split("|"))
    packages = {p.name for p in (REPO_ROOT / "pig_exudyn").iterdir() if (p / "__init__.py").is_file()}
    assert packages <= set(LAYERS), sorted(packages - set(LAYERS))
    missing = [layer for layer in LAYERS if f"pig_exudyn.{layer}" not in named]
    assert not missing, missing


def _imported_modules(path: Path) -> set[str]:
    """Every module an ``import`` / ``from ... import`` statement of ``path`` names (any depth)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_the_cli_imports_workflows_and_no_layer_past_them():
    for path in sorted((REPO_ROOT / "pig_exudyn" / "cli").glob("*.py")):
        past = sorted(
            name
            for name in _imported_modules(path)
            if any(name == f"pig_exudyn.{layer}" or name.startswith(f"pig_exudyn.{layer}.") for layer in PAST_WORKFLOWS)
        )
        assert not past, f"{path.name} imports {past}; call a function of pig_exudyn.workflows instead"


@pytest.mark.parametrize("layer", ["report", "analysis", "viz"])
def test_a_cli_import_past_workflows_breaks_a_contract(tmp_path, layer):
    """The contracts themselves catch a CLI that reaches past workflows (in a copy of the package)."""
    shutil.copytree(REPO_ROOT / "pig_exudyn", tmp_path / "pig_exudyn", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copyfile(REPO_ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    cli = tmp_path / "pig_exudyn" / "cli" / "checks.py"
    cli.write_text(cli.read_text() + f"\n\ndef _reach():\n    import pig_exudyn.{layer}  # noqa\n")
    done = _lint_imports(tmp_path)
    assert done.returncode != 0, done.stdout[-2000:]
    assert "the CLI calls workflows only BROKEN" in done.stdout, done.stdout[-2000:]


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


@pytest.mark.slow  # a study run and a report rebuild (~110 s): the default run keeps the import contracts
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
