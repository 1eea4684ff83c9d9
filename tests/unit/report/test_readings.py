"""Which number to quote: the report's readings section, the claims' badges per reading, the docs section.

Reference values: the SAE J211-1 channel classes and their -3 dB frequencies (J211-1 Table 1:
CFC 60, 180, 600, 1000 -> 100, 300, 1000, 1650 Hz), as :data:`pig_exudyn.analysis.filters.CFC_CLASSES`.
"""

from __future__ import annotations

import re

import pytest

from pig_exudyn.analysis.claims import FAILS, HOLDS, ClaimResult, ReadingVerdict
from pig_exudyn.analysis.filters import CFC_CLASSES, low_pass_filter
from pig_exudyn.report import findings, tables
from pig_exudyn.report.readings import CLASS_PURPOSE, reading_guide
from pig_exudyn.report.study_report import table_of_contents
from pig_exudyn.report.templating import environment, render

RISING = ClaimResult(
    "axial_grows_with_velocity",
    "The axial acceleration peak grows with the motion velocity",
    "Sec. 5.1 (1)",
    "grows",
    HOLDS,
    "1.5 m/s: 3.78 g → 3.5 m/s: 5.16 g",
    (
        ReadingVerdict("raw", "raw", HOLDS, "1.5 m/s: 3.78 g → 3.5 m/s: 5.16 g"),
        ReadingVerdict("filtered", "CFC 60", FAILS, "1.5 m/s: 3.66 g → 3.5 m/s: 1.93 g"),
        ReadingVerdict("paper_rate", "250 Hz", FAILS, "1.5 m/s: 3.67 g → 3.5 m/s: 3.64 g"),
    ),
)


def test_the_guide_has_a_row_per_column_of_the_report():
    rows = reading_guide(low_pass_filter("CFC60"), 250.0)
    assert [r.column for r in rows] == ["raw", "CFC 60", "@ 250 Hz"]
    assert "convergence" in rows[0].quote_for
    assert "body's motion" in rows[1].quote_for and "-3 dB at 100 Hz" in rows[1].what
    assert "paper" in rows[2].quote_for and "4 ms" in rows[2].what


def test_the_guide_follows_the_reports_filter_and_rate():
    rows = reading_guide(low_pass_filter("CFC600"), 1000.0)
    assert [r.column for r in rows] == ["raw", "CFC 600", "@ 1000 Hz"]
    assert "impact itself" in rows[1].quote_for and "filter=CFC60 " in rows[1].quote_for
    assert [r.column for r in reading_guide(low_pass_filter("none"), 250.0)] == ["raw", "@ 250 Hz"]
    assert set(CLASS_PURPOSE) == set(CFC_CLASSES)


@pytest.mark.parametrize("template", ["_readings.md.j2", "_readings.html.j2"])
def test_the_readings_section_renders_every_column_and_cites_j211(template):
    text = render(template, readings=reading_guide(low_pass_filter("CFC60"), 250.0))
    assert text.count("Which number to quote") == 2  # the heading and the pointer to the user guide
    for column in ("raw", "CFC 60", "@ 250 Hz"):
        assert re.search(rf"(\| |<td>){re.escape(column)}( \||</td>)", text), column
    assert "SAE J211-1, Instrumentation for Impact Test, Part 1" in text


def test_the_study_report_includes_the_section_once_and_lists_it():
    env = environment()
    for name in ("report.md.j2", "report.html.j2"):
        source = env.loader.get_source(env, name)[0]
        assert source.count('{% include "_readings.') == 1, name
    toc = table_of_contents({"charts": None, "figures": [], "comparison_tables": []})
    assert toc[:2] == [("findings", "Findings"), ("readings", "Which number to quote")]


def test_a_badge_per_reading_and_the_disagreement_line():
    (badge,) = findings.claim_badges([RISING])
    assert [r.label for r in badge.readings] == ["raw", "CFC 60", "250 Hz"]
    assert badge.disagreement.startswith("holds raw, does not hold at CFC 60 and at 250 Hz: CFC 60: 1.5 m/s: 3.66 g")
    macros = environment().get_template("_macros.html.j2").module
    html = str(macros.reading_badges(badge))
    assert html.count('class="badge reading') == 3
    assert 'class="badge reading holds" title="raw: holds">raw ✓' in html
    assert 'title="CFC 60: does not hold">CFC 60 ✗' in html


def test_a_claim_judged_at_one_reading_keeps_its_one_badge():
    (badge,) = findings.claim_badges([ClaimResult("x", "claim", "", "", HOLDS, "numbers")])
    html = str(environment().get_template("_macros.html.j2").module.reading_badges(badge))
    assert html == '<span class="badge holds">holds</span>' and badge.disagreement == ""


def test_the_user_guide_says_which_number_to_quote(repo_root):
    text = (repo_root / "docs" / "user_guide" / "reports.rst").read_text(encoding="utf-8")
    start = text.index("Which number to quote\n---")
    section = text[start : text.index("\nSweep reports\n", start)]
    assert "SAE J211-1 (*Instrumentation for Impact Test, Part 1 — Electronic Instrumentation*" in section
    for cfc, corner in CFC_CLASSES.items():
        assert f"CFC {cfc}" in section and f"{corner:g} Hz" in section
    assert "the body's motion" in section and "impact itself" in section and "convergence" in section
    assert "Why CFC 60 is the default" in section


def test_the_default_filters_reason_lives_in_the_docs(repo_root):
    source = (repo_root / "pig_exudyn" / "analysis" / "filters.py").read_text(encoding="utf-8")
    comment = source[: source.index('DEFAULT_FILTER = "CFC60"')].rsplit("\n\n", 1)[-1]
    assert comment.count("\n") == 1 and "Which number to quote" in comment


def test_the_claims_table_has_a_status_column_per_reading():
    table = tables.claims_table([RISING])
    assert table.columns[2:5] == ["status", "status CFC 60", "status 250 Hz"]
    assert table.rows[0][2:5] == [HOLDS, FAILS, FAILS]
    assert table.rows[0][-1].startswith("holds raw, does not hold at CFC 60")
