"""Unit strings -> SI floats (`pig_exudyn.config.units.to_si`): known conversions, every bad-input class, properties."""

from __future__ import annotations

import math
import re

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from pig_exudyn.config.units import to_si
from pig_exudyn.errors import ConfigError

KEY = "test.key"
RTOL = 1e-12

# deadline=None: the first example builds the pint registry; database=None: no .hypothesis folder
PROPERTY = settings(deadline=None, database=None, max_examples=200)


def si(value, unit, **kwargs):
    return to_si(value, unit, key=KEY, **kwargs)


# ----------------------------------------------------------------- known conversions

KNOWN = [
    # (value, target unit, expected SI value): source of the expected value
    ("20 N*mm/deg", "N*m/rad", 20e-3 * 180 / math.pi),  # Table 1 k3: 20e-3 N m per (pi/180) rad = 1.1459155902616465
    ("0.01 N*s/mm", "N*s/m", 10.0),  # Table 1 c1: 0.01 N s per 1e-3 m
    ("3614.14 kg*mm^2", "kg*m^2", 3.61414e-3),  # Table 1 inertia: 1 mm^2 = 1e-6 m^2
    ("50 N/mm", "N/m", 5e4),  # Table 1 k1: 50 N per 1e-3 m
    ("0.01 N*mm*s/deg", "N*m*s/rad", 0.01e-3 * 180 / math.pi),  # paper.yaml c3: 1e-5 N m s per (pi/180) rad
    ("150 mm", "m", 0.15),  # Table 1 pipe diameter
    ("5 g", "kg", 5e-3),  # 1 g = 1e-3 kg
    ("1 mm/s", "m/s", 1e-3),  # 1 mm = 1e-3 m
    ("9.81 m/s^2", "m/s^2", 9.81),  # already SI
    ("1.0e5 N/m", "N/m", 1e5),  # already SI, exponent notation
    ("-80 mm", "m", -0.08),  # signed value (paper.yaml rear disc)
    ("+40 mm", "m", 0.04),  # explicit plus sign
    ("2 µm", "m", 2e-6),  # micro sign: 1 um = 1e-6 m
    ("50N/mm", "N/m", 5e4),  # no space between number and unit
    ("1 N/(m/s)", "N*s/m", 1.0),  # N/(m/s) = N s/m
    ("1 m s^-1", "m/s", 1.0),  # space as product, negative exponent
    ("5 %", "", 0.05),  # 1 % = 0.01
    ("0.3", "", 0.3),  # dimensionless string (friction coefficient)
    (0.3, "", 0.3),  # dimensionless float, as PyYAML delivers 0.3
    (8, "", 8.0),  # int, as PyYAML delivers 8
    ("0", "m", 0.0),  # a bare zero needs no unit
    (0, "N*s/m", 0.0),  # bare int zero for a damping
]


@pytest.mark.parametrize(("value", "unit", "expected"), KNOWN, ids=[repr(k[0]) for k in KNOWN])
def test_known_conversion(value, unit, expected):
    result = si(value, unit)
    assert isinstance(result, float)
    assert result == pytest.approx(expected, rel=RTOL, abs=0.0)


def test_k_axial_literal_value():
    # 20 N*mm/deg = 20e-3 * 180/pi N m/rad, printed by Python as 1.1459155902616465
    assert si("20 N*mm/deg", "N*m/rad") == pytest.approx(1.1459155902616465, rel=RTOL, abs=0.0)


@pytest.mark.parametrize(
    ("text", "unit", "expected"),
    [
        ("step: 1e-5 s", "s", 1e-5),  # paper.yaml style time step
        ("step: 5e-5 s", "s", 5e-5),  # paper.yaml solver.step
        ("x: 5e4", "", 5e4),  # YAML 1.1 reads 5e4 (no dot) as a string, not a float
        ("x: 1e-8", "", 1e-8),  # exponent without a dot, like the Newton tolerances in paper.yaml
    ],
)
def test_values_as_pyyaml_delivers_them(text, unit, expected):
    value = next(iter(yaml.safe_load(text).values()))
    assert isinstance(value, str)  # the premise: PyYAML leaves these as strings
    assert si(value, unit) == pytest.approx(expected, rel=RTOL, abs=0.0)


# ----------------------------------------------------------------- bad input

BAD = [
    # (value, target unit, fragment of the message)
    ("3 furlongz", "m", "unknown unit"),
    ("3 kg", "m", "wrong dimension"),
    ("3 N/m", "N*s/m", "wrong dimension"),
    ("1 m ** 2", "m", "wrong dimension"),
    ("3", "m", "no unit"),
    (3.0, "m", "no unit"),
    (3, "kg", "no unit"),
    ("heavy", "kg", "not a number"),
    ("m", "m", "not a number"),  # a unit without a number is not 1 m
    ("", "m", "not a number"),
    ("   ", "m", "not a number"),
    (None, "m", "not a number"),
    ([1, 2], "m", "not a number"),
    ({"a": 1}, "m", "not a number"),
    ("1,5 m", "m", "not a number"),  # a decimal comma is never read as 15 m
    ("2 3 m", "m", "not a number"),  # no implicit product of numbers
    ("1 m + 1 m", "m", "not a number"),  # no arithmetic
    ("1 m # note", "m", "not a number"),  # no comments
    ("[1] m", "m", "not a number"),
    ("10**1000 m", "m", "not a number"),
    ("nan", "", "not a finite number"),
    (float("nan"), "", "not a finite number"),
    ("nan m", "m", "not a finite number"),
    (float("nan"), "m", "no unit"),
    ("inf", "", "not a finite number"),
    (float("inf"), "", "not a finite number"),
    ("-inf m", "m", "not a finite number"),
    ("1e400 m", "m", "not a finite number"),  # overflows a float while parsing
    ("1e308 km", "m", "not a finite number"),  # overflows a float when converted to m
    (10**400, "", "not a finite number"),  # an int too large for a float
    ("1 minute^999", "s", "not a finite number"),  # pint's integer scale 60**999 overflows a float
    (True, "", "not a number"),
    (False, "m", "not a number"),
]


