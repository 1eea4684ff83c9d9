"""A damaged result folder is never trusted: a resume runs the damaged case again and names the file;
the readers behind ``report`` and ``animate`` refuse it in one line naming the file (exit 2).

The folder is written with the package's own writers (a synthetic series, no solve): one ok case ``a``
committed through :meth:`StudyFolder.commit` (so its ``case.json`` holds the digests) and its
``summary.json``. Each damage kind is one of those a hostile probe of issue 21 found trusted or ending
in an internal error (ArrowInvalid, ValueError "the number of columns changed from 33 to 24",
IndexError, KeyError 'time_s', UnicodeDecodeError), or a variation of one.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from pig_exudyn.cli import main
from pig_exudyn.errors import ConfigError
from pig_exudyn.results.files import write_json_atomic
from pig_exudyn.results.integrity import file_digest, read_checked_json
from pig_exudyn.results.study_folder import CaseRecord, StudyFolder, read_case_record
from pig_exudyn.results.summary import CaseSummary, StudySummary, read_study_summary, write_study_summary
from pig_exudyn.results.timeseries import COLUMNS, TimeSeries, read_case_series, write_case_series

CASE = "a"
ROWS = 50


def synthetic_series(rows: int = ROWS) -> TimeSeries:
    """Every column of COLUMNS on a uniform 1e-4 s grid (values arbitrary but finite)."""
    time = np.arange(rows) * 1e-4
    return TimeSeries({name: time if name == "time_s" else np.sin(time * (i + 1)) for i, name in enumerate(COLUMNS)})


def make_result(root: Path, fmt: str = "parquet", *, digests: bool = True, config=None) -> Path:
    """A study folder with one finished ok case; ``digests=False`` writes the record as before digests existed.

    ``config`` (a PigConfig) is written whole as the case's config.json, as ``run`` writes it; else one value.
    """
    folder = StudyFolder(root)
    staging = folder.staging_path(CASE)
    staging.mkdir(parents=True)
    values = config.flat() if config is not None else {"drive.velocity": 1.5}
    write_json_atomic(staging / "config.json", {k: {"value": v, "source": "test"} for k, v in values.items()})
    write_case_series(synthetic_series(), staging, fmt)
    (staging / "solution.sol").write_bytes(b"#Exudyn solution file\n" + bytes(200))
    record = CaseRecord(CaseSummary(CASE), "abc", "now", {}, fmt)
    folder.commit(staging, record)
    if not digests:
        write_json_atomic(root / CASE / "case.json", record.to_dict())
    write_study_summary(root, StudySummary("s", (CaseSummary(CASE),)))
    return root


def _rewrite(path: Path, change: Callable[[bytes], bytes]) -> None:
    path.write_bytes(change(path.read_bytes()))


def _csv_lines(path: Path, change: Callable[[list[str]], list[str]]) -> None:
    path.write_text("\n".join(change(path.read_text(encoding="utf-8").splitlines())) + "\n", encoding="utf-8")


def _set_cell(row: int, col: int, text: str) -> Callable[[list[str]], list[str]]:
    def change(lines: list[str]) -> list[str]:
        cells = lines[row].split(",")
        cells[col] = text
        lines[row] = ",".join(cells)
        return lines

    return change


def _parquet(path: Path, change) -> None:
    import pyarrow.parquet as pq

    pq.write_table(change(pq.read_table(path)), path)


def _flip(data: bytes) -> bytes:
    middle = len(data) // 2
    return data[:middle] + bytes([data[middle] ^ 0xFF]) + data[middle + 1 :]


def _strings(table):
    import pyarrow as pa

    return table.set_column(1, table.column_names[1], pa.array(["x"] * table.num_rows))


PQ, CSV = "timeseries.parquet", "timeseries.csv"
# id -> (series format, digests in case.json, file damaged, damage); "digests False" is a folder of before them
SERIES_DAMAGE = {
    "parquet truncated to half": ("parquet", True, PQ, lambda p: _rewrite(p, lambda b: b[: len(b) // 2])),
    "parquet last 8 bytes cut": ("parquet", True, PQ, lambda p: _rewrite(p, lambda b: b[:-8])),
    "parquet empty": ("parquet", True, PQ, lambda p: p.write_bytes(b"")),
    "parquet one byte flipped": ("parquet", True, PQ, lambda p: _rewrite(p, _flip)),
    "parquet of another case": ("parquet", True, PQ, lambda p: synthetic_series(ROWS + 10).to_parquet(p)),
    "parquet garbage, old record": ("parquet", False, PQ, lambda p: p.write_bytes(b"PAR1" + bytes(3000))),
    "parquet no time_s, old record": ("parquet", False, PQ, lambda p: _parquet(p, lambda t: t.drop(["time_s"]))),
    "parquet one row, old record": ("parquet", False, PQ, lambda p: _parquet(p, lambda t: t.slice(0, 1))),
    "parquet no rows, old record": ("parquet", False, PQ, lambda p: _parquet(p, lambda t: t.slice(0, 0))),
    "parquet text column, old record": ("parquet", False, PQ, lambda p: _parquet(p, _strings)),
    "csv truncated mid-row": ("csv", False, CSV, lambda p: _rewrite(p, lambda b: b[: len(b) // 2])),
    "csv row of 24 values under 22 names": ("csv", False, CSV, lambda p: _csv_lines(p, _set_cell(5, 0, "1,2,3"))),
    "csv not utf-8": ("csv", False, CSV, lambda p: _rewrite(p, lambda b: b[:40] + b"\xff\xfe\x80" + b[40:])),
    "csv header only": ("csv", False, CSV, lambda p: _csv_lines(p, lambda lines: lines[:1])),
    "csv empty": ("csv", False, CSV, lambda p: p.write_text("")),
    "csv text value": ("csv", False, CSV, lambda p: _csv_lines(p, _set_cell(7, 3, "abc"))),
    "csv NaN time": ("csv", False, CSV, lambda p: _csv_lines(p, _set_cell(7, 0, "nan"))),
    "csv time going back": ("csv", False, CSV, lambda p: _csv_lines(p, _set_cell(7, 0, "-1"))),
    "csv column twice": ("csv", False, CSV, lambda p: _csv_lines(p, _set_cell(0, 1, "time_s"))),
    "csv truncated, digests": ("csv", True, CSV, lambda p: _rewrite(p, lambda b: b[: len(b) - 30])),
}


def damaged_result(tmp_path: Path, kind: str) -> Path:
    fmt, digests, name, damage = SERIES_DAMAGE[kind]
    root = make_result(tmp_path / "res", fmt, digests=digests)
    damage(root / CASE / name)
    return root


@pytest.mark.parametrize("kind", SERIES_DAMAGE)
def test_a_damaged_series_is_refused_in_one_line_naming_it(tmp_path, kind):
    root = damaged_result(tmp_path, kind)
    with pytest.raises(ConfigError) as err:
        read_case_series(root / CASE)
    message = str(err.value)
    assert message.startswith(str(root / CASE / SERIES_DAMAGE[kind][2])) and "damaged" in message
    assert "\n" not in message and err.value.exit_code == 2


@pytest.mark.parametrize("kind", SERIES_DAMAGE)
def test_a_resume_runs_a_case_with_a_damaged_series_again_and_says_so(tmp_path, kind, caplog):
    root = damaged_result(tmp_path, kind)
    with caplog.at_level(logging.WARNING, logger="pig_exudyn"):
        assert CASE not in StudyFolder(root).finished()
    assert f"case {CASE} is damaged: {SERIES_DAMAGE[kind][2]}" in caplog.text and "run again" in caplog.text


def test_an_intact_folder_is_finished_and_reads_as_written(tmp_path):
    for fmt in ("parquet", "csv"):
        for digests in (True, False):
            root = make_result(tmp_path / f"{fmt}{digests}", fmt, digests=digests)
            assert list(StudyFolder(root).finished()) == [CASE]
            series = read_case_series(root / CASE)
            np.testing.assert_allclose(series.time, synthetic_series().time, rtol=1e-12)
    record = read_case_record(tmp_path / "parquetTrue" / CASE)
    assert sorted(record.files) == ["config.json", "solution.sol", "timeseries.parquet"]
    assert record.files["solution.sol"] == file_digest(tmp_path / "parquetTrue" / CASE / "solution.sol")


# ---------------------------------------------------------------- the other files


def _case_json(root: Path, change: Callable[[dict], object]) -> None:
    path = root / CASE / "case.json"
    path.write_text(json.dumps(change(json.loads(path.read_text()))))


OTHER_DAMAGE = {
    "case.json truncated": ("case.json", lambda p: _rewrite(p, lambda b: b[: len(b) // 2])),
    "case.json a list": ("case.json", lambda p: p.write_text("[1, 2]")),
    "case.json not utf-8": ("case.json", lambda p: p.write_bytes(b"\xff\xfe{}")),
    "case.json files not a mapping": ("case.json", lambda p: _case_json(p.parent.parent, lambda r: {**r, "files": 3})),
    "case.json digest not hex": (
        "case.json",
        lambda p: _case_json(p.parent.parent, lambda r: {**r, "files": {PQ: {"size": 1, "sha256": "zz"}}}),
    ),
    "case.json peak a string": (
        "case.json",
        lambda p: _case_json(p.parent.parent, lambda r: {**r, "summary": {"name": CASE, "peak_x_m": "big"}}),
    ),
    "case.json a digit changed": (
        "case.json",
        lambda p: _rewrite(p, lambda b: b.replace(b'"size": 1', b'"size": 2', 1)),
    ),
    "config.json truncated": ("config.json", lambda p: _rewrite(p, lambda b: b[:10])),
    "config.json other value": ("config.json", lambda p: _rewrite(p, lambda b: b.replace(b"1.5", b"2.5"))),
    "config.json missing": ("config.json", lambda p: p.unlink()),
    "solution.sol truncated": ("solution.sol", lambda p: _rewrite(p, lambda b: b[:50])),
    "solution.sol same size, other bytes": ("solution.sol", lambda p: _rewrite(p, _flip)),
    "series missing": (PQ, lambda p: p.unlink()),
}


@pytest.mark.parametrize("kind", OTHER_DAMAGE)
def test_a_resume_runs_a_case_with_any_damaged_file_again_and_names_it(tmp_path, kind, caplog):
    name, damage = OTHER_DAMAGE[kind]
    root = make_result(tmp_path / "res")
    damage(root / CASE / name)
    with caplog.at_level(logging.WARNING, logger="pig_exudyn"):
        assert StudyFolder(root).finished() == {}
    assert f"case {CASE} is damaged: " in caplog.text and name in caplog.text


@pytest.mark.parametrize("kind", [k for k in OTHER_DAMAGE if k.startswith("config.json")])
def test_a_damaged_config_json_is_refused_by_its_reader_naming_it(tmp_path, kind):
    name, damage = OTHER_DAMAGE[kind]
    root = make_result(tmp_path / "res")
    damage(root / CASE / name)
    with pytest.raises(ConfigError, match=str(root / CASE / name)):
        read_checked_json(root / CASE / name)


SUMMARY_DAMAGE = {
    "truncated": lambda p: _rewrite(p, lambda b: b[: len(b) // 2]),
    "empty": lambda p: p.write_text(""),
    "not utf-8": lambda p: p.write_bytes(b"\xff" * 20),
    "a list": lambda p: p.write_text("[]"),
    "cases not a list": lambda p: p.write_text('{"study": "s", "cases": 3}'),
    "a peak a string": lambda p: p.write_text('{"study": "s", "cases": [{"name": "a", "peak_x_m": "big"}]}'),
    "a case name a path": lambda p: p.write_text('{"study": "s", "cases": [{"name": "../x"}]}'),
}


@pytest.mark.parametrize("kind", SUMMARY_DAMAGE)
def test_a_damaged_summary_is_one_line_naming_it(tmp_path, kind):
    root = make_result(tmp_path / "res")
    SUMMARY_DAMAGE[kind](root / "summary.json")
    with pytest.raises(ConfigError) as err:
        read_study_summary(root)
    assert str(err.value).startswith(str(root / "summary.json")) and "\n" not in str(err.value)


def test_a_record_without_digests_is_trusted_as_far_as_its_series_reads(tmp_path):
    """The rule of folders written before digests (the committed results/ among them)."""
    root = make_result(tmp_path / "res", digests=False)
    (root / CASE / "solution.sol").write_bytes(b"other")  # no digest to hold it against
    assert list(StudyFolder(root).finished()) == [CASE]
    (root / CASE / "timeseries.parquet").unlink()
    assert StudyFolder(root).finished() == {}  # an ok case promises its series


# ---------------------------------------------------------------- the commands


def error_lines(capsys) -> list[str]:
    return [line for line in capsys.readouterr().err.splitlines() if line.strip()]


@pytest.mark.parametrize("kind", ["parquet truncated to half", "parquet one byte flipped", "csv truncated mid-row"])
def test_report_on_a_damaged_series_is_exit_2_naming_the_file(tmp_path, kind, capsys):
    root = damaged_result(tmp_path, kind)
    assert main(["report", str(root)]) == 2
    err = error_lines(capsys)
    assert len(err) == 1 and str(root / CASE / SERIES_DAMAGE[kind][2]) in err[0] and "internal" not in err[0]


@pytest.mark.parametrize("kind", ["config.json truncated", "config.json other value", "solution.sol truncated"])
def test_animate_on_a_damaged_file_is_exit_2_naming_it(tmp_path, kind, capsys, paper_config):
    name, damage = OTHER_DAMAGE[kind]
    root = make_result(tmp_path / "res", config=paper_config)
    damage(root / CASE / name)
    assert main(["animate", str(root / CASE), "--frame", "0.001", "--renderer", "matplotlib"]) == 2
    err = error_lines(capsys)
    assert len(err) == 1 and str(root / CASE / name) in err[0] and "damaged" in err[0]
