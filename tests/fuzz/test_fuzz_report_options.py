"""Report options from hostile values: a one-line ConfigError naming the option, or a value inside its stated range.

Issue (option bounds): ``--option paper_output_rate_hz=1e9`` once ran for minutes into 7.5 GB. Every numeric
option has both bounds in ``_OPTION_RULES``; here any value of any kind is thrown at each option.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pig_exudyn.analysis.case_analysis import _OPTION_RULES, report_options
from pig_exudyn.config.units import to_si
from pig_exudyn.errors import ConfigError

NUMERIC = sorted(name for name, rule in _OPTION_RULES.items() if rule[0] in ("quantity", "int"))
VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.sampled_from(["1e9", "1e12 Hz", "-1", "nan", "inf", "1 kHz", "5 ms", "", "1e309", "0"]),
    st.text(max_size=20),
    st.booleans(),
    st.none(),
    st.lists(st.integers(), max_size=3),
)


@settings(max_examples=300, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(NUMERIC), value=VALUES)
def test_a_numeric_option_is_in_range_or_refused_naming_it(name, value):
    kind, unit, low, high, open_low = _OPTION_RULES[name]
    try:
        options = report_options({name: value})
    except ConfigError as exc:
        assert exc.key == name and "\n" not in str(exc)
        return
    got = getattr(options, name)
    assert math.isfinite(got) and low <= got <= high and not (open_low and got == low)
    if kind == "quantity" and isinstance(value, str):
        assert got == pytest.approx(to_si(value, unit, key=name))
