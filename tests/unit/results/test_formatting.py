"""The one number formatter (results/formatting.py) and the one Jinja environment that uses it."""

from __future__ import annotations

import math

import numpy as np

from pig_exudyn.report.templating import environment
from pig_exudyn.results.formatting import Cell, Percent, format_evidence, format_frequency, format_percent, format_value


def test_frequencies_in_four_digits_tiny_and_huge_ones_in_three():
    assert format_frequency(47.9563) == "47.96"
    assert format_frequency(1.5e-05) == "1.5e-05"
    assert format_frequency(0.088590) == "0.08859"
    assert format_frequency(123456.0) == "1.23e+05"
    assert format_frequency(0.0) == "0"
    assert format_frequency(None) == "-" and format_frequency(None, blank="") == ""


def test_percentages_evidence_and_table_values():
    assert format_percent(0.0123) == "+1.2 %" and format_percent(-0.5) == "-50.0 %" and format_percent(None) == "-"
    assert format_evidence(9.0912, "g") == "9.091 g" and format_evidence(math.nan) == "n/a"
    assert format_value(82380.4) == "82380" and format_value(20000.0) == "20000" and format_value(0.012345) == "0.01235"
    assert format_value(Percent(0.0123)) == "+1.23 %" and format_value(np.int64(7)) == "7"
    assert format_value(None) == "—" and format_value(math.inf) == "—" and format_value(True) == "yes"
    assert format_value(Cell(3.14159, digits=3)) == "3.14"


def test_one_environment_for_markdown_and_html_with_every_filter():
    markdown, html = environment(keep_trailing_newline=True), environment()
    for env in (markdown, html):
        assert {"fmt", "md", "hz", "percent", "cell_class", "cell_tip", "kb"} <= set(env.filters)
    template = "{{ f | hz }} Hz, {{ d | percent }}, {{ v | md }}\n"
    assert markdown.from_string(template).render(f=47.9563, d=0.0123, v="a|b") == "47.96 Hz, +1.2 %, a\\|b\n"
    assert html.from_string(template).render(f=47.9563, d=0.0123, v="a|b") == "47.96 Hz, +1.2 %, a\\|b"
