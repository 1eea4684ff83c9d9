"""Conversion of unit strings ("50 N/mm", "20 N*mm/deg", "1e-5 s") to SI floats, with pint.

Conversion happens once, when a study or parameter set is loaded; everything downstream is SI.
Logarithmic units (dB, dBm, Np, decade, octave, ...) are refused for every key, also inside a
compound unit ("150 dB*mm"): a level is not a scale factor, and pint would turn "1 dB" on a
dimensionless key silently into the ratio 1.26.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TYPE_CHECKING

from pig_exudyn.errors import ConfigError, clip, echo

if TYPE_CHECKING:  # pint is imported on first use: a case process gets SI values and never parses a unit
    import pint


@lru_cache(maxsize=1)
def unit_registry() -> pint.UnitRegistry:
    """The package's one pint registry (created lazily, shared)."""
    import pint

    return pint.UnitRegistry()


@lru_cache(maxsize=1)
def _logarithmic_units() -> frozenset[str]:
    """Canonical names of the registry's logarithmic units (decibel, neper, octave, ...)."""
    return frozenset(
        name for name, definition in unit_registry()._units.items() if getattr(definition, "is_logarithmic", False)
    )


def logarithmic_part(unit: pint.Unit) -> str | None:
    """The name of a logarithmic unit in ``unit`` (alone or in a product), or None if there is none."""
    ureg = unit_registry()
    for name in unit._units:
        plain = name.removeprefix("delta_")  # pint names a log unit in a product delta_decibel
        for _prefix, base, _suffix in ureg.parse_unit_name(plain):
            if base in _logarithmic_units():
                return base
    return None


def to_si(value: object, si_unit: str, *, key: str, source: str | None = None) -> float:
    """Convert a YAML value to a float in ``si_unit``.

    Parameters
    ----------
    value : str | int | float
        ``"50 N/mm"``, ``"1e-5 s"`` or, for a dimensionless quantity, a bare number. PyYAML reads
        ``1e5`` (no dot) as a string; it is parsed here like any other number.
    si_unit : str
        Target unit, e.g. ``"N/m"``, ``"N*m/rad"``, ``""`` for dimensionless.
    key, source : str
        Dotted key and file, used in the error message only.

    Returns
    -------
    float
        The value in ``si_unit`` [si_unit].

    Raises
    ------
    ConfigError
        Unknown or logarithmic unit, wrong dimension, missing unit on a dimensional quantity, not a
        number, NaN or infinite.

    Examples
    --------
    >>> to_si("50 N/mm", "N/m", key="contact.stiffness")
    50000.0
    >>> to_si("2 mm", "m", key="weld.height")
    0.002
    >>> to_si("25 %", "", key="tolerance")
    0.25
    """
    cacheable = isinstance(value, (str, int, float)) and not isinstance(value, bool) and len(str(value)) <= 200
    # a sweep of thousands of cases converts the same few texts again and again: pint's parser is slow
    result = _cached_conversion(type(value), value, si_unit) if cacheable else _conversion(value, si_unit)
    if isinstance(result, _Refusal):
        raise ConfigError(result.message, source=source, key=key)
    return result


class _Refusal:
    """Why a value cannot be converted (kept in the conversion cache like a result)."""

    def __init__(self, message: str):
        self.message = message


class _Refused(Exception):
    pass


@lru_cache(maxsize=4096)
def _cached_conversion(kind: type, value: object, si_unit: str) -> float | _Refusal:
    return _conversion(value, si_unit)  # ``kind`` keeps 1, 1.0 apart in the cache (they hash alike)


def _conversion(value: object, si_unit: str) -> float | _Refusal:
    try:
        return _convert(value, si_unit)
    except _Refused as refused:
        return _Refusal(str(refused))


def _convert(value: object, si_unit: str) -> float:
    import pint

    ureg = unit_registry()
    target = ureg.Unit(si_unit) if si_unit else ureg.dimensionless
    quantity = _parse_quantity(value)
    try:
        if quantity.dimensionless and not target.dimensionless:
            if _is_zero(quantity):
                return 0.0  # a bare 0 needs no unit
            raise _Refused(
                f"{echo(value)} has no unit; give one of dimension {target.dimensionality}, e.g. "
                f"'{quantity.magnitude} {si_unit}'"
            )
        magnitude = float(quantity.to(target).magnitude)
    except pint.DimensionalityError:
        raise _Refused(
            f"{echo(value)} has the wrong dimension {quantity.dimensionality}; expected a quantity in "
            f"{si_unit or 'dimensionless'} ({target.dimensionality})"
        ) from None
    except OverflowError:  # e.g. "1 minute^999": pint's integer scale factor does not fit a float
        raise _Refused(f"{echo(value)} is not a finite number") from None
    if not math.isfinite(magnitude):
        raise _Refused(f"{echo(value)} is not a finite number")
    return magnitude


# "<number> [<unit>]". pint's own string parser evaluates arbitrary expressions ("1,5 m" -> 15 m,
# "m" -> 1 m, "2 3 m" -> 6 m, "9^9^9" never returns), so the text is matched here first: a float
# literal, then a unit expression of unit names, * / and spaces, small exponents, one level of ().
_NUMBER = r"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:nan|inf(?:inity)?)(?![^\W\d]))"
_ATOM = r"(?:[^\W\d]\w*|%|°)"
_POWER = r"(?:\s*(?:\^|\*\*)\s*(?:[+-]?\d{1,3}(?:\.\d{1,3})?|\([+-]?\d{1,3}(?:\.\d{1,3})?\)))?"
_TERM = rf"{_ATOM}{_POWER}"
_PRODUCT = rf"{_TERM}(?:\s*[*/]\s*{_TERM}|\s+{_TERM})*"
_FACTOR = rf"(?:{_TERM}|\(\s*{_PRODUCT}\s*\){_POWER})"
_UNIT = rf"(?:1\s*/\s*)?{_FACTOR}(?:\s*[*/]\s*{_FACTOR}|\s+{_FACTOR})*"
_QUANTITY = re.compile(rf"\s*({_NUMBER})\s*({_UNIT})?\s*")


def _parse_quantity(value: object) -> pint.Quantity:
    import pint

    ureg = unit_registry()
    if isinstance(value, bool) or value is None:
        raise _Refused(f"{echo(value)} is not a number")
    if isinstance(value, (int, float)):
        try:
            return ureg.Quantity(float(value))
        except OverflowError:  # an int too large for a float
            raise _Refused(f"{echo(value)} is not a finite number") from None
    match = _QUANTITY.fullmatch(value) if isinstance(value, str) else None
    if match is None:
        raise _Refused(f"{echo(value)} is not a number with a unit")
    try:
        unit = ureg.parse_units(match.group(2)) if match.group(2) else ureg.dimensionless
    except pint.UndefinedUnitError as exc:
        raise _Refused(f"{echo(value)} has an unknown unit ({clip(str(exc))})") from None
    except Exception:  # pint raises several parser errors for text that is not a unit
        raise _Refused(f"{echo(value)} is not a number with a unit") from None
    logarithmic = logarithmic_part(unit)
    if logarithmic is not None:
        raise _Refused(
            f"{echo(value)} has a logarithmic unit ({logarithmic}); levels are not accepted, give a linear unit"
        )
    try:
        return ureg.Quantity(float(match.group(1)), unit)
    except pint.PintError:  # an offset unit (degC) in a product: no meaning as a scale
        raise _Refused(f"{echo(value)} is not a number with a linear unit") from None


def _is_zero(quantity: pint.Quantity) -> bool:
    return float(quantity.magnitude) == 0.0