@pytest.mark.parametrize(("value", "unit", "fragment"), BAD, ids=[repr(b[0])[:30] for b in BAD])
def test_bad_value_raises_config_error_naming_the_key(value, unit, fragment):
    with pytest.raises(ConfigError) as info:
        si(value, unit)
    message = str(info.value)
    assert info.value.key == KEY
    assert message.startswith(f"{KEY}: ")
    assert fragment in message


def test_error_message_names_source_key_and_value():
    with pytest.raises(ConfigError) as info:
        si("3 klg", "kg", source="study.yaml")
    assert str(info.value).startswith("study.yaml: test.key: '3 klg'")
    assert info.value.source == "study.yaml"


# ----------------------------------------------------------------- properties

UNIT_FACTORS = [
    # (unit, target, factor to the target): definition of the unit
    ("m", "m", 1.0),
    ("mm", "m", 1e-3),
    ("km", "m", 1e3),
    ("inch", "m", 0.0254),  # international inch, exact
    ("g", "kg", 1e-3),
    ("ms", "s", 1e-3),
    ("N/mm", "N/m", 1e3),
    ("kN", "N", 1e3),
    ("N*s/mm", "N*s/m", 1e3),
    ("mm/s", "m/s", 1e-3),
    ("kg*mm^2", "kg*m^2", 1e-6),
    ("deg", "rad", math.pi / 180),
    ("N*mm/deg", "N*m/rad", 1e-3 * 180 / math.pi),
    ("%", "", 1e-2),
    ("", "", 1.0),  # bare number, dimensionless key
]

# |x| in [1e-290, 1e290] or 0: x * factor stays a normal, finite float for every factor above
FINITE = st.floats(
    min_value=-1e290, max_value=1e290, allow_nan=False, allow_infinity=False, allow_subnormal=False
).filter(lambda x: x == 0.0 or abs(x) >= 1e-290)


@PROPERTY
@given(x=FINITE, pair=st.sampled_from(UNIT_FACTORS))
def test_conversion_is_linear_in_the_number(x, pair):
    unit, target, factor = pair
    result = si(f"{x!r} {unit}", target)
    assert math.isclose(result, x * factor, rel_tol=RTOL, abs_tol=0.0)


@PROPERTY
@given(x=FINITE)
def test_round_trip_mm_m(x):
    in_mm = si(f"{x!r} m", "mm")
    back = si(f"{in_mm!r} mm", "m")
    assert math.isclose(in_mm, x * 1e3, rel_tol=RTOL, abs_tol=0.0)
    assert math.isclose(back, x, rel_tol=RTOL, abs_tol=0.0)


@PROPERTY
@given(text=st.text(max_size=40), unit=st.sampled_from(["m", "", "N*m/rad", "kg*m^2"]))
def test_random_text_gives_a_finite_float_or_config_error(text, unit):
    try:
        result = si(text, unit)
    except ConfigError as exc:
        assert exc.key == KEY
    else:
        assert isinstance(result, float) and math.isfinite(result)


# characters pint's expression parser reacts to: digits, operators, brackets, comma, comment, unit letters
PINTISH = st.text(alphabet="0123456789.eE+-*/^()[], #%mskgNdx_\n\t", max_size=25)


@PROPERTY
@given(text=PINTISH)
def test_expression_like_text_gives_a_finite_float_or_config_error(text):
    try:
        result = si(text, "m")
    except ConfigError as exc:
        assert exc.key == KEY
    else:
        assert isinstance(result, float) and math.isfinite(result)


LEADING_NUMBER = re.compile(r"\s*[+-]?\.?\d")


@PROPERTY
@given(text=st.one_of(st.text(max_size=40), PINTISH).filter(lambda t: not LEADING_NUMBER.match(t)))
def test_text_without_a_leading_number_is_never_a_quantity(text):
    with pytest.raises(ConfigError) as info:
        si(text, "m")
    assert info.value.key == KEY


@PROPERTY
@given(whole=st.integers(0, 999), fraction=st.integers(1, 999))
def test_decimal_comma_is_rejected_not_misread(whole, fraction):
    with pytest.raises(ConfigError):
        si(f"{whole},{fraction} m", "m")


@PROPERTY
@given(
    value=st.one_of(
        st.none(),
        st.booleans(),
        st.lists(st.floats(), max_size=3),
        st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
    )
)
def test_non_scalar_values_raise_config_error(value):
    with pytest.raises(ConfigError) as info:
        si(value, "m")
    assert "not a number" in str(info.value)
