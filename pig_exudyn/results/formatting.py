"""The one number formatter of the package: every number shown to a reader is written here.

It sits in ``results`` (below ``analysis``, ``report`` and ``viz``) because all three write numbers:
the claims' evidence lines, the report's tables and markdown, the titles of the mode animations.
No Exudyn, no matplotlib, no jinja2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Cell", "Percent", "format_evidence", "format_frequency", "format_percent", "format_value"]

MISSING = "—"  #: a missing or non-finite value in a table


class Percent(float):
    """A relative value [-] shown as a signed percentage."""


@dataclass(frozen=True)
class Cell:
    """A table cell with a CSS class (e.g. a tolerance colour) and a tooltip; formatted like its value."""

    value: Any
    css: str = ""  #: e.g. "tol-ok", "tol-warn", "tol-bad" (report.css)
    tip: str = ""  #: hover text (HTML title)
    digits: int = 4  #: significant digits of a float value


def format_frequency(value: float | None, digits: int = 4, blank: str = "-") -> str:
    """Format a frequency [Hz] (or any number) in ``digits`` significant digits; tiny or huge ones as ``.3g``.

    Parameters
    ----------
    value : float or None
        The frequency [Hz] (or any number [any]); None is missing.
    digits : int
        Significant digits for values in [1e-2, 1e5).
    blank : str
        Text standing for a missing value.

    Returns
    -------
    str
        The formatted number, or ``blank``.

    Examples
    --------
    >>> format_frequency(123.456)
    '123.5'
    >>> format_frequency(0.001234)
    '0.00123'
    >>> format_frequency(None)
    '-'
    """
    if value is None:
        return blank
    if value != 0.0 and (abs(value) < 1e-2 or abs(value) >= 1e5):
        return f"{value:.3g}"
    return f"{value:.{digits}g}"


def format_percent(fraction: float | None) -> str:
    """Format a relative difference [-] as a signed percentage with one decimal (``+1.2 %``), ``-`` if missing.

    Parameters
    ----------
    fraction : float or None
        The relative difference [-] (0.012 is 1.2 %); None is missing.

    Returns
    -------
    str
        For example ``"+1.2 %"``, or ``"-"``.

    Examples
    --------
    >>> format_percent(0.012)
    '+1.2 %'
    >>> format_percent(-0.5)
    '-50.0 %'
    """
    return "-" if fraction is None else f"{100 * fraction:+.1f} %"


def format_evidence(value: float | None, unit: str = "") -> str:
    """Format a number of an evidence line: 4 significant digits and its unit, "n/a" if unknown.

    Parameters
    ----------
    value : float or None
        The number, in the unit ``unit`` names [any]; None or a non-finite value is unknown.
    unit : str
        Unit text appended after a space; empty for none.

    Returns
    -------
    str
        For example ``"12.35 Hz"``, or ``"n/a"``.

    Examples
    --------
    >>> format_evidence(12.3456, "Hz")
    '12.35 Hz'
    >>> format_evidence(None, "Hz")
    'n/a'
    """
    return "n/a" if value is None or not math.isfinite(value) else f"{value:.4g}{' ' + unit if unit else ''}"


def format_value(value: Any, digits: int = 4, *, whole: bool = True) -> str:
    """Text of a number (or any cell value): the number format of the report tables.

    Parameters
    ----------
    value : any
        None and non-finite numbers become a dash, booleans "yes"/"no", a :class:`Percent` a
        signed percentage (3 significant digits), integers their digits; other values ``str()``.
    digits : int
        Significant digits of a float.
    whole : bool
        Show a whole-valued float in [1, 1e7) as an integer (20000 Hz, not 2e+04).

    Returns
    -------
    str
        The cell text.

    Examples
    --------
    >>> format_value(True)
    'yes'
    >>> format_value(Percent(0.0123))
    '+1.23 %'
    """
    if isinstance(value, Cell):
        return format_value(value.value, value.digits, whole=whole)
    if value is None:
        return MISSING
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, Percent):
        return MISSING if not math.isfinite(value) else f"{100 * value:+.3g} %"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return _format_float(float(value), digits, whole)
    return str(value)


def _format_float(value: float, digits: int, whole: bool) -> str:
    if not math.isfinite(value):
        return MISSING
    rounded = round(value)
    if whole and 1.0 <= abs(value) < 1e7 and abs(value - rounded) <= 1e-9 * abs(value):
        return str(rounded)
    if 10.0**digits <= abs(value) < 1e7:  # 82380, not 8.238e+04
        return f"{float(f'{value:.{digits}g}'):.0f}"
    return "0" if value == 0 else f"{value:.{digits}g}"
