"""Checks of single values of a ``summary.json`` case entry, and the per-tip lift-off record.

The readers of :mod:`pig_exudyn.results.summary` take every metric through these: a number or
null, a [start, end] window, and a disc's per-tip lift-off list, each raising a one-line
:class:`~pig_exudyn.errors.ConfigError` that names the key.

A per-tip lift-off list (``<disc>_disc_lift_off_by_tip``) holds one record per tip that left the
wall, in tip order::

    [{"tip": 3, "angle_deg": 135.0, "first_s": 0.2012, "longest_s": 0.0006, "total_s": 0.0009}, ...]

``tip`` is the tip number and ``angle_deg`` its angular position (the one numbering,
:func:`pig_exudyn.results.timeseries.tip_angle_deg`: 0 at the top, counter-clockwise seen from behind);
``first_s`` when it first left the wall [s], ``longest_s`` its longest single lift-off [s] and
``total_s`` all its time off the wall [s].
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from pig_exudyn.errors import ConfigError, echo

#: the keys of one per-tip lift-off record, in order
TIP_RECORD_KEYS = ("tip", "angle_deg", "first_s", "longest_s", "total_s")


def _number(value: Any, key: str) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{echo(value)} must be a number or null", key=key)
    return value


def _window(value: Any, key: str) -> tuple[float, float] | None:
    if value is None:
        return None
    if not isinstance(value, list) or len(value) != 2:
        raise ConfigError(f"{echo(value)} must be a [start, end] pair of times", key=key)
    start, end = (_number(v, key) for v in value)
    return (start, end)


def tip_records(value: Any, key: str) -> tuple[dict[str, Any], ...] | None:
    """Read a per-tip lift-off list (see the module docstring); None stays None.

    Parameters
    ----------
    value : any
        The parsed value of ``key``.
    key : str
        Its key path, named in an error.

    Returns
    -------
    tuple of dict or None
        The records, each with the keys of :data:`TIP_RECORD_KEYS` (tip [-], angle [deg], times [s]).

    Raises
    ------
    ConfigError
        Not a list of such records.
    """
    if value is None:
        return None
    shape = f"a list of {{{', '.join(TIP_RECORD_KEYS)}}} records"
    if not isinstance(value, list) or not all(isinstance(r, Mapping) and set(r) == set(TIP_RECORD_KEYS) for r in value):
        raise ConfigError(f"{echo(value)} must be {shape}", key=key)
    records = []
    for r in value:
        tip = r["tip"]
        if isinstance(tip, bool) or not isinstance(tip, int) or tip < 0:
            raise ConfigError(f"{echo(tip)} must be a tip number (0, 1, ...)", key=f"{key}.tip")
        records.append({k: tip if k == "tip" else _number(r[k], f"{key}.{k}") for k in TIP_RECORD_KEYS})
    return tuple(records)


def finite(value: Any) -> bool:
    """Tell whether ``value`` is a finite number (not None, not NaN, not a bool).

    Parameters
    ----------
    value : any
        Any value.

    Returns
    -------
    bool
        True for a finite int or float.
    """
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
