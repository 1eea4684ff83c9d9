"""The package's curated API and its single version source."""

from __future__ import annotations

import importlib.metadata
import subprocess
import sys

import pytest

import pig_exudyn


def test_version_has_one_source():
    assert importlib.metadata.version("pig_exudyn") == pig_exudyn.__version__


@pytest.mark.parametrize("name", sorted(pig_exudyn._API))
def test_api_names_resolve_to_functions(name):
    assert callable(getattr(pig_exudyn, name))


def test_unknown_api_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'simulate_everything'"):
        pig_exudyn.simulate_everything  # noqa: B018


def test_importing_the_package_loads_no_exudyn():
    done = subprocess.run(
        [sys.executable, "-c", "import sys, pig_exudyn; assert 'exudyn' not in sys.modules"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
