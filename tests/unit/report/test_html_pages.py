"""One template family: the modes and calibration pages in the study report's layout and stylesheet."""

from __future__ import annotations

import shutil

import pytest

from pig_exudyn.report import browser
from pig_exudyn.report.html import markdown_to_html, render_html
from pig_exudyn.report.text_reports import markdown_twin

PAGES = ("results/paper_velocity_modes/modes.md", "results/paper_table2_calibration/calibration.md")


def test_markdown_subset_to_html():
    text = (
        "# Title\n\nA `key` and **bold** _word_.\n\n| a | b [Hz] |\n|---|---:|\n| x | 1.5 |\n\n"
        "- one\n  more\n- two\n\n![alt](fig.png)\n"
    )
    page = markdown_to_html(text)
    assert "<h2>Title</h2>" in page and "<code>key</code>" in page and "<strong>bold</strong>" in page
    assert "<em>word</em>" in page and '<td class="num">1.5</td>' in page and "<th>b [Hz]</th>" in page
    assert "<li>one more</li>" in page and '<img src="fig.png" alt="alt"' in page
    assert "&lt;" in markdown_to_html("a < b")


def test_every_page_shares_the_base_template_and_stylesheet(repo_root, tmp_path):
    study_css = render_html("markdown_page.html.j2", title="t", lead="", findings_html="", sections=[], provenance=[])
    marker = "/* The one stylesheet of every pig_exudyn HTML page"
    assert marker in study_css
    for page in PAGES:
        shutil.copy(repo_root / page, tmp_path)
        written = markdown_twin(tmp_path / page.split("/")[-1], "page", [("study", "x")])
        text = written.read_text()
        assert written.suffix == ".html" and marker in text
        assert text.index('id="findings"') < text.index('id="appendix"')


@pytest.mark.skipif(browser.find_chromium() is None, reason="no Chromium (apt-get install chromium)")
def test_modes_page_in_the_browser(repo_root, tmp_path):
    shutil.copy(repo_root / PAGES[0], tmp_path)
    found = browser.probe_page(markdown_twin(tmp_path / "modes.md", "Modes"))
    assert found["findings_before_appendix"] and found["wide_tables"] == [] and found["page_width"] <= 1280
    assert found["missing_anchors"] == []


def test_an_escaped_pipe_stays_inside_its_table_cell():
    from pig_exudyn.report.html import markdown_to_html

    html = markdown_to_html("| what | value |\n|---|---|\n| peak \\|x\\|, record | 9.09 |\n")
    assert "<td>peak |x|, record</td><td>9.09</td>" in html.replace("\n", "")
    assert html.count("<td>") == 2
