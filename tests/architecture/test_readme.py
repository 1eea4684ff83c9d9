"""The README is the first screen a newcomer needs: small, with the two set-up commands CI runs.

Also the files around it: the licence pyproject states and the citation file's version.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

import pig_exudyn

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
MAX_README_BYTES = 8 * 1024


def _bash_blocks(text: str) -> list[str]:
    return [block.strip() for block in re.findall(r"```bash\n(.*?)```", text, flags=re.S)]


def _readme_commands() -> tuple[str, str]:
    """The install-and-run command and the install-and-test command (the README's first two blocks)."""
    blocks = _bash_blocks(README.read_text())
    assert len(blocks) >= 2, "the README shows the two set-up commands as bash blocks"
    return blocks[0], blocks[1]


def test_readme_fits_the_first_screen_budget():
    assert README.stat().st_size <= MAX_README_BYTES


def test_readme_has_the_two_set_up_commands():
    run, test = _readme_commands()
    assert run.startswith("python -m pip install -e . && pig-exudyn run studies/paper_velocity.yaml")
    assert "--out " in run and "--out results/" not in run  # never into the committed results
    assert test.startswith("python -m pip install -q -e ") and "python -m pytest" in test


def test_ci_runs_exactly_the_readme_test_command():
    _, test = _readme_commands()
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert test in ci, f"{test!r} is not a line of .ci/run"
    after = ci[ci.index(test) + 1 :]
    for check in ("ruff format --check .", "ruff check .", "sphinx-build -W -b html docs docs/_build/html"):
        assert check in after, f".ci/run runs {check!r} after the tests"


def test_readme_links_point_at_files_in_the_repository():
    links = re.findall(r"\]\(([^)#]+)\)", README.read_text())
    missing = [link for link in links if "://" not in link and not (ROOT / link).exists()]
    assert links and not missing, missing


def test_licence_is_mit_as_pyproject_states():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License") and "pig_exudyn developers" in text
    assert 'license = {text = "MIT"}' in (ROOT / "pyproject.toml").read_text()


def test_citation_carries_the_package_version_and_the_paper():
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert citation["version"] == pig_exudyn.__version__
    assert citation["license"] == "MIT"
    (paper,) = citation["references"]
    assert paper["title"].startswith("Dynamic characteristics of the pipeline inspection gauge")


def test_getting_started_page_shows_the_readme_commands():
    page = (ROOT / "docs" / "getting_started.rst").read_text()
    for command in _readme_commands():
        assert command in page, command
