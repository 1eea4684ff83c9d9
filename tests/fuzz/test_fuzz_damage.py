"""Property-based damage of a result folder: whatever happens to a file, nothing damaged is trusted.

A folder of one finished case is written once with the package's own writers (a synthetic series, no
solve), in the Parquet format with digests and in the CSV format with a record of before digests.
Each example copies it and damages one file - cut at any length, a byte flipped, bytes inserted,
replaced by noise, emptied, removed (:data:`OPERATIONS`) - then checks:

* the readers (the case's series, ``summary.json``, ``config.json``) return or raise
  :class:`~pig_exudyn.errors.ConfigError` (one line, naming the file): never another exception;
* with digests, a case whose file changed is no finished case (a resume runs it again);
* without digests, a case whose series no longer reads is no finished case.

Fixed seed; :data:`EXAMPLES` examples per folder kind, a few seconds in all.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from pig_exudyn.errors import ConfigError
from pig_exudyn.results.files import write_json_atomic
from pig_exudyn.results.integrity import read_checked_json
from pig_exudyn.results.study_folder import CaseRecord, StudyFolder
from pig_exudyn.results.summary import CaseSummary, StudySummary, read_study_summary, write_study_summary
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries, read_case_series, write_case_series

EXAMPLES = 50
SEED = 20261221
CASE = "a"
FILES = ("timeseries", "case.json", "config.json", "summary.json", "solution.sol")


def _cut(data: bytes, at: float, _: bytes) -> bytes:
    return data[: int(len(data) * at)]


def _flip(data: bytes, at: float, _: bytes) -> bytes:
    i = min(int(len(data) * at), len(data) - 1)
    return data[:i] + bytes([data[i] ^ 0x5A]) + data[i + 1 :] if data else data


def _insert(data: bytes, at: float, noise: bytes) -> bytes:
    i = int(len(data) * at)
    return data[:i] + noise + data[i:]


OPERATIONS = {
    "cut": _cut,
    "flip": _flip,
    "insert": _insert,
    "noise": lambda data, at, noise: noise,
    "empty": lambda data, at, noise: b"",
}


def write_folder(root: Path, fmt: str, digests: bool) -> Path:
    """One finished ok case ``a`` and its summary; ``digests=False``: its record as written before digests."""
    time = np.arange(40) * 1e-4
    series = TimeSeries({n: time if n == "time_s" else np.cos(time * (i + 2)) for i, n in enumerate(COLUMNS)})
    folder = StudyFolder(root)
    staging = folder.staging_path(CASE)
    staging.mkdir(parents=True)
    write_json_atomic(staging / "config.json", {"drive.velocity": {"value": 1.5, "source": "fuzz"}})
    write_case_series(series, staging, fmt)
    (staging / "solution.sol").write_bytes(bytes(range(256)))
    record = CaseRecord(CaseSummary(CASE), "abc", "now", {}, fmt)
    folder.commit(staging, record)
    if not digests:
        write_json_atomic(root / CASE / "case.json", record.to_dict())
    write_study_summary(root, StudySummary("s", (CaseSummary(CASE),)))
    return root


@pytest.fixture(scope="module")
def originals(tmp_path_factory) -> dict[str, Path]:
    base = tmp_path_factory.mktemp("damage")
    return {
        "parquet": write_folder(base / "parquet", "parquet", True),
        "csv": write_folder(base / "csv", "csv", False),
    }


def _path(root: Path, which: str) -> Path:
    if which == "summary.json":
        return root / which
    if which == "timeseries":
        return next((root / CASE).glob("timeseries.*"))
    return root / CASE / which


def _read_all(root: Path) -> None:
    """Every reader behind report and animate; each may refuse (ConfigError), none may raise anything else."""
    for read in (
        lambda: read_study_summary(root),
        lambda: read_case_series(root / CASE),
        lambda: read_checked_json(root / CASE / "config.json"),
    ):
        try:
            read()
        except ConfigError as exc:
            message = str(exc)
            assert "\n" not in message and message.startswith(str(root)), message


damages = st.tuples(
    st.sampled_from(FILES),
    st.sampled_from([*OPERATIONS, "remove"]),
    st.floats(0.0, 1.0),
    st.binary(min_size=1, max_size=64),
)


def _check(kind: str, damage, originals, tmp_path_factory) -> None:
    which, operation, at, noise = damage
    root = tmp_path_factory.mktemp("case")
    shutil.rmtree(root)
    shutil.copytree(originals[kind], root)
    path = _path(root, which)
    before = path.read_bytes()
    if operation == "remove":
        path.unlink()
    else:
        path.write_bytes(OPERATIONS[operation](before, at, noise))
    changed = not path.exists() or path.read_bytes() != before
    _read_all(root)
    finished = CASE in StudyFolder(root).finished(quiet=True)
    if kind == "parquet" and changed and which != "summary.json":
        assert not finished, (which, operation)  # the digests catch every change
    if kind == "csv" and finished:
        read_case_series(root / CASE)  # an older record is trusted only while its series reads


@seed(SEED)
@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damage=damages)
def test_a_damaged_folder_with_digests_is_never_trusted(damage, originals, tmp_path_factory):
    _check("parquet", damage, originals, tmp_path_factory)


@seed(SEED)
@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damage=damages)
def test_a_damaged_folder_of_before_digests_is_trusted_only_as_far_as_it_reads(damage, originals, tmp_path_factory):
    _check("csv", damage, originals, tmp_path_factory)
