"""The typed study summary (summary.json): one reader, one writer, the format kept; the provenance header."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from pig_exudyn.errors import ConfigError
from pig_exudyn.results.layout import SUMMARY_FILE
from pig_exudyn.results.provenance import Provenance, config_hash, package_versions
from pig_exudyn.results.records import SolverStatistics
from pig_exudyn.results.summary import (
    EVENT_PEAKS_IN,
    LEGACY_METRIC_KEYS,
    CaseMetrics,
    CaseSummary,
    StudySummary,
    read_study_summary,
    write_study_summary,
)

REPO_ROOT = Path(__file__).resolve().parents[3]
COMMITTED = sorted(REPO_ROOT.glob(f"results/*/{SUMMARY_FILE}"))
#: the committed summaries that hold their cases' event peaks inline (a summary too large for that
#: names the case.json files, which a checkout of the committed results does not hold)
INLINE = [p for p in COMMITTED if EVENT_PEAKS_IN not in json.loads(p.read_text())]


def ok_case(name: str = "v1.5") -> CaseSummary:
    metrics = CaseMetrics(
        {"peak_axial_acc_com_g": 9.09, "peak_pitch_acc_com_deg_s2": 7.7e4},
        front_disc_bead_peak_force_time_s=0.25,
        rear_disc_bead_peak_force_time_s=None,
        predicted_front_weld_window_s=(0.246, 0.254),
        energy_balance_residual=1.7e-4,
        steady_drive_force_n=None,
        steady_normal_force_front_disc_n=143.0,
    )
    return CaseSummary(
        name,
        parameters={"drive.velocity": 1.5, "body.com_offset": 0.0},
        solver={"type": "generalized_alpha", "step": 5e-5},
        statistics=SolverStatistics(12.5, 20000, 41000, 30, 2),
        metrics=metrics,
    )


def study_summary() -> StudySummary:
    failed = CaseSummary(
        "stiff",
        "failed",
        "dynamic solve failed: Newton",
        parameters={"drive.velocity": 3.5},
        solver={"step": 0.02},
        extra={"traceback": "Traceback ...\n"},
    )
    died = CaseSummary("died", "failed", "worker process failed: BrokenProcessPool: gone")
    header = Provenance({"pig_exudyn": "0.2.0", "exudyn": "1.13.6"}, "0123456789abcdef", "2026-01-01T00:00:00+00:00")
    return StudySummary(
        "round_trip",
        (ok_case(), failed, died),
        "a study",
        "paper",
        header.versions,
        header.config_hash,
        ("solver.step",),
        header.created,
        33.3,
        extra={"note": "kept"},
    )


def test_write_then_read_gives_the_same_summary(tmp_path):
    summary = study_summary()
    path = write_study_summary(tmp_path, summary)
    assert path == tmp_path / SUMMARY_FILE
    assert read_study_summary(tmp_path) == summary


def test_the_file_keeps_the_summary_format(tmp_path):
    write_study_summary(tmp_path, study_summary())
    data = json.loads((tmp_path / SUMMARY_FILE).read_text())
    assert list(data) == [
        "study",
        "description",
        "parameter_set",
        "versions",
        "config_hash",
        "compare",
        "created",
        "wall_time_s",
        "cases",
        "note",
    ]
    ok, failed, died = data["cases"]
    assert list(ok)[:10] == [
        "name",
        "parameters",
        "solver",
        "status",
        "error",
        "wall_time_s",
        "steps",
        "newton_iterations",
        "jacobian_updates",
        "rejected_steps",
    ]
    assert ok["peak_axial_acc_com_g"] == 9.09 and ok["predicted_front_weld_window_s"] == [0.246, 0.254]
    assert ok["steady_drive_force_n"] is None and ok["error"] is None
    assert list(failed) == ["name", "parameters", "solver", "status", "error", "traceback"]
    assert list(died) == ["name", "status", "error"]


@pytest.mark.parametrize("path", INLINE, ids=[p.parent.name for p in INLINE])
def test_committed_summaries_round_trip_byte_for_byte(path, tmp_path):
    summary = read_study_summary(path.parent)
    expected = path.read_text()
    for old, new in LEGACY_METRIC_KEYS.items():  # a summary written before the rename comes back under the new names
        expected = expected.replace(f'"{old}":', f'"{new}":')
    assert write_study_summary(tmp_path, summary).read_text() == expected
    assert all(c.ok and c.statistics and c.metrics for c in summary.cases)


def test_most_committed_summaries_hold_their_event_peaks_inline():
    assert len(INLINE) >= len(COMMITTED) - 1 and len(INLINE) >= 10


def test_typed_access():
    case = ok_case()
    assert case.peak("peak_axial_acc_com_g") == 9.09 and case.peak("peak_vertical_acc_com_g") is None
    assert case.metrics.weld_time_s("front") == 0.25 and case.metrics.predicted_window_s("rear") is None
    assert case.metrics["energy_balance_residual"] == 1.7e-4 and case.value("steps") == 20000
    assert case.parameter("drive.velocity") == 1.5 and case.parameter("weld.height") is None
    assert CaseSummary("died", "failed").peak("peak_axial_acc_com_g") is None
    assert [c.name for c in study_summary().failed] == ["stiff", "died"]


@pytest.mark.parametrize(
    "text, words",
    [
        ('{"study": "x", "cases": [', "not readable as JSON"),
        ("[1, 2]", "must hold a mapping"),
        ('{"cases": []}', "study"),
        ('{"study": "x", "cases": {"a": 1}}', "cases"),
        ('{"study": "x", "cases": [{"status": "ok"}]}', "needs a name"),
        ('{"study": "x", "cases": [{"name": "a", "peak_axial_acc_com_g": "high"}]}', "cases[0].a.peak_axial_acc_com_g"),
        ('{"study": "x", "cases": [{"name": "a", "predicted_front_weld_window_s": [1]}]}', "[start, end]"),
        ('{"study": "x", "cases": [{"name": "a", "steps": 10}]}', "missing wall_time_s"),
        ('{"study": "x", "cases": [{"name": "a", "parameters": [1]}]}', "must be a mapping"),
    ],
)
def test_a_damaged_summary_is_one_clear_config_error(tmp_path, text, words):
    (tmp_path / SUMMARY_FILE).write_text(text)
    with pytest.raises(ConfigError) as info:
        read_study_summary(tmp_path)
    message = str(info.value)
    assert "\n" not in message and SUMMARY_FILE in message and words in message
    assert str(tmp_path / SUMMARY_FILE) in message


def test_a_missing_summary_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="no summary.json: not a result folder"):
        read_study_summary(tmp_path)


def test_report_of_a_damaged_summary_exits_2(tmp_path, capsys):
    from pig_exudyn.cli import main

    (tmp_path / SUMMARY_FILE).write_text("{")
    assert main(["report", str(tmp_path)]) == 2
    assert "damaged summary.json" in capsys.readouterr().err


# ---------------------------------------------------------------- provenance


def test_provenance_header():
    versions = package_versions()
    assert list(versions) == ["pig_exudyn", "exudyn", "python", "numpy"]
    from pig_exudyn import __version__

    assert versions["pig_exudyn"] == __version__
    header = Provenance.now("abc").record()
    assert list(header) == ["versions", "config_hash", "created"] and header["created"].endswith("+00:00")
    assert list(Provenance.now().record()) == ["versions", "created"]
    assert config_hash({"a": {"x": 1.0}}) == config_hash({"a": {"x": 1.0}}) != config_hash({"a": {"x": 2.0}})
    assert len(config_hash({})) == 16


def test_provenance_and_report_do_not_import_exudyn():
    code = textwrap.dedent("""
        import sys
        import pig_exudyn.results.provenance as provenance
        import pig_exudyn.report.study_report
        versions = provenance.package_versions()
        assert versions["exudyn"], versions
        assert "exudyn" not in sys.modules, "exudyn was imported"
        print(versions["exudyn"])
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip()
