"""A case's series on disk: Parquet (float32 where stated, units in the schema), the older CSV beside it, none."""

from __future__ import annotations

import json

import numpy as np
import pyarrow.parquet as pq
import pytest

from pig_exudyn.results.layout import TIMESERIES_CSV, TIMESERIES_FILE
from pig_exudyn.results.study_folder import CaseRecord, StudyFolder, read_case_record
from pig_exudyn.results.summary import CaseSummary
from pig_exudyn.results.timeseries import (
    COLUMNS,
    FLOAT64_COLUMNS,
    PARQUET_FORMAT,
    TimeSeries,
    case_series_file,
    read_case_series,
    tip_column,
    write_case_series,
)


def series(rows: int = 4001) -> TimeSeries:
    t = np.arange(rows) * 1.25e-5
    rng = np.random.default_rng(3)
    columns = {name: rng.normal(size=rows) * 10.0 for name in COLUMNS}
    columns["time_s"] = t
    columns["axial_position_m"] = 0.3 + 1.5 * t  # ~1e-5 m per step on ~0.3 m
    columns[tip_column("front", 0)] = rng.normal(size=rows)
    return TimeSeries(columns)


def test_parquet_keeps_float64_columns_exactly_and_rounds_the_others_to_float32(tmp_path):
    original = series()
    original.to_parquet(tmp_path / TIMESERIES_FILE)
    back = TimeSeries.read(tmp_path / TIMESERIES_FILE)
    assert list(back.columns) == original.file_columns
    for name in original.file_columns:
        if name in FLOAT64_COLUMNS:
            assert np.array_equal(back[name], original[name]), name
        else:
            rel = np.abs(back[name] - original[name]) / np.abs(original[name])
            assert 0 < rel.max() <= 2.0**-24, name  # rounded, and by float32's half ulp at most
    assert np.allclose(np.diff(back.time), 1.25e-5, rtol=1e-9, atol=0)  # still a uniform grid


def test_parquet_schema_carries_units_and_format(tmp_path):
    series().to_parquet(tmp_path / TIMESERIES_FILE)
    schema = pq.read_schema(tmp_path / TIMESERIES_FILE)
    assert schema.metadata[b"format"] == PARQUET_FORMAT.encode()
    assert schema.field("axial_velocity_m_s").metadata[b"unit"] == b"m/s"
    assert schema.field(tip_column("front", 0)).metadata[b"unit"] == b"N"
    assert str(schema.field("time_s").type) == "double" and str(schema.field("drive_force_n").type) == "float"


def test_parquet_is_far_smaller_than_csv(tmp_path):
    data = series(20001)
    data.to_parquet(tmp_path / TIMESERIES_FILE)
    data.to_csv(tmp_path / TIMESERIES_CSV)
    assert (tmp_path / TIMESERIES_FILE).stat().st_size < 0.5 * (tmp_path / TIMESERIES_CSV).stat().st_size


def test_a_case_folder_is_read_as_parquet_first_then_as_an_older_csv(tmp_path):
    assert case_series_file(tmp_path) is None and read_case_series(tmp_path) is None
    old = series(50)
    old.to_csv(tmp_path / TIMESERIES_CSV)
    assert case_series_file(tmp_path).name == TIMESERIES_CSV
    assert np.allclose(read_case_series(tmp_path)["drive_force_n"], old["drive_force_n"], rtol=1e-8)
    new = TimeSeries({**old.columns, "drive_force_n": old["drive_force_n"] + 1.0})
    new.to_parquet(tmp_path / TIMESERIES_FILE)
    assert case_series_file(tmp_path).name == TIMESERIES_FILE
    assert np.allclose(read_case_series(tmp_path)["drive_force_n"], new["drive_force_n"], rtol=1e-6)


@pytest.mark.parametrize(("fmt", "written"), [("parquet", TIMESERIES_FILE), ("csv", TIMESERIES_CSV), ("none", None)])
def test_write_case_series_writes_the_chosen_format_only(tmp_path, fmt, written):
    path = write_case_series(series(20), tmp_path, fmt)
    assert sorted(p.name for p in tmp_path.iterdir()) == ([written] if written else [])
    assert (path.name if path else None) == written


def test_write_case_series_refuses_an_unknown_format(tmp_path):
    with pytest.raises(ValueError, match="hdf5"):
        write_case_series(series(20), tmp_path, "hdf5")


def _commit(folder: StudyFolder, name: str, files: dict[str, str], timeseries: str | None) -> None:
    staging = folder.staging_path(name)
    staging.mkdir(parents=True)
    for file, text in files.items():
        (staging / file).write_text(text)
    folder.commit(staging, CaseRecord(CaseSummary(name, "ok", None), "abc", "now", {}, timeseries))


def test_a_case_run_without_series_is_finished_and_one_that_lost_it_is_not(tmp_path):
    folder = StudyFolder(tmp_path)
    _commit(folder, "none_asked", {"config.json": "{}"}, "none")
    _commit(folder, "parquet_lost", {"config.json": "{}"}, "parquet")
    _commit(folder, "parquet_kept", {"config.json": "{}", TIMESERIES_FILE: "x"}, "parquet")
    _commit(folder, "older_csv", {"config.json": "{}", TIMESERIES_CSV: "x"}, None)  # a record before the key
    assert sorted(folder.finished()) == ["none_asked", "older_csv", "parquet_kept"]
    assert json.loads((tmp_path / "none_asked" / "case.json").read_text())["timeseries"] == "none"
    assert "timeseries" not in json.loads((tmp_path / "older_csv" / "case.json").read_text())
    assert read_case_record(tmp_path / "parquet_lost", finished=False).timeseries == "parquet"


def test_a_rerun_in_parquet_removes_the_older_csv(tmp_path):
    folder = StudyFolder(tmp_path)
    _commit(folder, "a", {"config.json": "{}", TIMESERIES_CSV: "old"}, "csv")
    _commit(folder, "a", {"config.json": "{}", TIMESERIES_FILE: "new"}, "parquet")
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == ["case.json", "config.json", TIMESERIES_FILE]
