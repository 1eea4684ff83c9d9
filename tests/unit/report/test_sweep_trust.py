"""The sweep report's first screen sums up the cases' trust lines; its case table gives each case's verdict.

A synthetic 12-case sweep (weld.height 1, 2, 3 mm x drive.velocity 0.5, 1, 1.5, 2.5 m/s), each entry
with the ``trust`` record a run writes (:func:`pig_exudyn.analysis.trust.case_trust`). The coverage
of pig_exudyn/reference/convergence_coverage.yaml holds drive.velocity 1.5-3.5 m/s and weld.height
2 mm only, so the two 2 mm cases at 1.5 and 2.5 m/s are inside and ten outside; their nearest covered
values (2 mm, 1.5 m/s) and relative distances are the coverage's. Energies and drive shares are made
up (a 1 % drift, the largest, in case h3_v2.5). No Exudyn, no figures.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import pig_exudyn.report.sweep_report as sweep_report
from pig_exudyn.report.sweep_trust import outside_lines, trust_summary
from pig_exudyn.results.study_folder import CaseRecord
from pig_exudyn.results.summary import CaseMetrics, CaseSummary, StudySummary, write_study_summary
from pig_exudyn.results.trust import CaseTrust

HEIGHTS = (1e-3, 2e-3, 3e-3)  # [m]
SPEEDS = (0.5, 1.0, 1.5, 2.5)  # [m/s]
COVERED_HEIGHT, COVERED_SPEEDS = 2e-3, (1.5, 3.5)  # [m], [m/s] the coverage's bounds


def name_of(height: float, speed: float) -> str:
    return f"h{height * 1e3:g}_v{speed:g}"


def trust_of(height: float, speed: float) -> dict:
    """The trust record a run writes for the case (coverage by hand from the bounds above)."""
    nearest, distance = {}, {}
    if speed < COVERED_SPEEDS[0]:
        nearest["drive.velocity"], distance["drive.velocity"] = 1.5, (1.5 - speed) / 1.5
    if height != COVERED_HEIGHT:
        nearest["weld.height"], distance["weld.height"] = COVERED_HEIGHT, abs(height - COVERED_HEIGHT) / COVERED_HEIGHT
    worst = (height, speed) == (3e-3, 2.5)
    drift, dip = (5e-3, 0.5) if worst else (1e-3 * speed, 0.9)  # [J]
    return CaseTrust(
        converged=not nearest,
        coverage_nearest=nearest,
        coverage_distance_rel=distance,
        passage_window_s=(0.27, 0.44),
        weld_event_energy_j=dip,
        energy_drift_j=drift,
        energy_residual_of_weld_event=drift / dip,
        drive_mode="paper",
        drive_share_of_peak={"peak_axial_acc_com_g": 0.85 if worst else 0.9},
    ).to_dict()


def sweep_folder(tmp_path: Path, with_trust: bool = True) -> Path:
    folder = tmp_path / "grid"
    folder.mkdir()
    (folder / "study.yaml").write_text(
        "name: grid\nparameters: paper\nsweep: {weld.height: [1 mm, 2 mm, 3 mm], "
        "drive.velocity: [0.5 m/s, 1 m/s, 1.5 m/s, 2.5 m/s]}\n"
    )
    entries = []
    for h in HEIGHTS:
        for v in SPEEDS:
            extra = {"trust": trust_of(h, v)} if with_trust else {}
            entry = CaseSummary(name_of(h, v), metrics=CaseMetrics({"peak_axial_acc_com_g": 1e3 * h * v}), extra=extra)
            case = folder / entry.name
            case.mkdir()
            config = {"weld.height": h, "drive.velocity": v, "drive.mode": "paper"}
            (case / "config.json").write_text(json.dumps({k: {"value": x, "source": "t"} for k, x in config.items()}))
            (case / "case.json").write_text(json.dumps(CaseRecord(entry, f"hash-{entry.name}", "now", {}).to_dict()))
            entries.append(entry)
    write_study_summary(folder, StudySummary("grid", tuple(entries), parameter_set="paper"))
    return folder


@pytest.fixture
def no_figures(monkeypatch):
    monkeypatch.setattr(sweep_report, "_figures", lambda *args, **kwargs: [])


def first_screen(markdown: str) -> str:
    start = markdown.index("## Findings")
    return markdown[start : markdown.index("\n## ", start + 1)]


def test_the_first_screen_counts_the_cases_outside_and_names_what_takes_them_out(tmp_path, no_figures):
    written = sweep_report.write_sweep_report(sweep_folder(tmp_path))
    trust = written["context"]["trust"]
    assert trust["coverage"] == "10 of 12 cases outside the convergence coverage, 2 inside"
    assert trust["outside"] == [  # most cases first; the fourth setting and value only counted
        "weld.height 1 mm (nearest covered 2 mm): 4 cases",
        "weld.height 3 mm (nearest covered 2 mm): 4 cases",
        "drive.velocity 0.5 m/s (nearest covered 1.5 m/s): 3 cases",
        "… and 1 more value outside, in 3 cases",
    ]
    assert trust["energy"] == "5 mJ of a 0.5 J kinetic-energy dip (1 %), case h3_v2.5"
    assert trust["drive"] == "paper (12 cases; its push 85-90 % of the raw axial peak)"
    first = first_screen(Path(written["markdown"]).read_text())
    assert "### How far to trust the cases" in first
    assert "- 10 of 12 cases outside the convergence coverage, 2 inside\n" in first
    assert "  - drive.velocity 0.5 m/s (nearest covered 1.5 m/s): 3 cases" in first
    assert first.index("How far to trust the cases") < first.index("Range of every metric")
    page = Path(written["html"]).read_text()
    findings = page[page.index('<section class="findings"') : page.index("</section>")]
    assert "How far to trust the cases" in findings and "case h3_v2.5" in findings


def test_the_case_table_gives_each_cases_verdict(tmp_path, no_figures):
    cases = sweep_report.write_sweep_report(sweep_folder(tmp_path))["context"]["cases_table"]
    assert cases.columns[:3] == ["case", "status", "converged"]
    verdicts = {row[0]: row[2] for row in cases.rows}
    assert verdicts["h2_v1.5"] == verdicts["h2_v2.5"] == "yes (inside the coverage)"
    assert verdicts["h2_v0.5"] == "no: drive.velocity: nearest 1.5 m/s, 66.7 % away"
    assert verdicts["h3_v1"].startswith("no: drive.velocity: nearest 1.5 m/s, 33.3 % away; weld.height: nearest 2 mm")
    assert [row[3] for row in cases.rows][:4] == [1.0, 1.0, 1.0, 1.0]  # the swept keys follow, in the study's unit


def test_a_summary_without_trust_records_still_renders(tmp_path, no_figures):
    written = sweep_report.write_sweep_report(sweep_folder(tmp_path, with_trust=False))
    trust = written["context"]["trust"]
    assert trust["coverage"] == "Convergence coverage: not recorded"
    assert trust["energy"] == "not recorded" and trust["outside"] == []
    assert trust["drive"] == "not recorded"  # the entries summarise no drive.mode either
    assert {row[2] for row in written["context"]["cases_table"].rows} == {"not recorded"}
    assert "- Convergence coverage: not recorded" in first_screen(Path(written["markdown"]).read_text())


def test_a_setting_whose_value_is_unknown_names_its_distance():
    entry = CaseSummary("a", extra={"trust": trust_of(1e-3, 2.5)})
    assert outside_lines([entry], {}) == ["weld.height (nearest covered 2 mm, 50 % away): 1 case"]
    assert trust_summary([entry, CaseSummary("b")], {})["coverage"] == (
        "1 of 2 cases outside the convergence coverage, 0 inside, 1 not recorded"
    )
