"""Conversion of unit strings ("50 N/mm", "20 N*mm/deg", "1e-5 s") to SI floats, with pint.

Conversion happens once, when a study or parameter set is loaded; everything downstream is SI.
"""
from __future__ import annotations

import math
from functools import lru_cache

import pint

from .errors import ConfigError


@lru_cache(maxsize=1)
def unit_registry() -> pint.UnitRegistry:
    """The package's one pint registry (created lazily, shared)."""
    return pint.UnitRegistry()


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

    Raises
    ------
    ConfigError
        Unknown unit, wrong dimension, missing unit on a dimensional quantity, not a number, NaN
        or infinite.
    """
    ureg = unit_registry()
    target = ureg.Unit(si_unit) if si_unit else ureg.dimensionless
    quantity = _parse_quantity(value, key=key, source=source)
    if quantity.dimensionless and not target.dimensionless:
        if _is_zero(quantity):
            return 0.0  # a bare 0 needs no unit
        raise ConfigError(f"{value!r} has no unit; give one of dimension {target.dimensionality}, e.g. '{quantity.magnitude} {si_unit}'",
                          source=source, key=key)
    try:
        magnitude = float(quantity.to(target).magnitude)
    except pint.DimensionalityError:
        raise ConfigError(f"{value!r} has the wrong dimension {quantity.dimensionality}; expected a quantity in {si_unit or 'dimensionless'} "
                          f"({target.dimensionality})", source=source, key=key) from None
    if not math.isfinite(magnitude):
        raise ConfigError(f"{value!r} is not a finite number", source=source, key=key)
    return magnitude


def _parse_quantity(value: object, *, key: str, source: str | None) -> pint.Quantity:
    ureg = unit_registry()
    if isinstance(value, bool) or value is None:
        raise ConfigError(f"{value!r} is not a number", source=source, key=key)
    if isinstance(value, (int, float)):
        return ureg.Quantity(float(value))
    if not isinstance(value, str) or not value.strip():
        raise ConfigError(f"{value!r} is not a number with a unit", source=source, key=key)
    try:
        quantity = ureg.Quantity(value.strip())
    except pint.UndefinedUnitError as exc:
        raise ConfigError(f"{value!r} has an unknown unit ({exc})", source=source, key=key) from None
    except Exception:  # pint raises several parser errors for text that is not a quantity
        raise ConfigError(f"{value!r} is not a number with a unit", source=source, key=key) from None
    if not isinstance(quantity, ureg.Quantity) or not isinstance(quantity.magnitude, (int, float)):
        raise ConfigError(f"{value!r} is not a number with a unit", source=source, key=key)
    return quantity


def _is_zero(quantity: pint.Quantity) -> bool:
    return float(quantity.magnitude) == 0.0
