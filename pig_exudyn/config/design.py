"""Sampled study designs: the ``design:`` block of a study file.

.. code-block:: yaml

    design:
      method: morris            # latin_hypercube | sobol | morris | saltelli
      trajectories: 10          # morris: cases = trajectories x (keys + 1)
      levels: 4                 # morris: grid levels per key (even)
      # samples: 64             # latin_hypercube, sobol: cases; saltelli: base samples, cases = samples x (keys + 2)
      seed: 1                   # required: the same seed draws the same cases
      ranges:                   # dotted keys, bounds with units (converted like any value)
        weld.height: [1 mm, 4 mm]
        contact.stiffness: {min: 1e5 N/m, max: 1e7 N/m, scale: log}

Methods: ``latin_hypercube`` and ``sobol`` (scrambled) from :mod:`scipy.stats.qmc` are space-filling
samples; ``morris`` (SALib) draws one-at-a-time trajectories for elementary-effect screening (mu*,
sigma); ``saltelli`` (SALib's Sobol' sampling, first and total order) allows Sobol' indices. Points are
drawn in the unit cube and mapped to each range, linearly or (``scale: log``) logarithmically.
Cases are named ``<method>-<index>`` (``morris-000``, ...), in the design's order, which the
sensitivity analysis relies on. With ``at:`` each point is run at every listed value of one more key
(a condition, e.g. the three speeds of the paper): the cases are ``morris-000-a0``, ``morris-000-a1``,
..., point by point, so a response that compares conditions (the growth of a peak with speed) is
known at every point of the design.

A study holds at most :data:`MAX_CASES` cases, whatever its form (sweep, cases, design).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from pig_exudyn.config.resolve import convert_value
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.errors import ConfigError

MAX_CASES = 5000  #: most cases a study may have (sweep, cases list or design)
METHODS = {"latin_hypercube": "lhs", "sobol": "sobol", "morris": "morris", "saltelli": "saltelli"}  #: -> case prefix
DESIGN_KEYS = ("method", "samples", "trajectories", "levels", "seed", "ranges", "at")
SCALES = ("linear", "log")


def check_case_count(count: int, source: str, key: str) -> None:
    """Refuse a study of more than :data:`MAX_CASES` cases (before any case is built)."""
    if count > MAX_CASES:
        raise ConfigError(
            f"{count} cases is more than the limit of {MAX_CASES}; split the study into smaller ones",
            source=source,
            key=key,
        )


@dataclass(frozen=True)
class DesignRange:
    """One sampled key: SI bounds, the SI unit they are in, and the scale points are mapped on."""

    key: str
    low: float  #: [unit] lower bound, SI
    high: float  #: [unit] upper bound, SI
    unit: str  #: the key's SI unit ("" for dimensionless)
    scale: str = "linear"

    def from_unit(self, u: np.ndarray) -> np.ndarray:
        """Points of the unit interval -> values of the range."""
        if self.scale == "log":
            return np.exp(np.log(self.low) + u * (np.log(self.high) - np.log(self.low)))
        return self.low + u * (self.high - self.low)

    def to_unit(self, values: np.ndarray) -> np.ndarray:
        """Values of the range -> points of the unit interval (for the sensitivity analysis)."""
        values = np.asarray(values, dtype=float)
        if self.scale == "log":
            return (np.log(values) - np.log(self.low)) / (np.log(self.high) - np.log(self.low))
        return (values - self.low) / (self.high - self.low)

    def override(self, value: float) -> Any:
        """The raw override of one case: the SI value with its unit, as a study file would give it."""
        return f"{value!r} {self.unit}" if self.unit else float(value)


@dataclass(frozen=True)
class DesignConditions:
    """The ``at:`` block: one key and the values every design point is run at."""

    key: str
    values: tuple[float, ...]  #: [unit] SI
    unit: str
    raw: tuple[Any, ...]  #: as the study gave them (the case overrides)

    def label(self, j: int) -> str:
        """``drive.velocity = 1.5 m/s`` for condition ``j``."""
        return f"{self.key} = {self.values[j]:g} {self.unit}".rstrip()

    def record(self) -> dict[str, Any]:
        return {"key": self.key, "values": list(self.values), "unit": self.unit, "raw": list(self.raw)}


@dataclass(frozen=True)
class Design:
    """A validated ``design:`` block."""

    method: str
    seed: int
    ranges: tuple[DesignRange, ...]
    samples: int | None = None  #: latin_hypercube, sobol: cases; saltelli: base samples
    trajectories: int | None = None  #: morris
    levels: int = 4  #: morris
    at: DesignConditions | None = None  #: every point run at each value of one more key

    @property
    def keys(self) -> tuple[str, ...]:
        """The dotted keys the design varies, in order."""
        return tuple(r.key for r in self.ranges)

    @property
    def point_count(self) -> int:
        """Points of the design (the sensitivity analysis' sample)."""
        k = len(self.ranges)
        if self.method == "morris":
            return self.trajectories * (k + 1)
        if self.method == "saltelli":
            return self.samples * (k + 2)
        return self.samples

    @property
    def condition_count(self) -> int:
        """Conditions each point is run at (1 without ``at:``)."""
        return 1 if self.at is None else len(self.at.values)

    @property
    def case_count(self) -> int:
        """Cases of the study: points x conditions."""
        return self.point_count * self.condition_count

    def unit_points(self) -> np.ndarray:
        """Return the design in the unit cube, shape (cases, keys); the same for the same seed.

        Returns
        -------
        numpy.ndarray
            Coordinates in [0, 1] [-], one row per design point.
        """
        k = len(self.ranges)
        if self.method in ("morris", "saltelli"):
            problem = {"num_vars": k, "names": list(self.keys), "bounds": [[0.0, 1.0]] * k}
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # SALib's advice on sample sizes is not an error
                if self.method == "morris":
                    from SALib.sample import morris

                    return morris.sample(problem, N=self.trajectories, num_levels=self.levels, seed=self.seed)
                from SALib.sample import sobol

                return sobol.sample(problem, self.samples, calc_second_order=False, seed=self.seed)
        from scipy.stats import qmc

        sampler = (
            qmc.LatinHypercube(d=k, seed=self.seed)
            if self.method == "latin_hypercube"
            else qmc.Sobol(d=k, scramble=True, seed=self.seed)
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a Sobol' sample of other than 2^m points is less balanced
            return sampler.random(self.samples)

    def points(self) -> np.ndarray:
        """Return the design in SI values, shape (cases, keys).

        Returns
        -------
        numpy.ndarray
            One row per design point [SI unit of each key].
        """
        unit = self.unit_points()
        return np.column_stack([r.from_unit(unit[:, j]) for j, r in enumerate(self.ranges)])

    def case_layers(self) -> list[tuple[str, dict[str, Any]]]:
        """Return (case name, raw overrides) of every case, in the design's order (point by point, then condition).

        Returns
        -------
        list of tuple of (str, dict)
            Case name and its dotted key -> raw value overrides.
        """
        points = self.points()
        width = max(3, len(str(len(points) - 1)))
        prefix = METHODS[self.method]
        layers = []
        for i, row in enumerate(points):
            name = f"{prefix}-{i:0{width}d}"
            values = {r.key: r.override(float(v)) for r, v in zip(self.ranges, row)}
            if self.at is None:
                layers.append((name, values))
                continue
            for j, raw in enumerate(self.at.raw):
                layers.append((f"{name}-a{j}", {**values, self.at.key: raw}))
        return layers

    def record(self) -> dict[str, Any]:
        """Return the design as ``summary.json`` keeps it (the sensitivity analysis reads it back).

        Returns
        -------
        dict of str to any
            Method, seed, sizes, case count, ranges and (if any) the conditions.
        """
        return {
            "method": self.method,
            "seed": self.seed,
            "samples": self.samples,
            "trajectories": self.trajectories,
            "levels": self.levels,
            "cases": self.case_count,
            "ranges": {r.key: {"min": r.low, "max": r.high, "unit": r.unit, "scale": r.scale} for r in self.ranges},
            **({"at": self.at.record()} if self.at is not None else {}),
        }


def design_from_record(record: Mapping[str, Any]) -> Design:
    """Rebuild the :class:`Design` of a ``summary.json`` record (see :meth:`Design.record`).

    Parameters
    ----------
    record : mapping
        The record as :meth:`Design.record` wrote it.

    Returns
    -------
    Design
        The design (the same points for the same record).
    """
    ranges = tuple(
        DesignRange(k, float(r["min"]), float(r["max"]), str(r.get("unit", "")), str(r.get("scale", "linear")))
        for k, r in dict(record["ranges"]).items()
    )
    at = record.get("at")
    conditions = (
        None
        if not at
        else DesignConditions(
            str(at["key"]),
            tuple(float(v) for v in at["values"]),
            str(at.get("unit", "")),
            tuple(at.get("raw", at["values"])),
        )
    )
    return Design(
        str(record["method"]),
        int(record["seed"]),
        ranges,
        record.get("samples"),
        record.get("trajectories"),
        int(record.get("levels") or 4),
        conditions,
    )


# ---------------------------------------------------------------- parsing


def parse_design(block: Any, source: str, units: Mapping[str, str] | None = None) -> Design:
    """Validate a ``design:`` block.

    Parameters
    ----------
    block : mapping
        The block as read from the study file.
    source : str
        The study file, for messages.
    units : mapping, optional
        SI unit of a key whose unit depends on another key's value (``contact.stiffness`` in N/m^e),
        resolved from the study's other values.

    Raises
    ------
    ConfigError
        Unknown key, unknown method, a missing or bad count, seed or range, a key that cannot be
        sampled, more than :data:`MAX_CASES` cases; the message names the file and the key.
    """
    if not isinstance(block, dict):
        raise ConfigError(f"{_short(block)} must be a mapping (method, seed, ranges, ...)", source=source, key="design")
    unknown = sorted(map(str, set(block) - set(DESIGN_KEYS)))
    if unknown:
        raise ConfigError(
            f"unknown design key; allowed: {', '.join(DESIGN_KEYS)}", source=source, key=f"design.{unknown[0]}"
        )
    method = block.get("method")
    if method not in METHODS:
        raise ConfigError(
            f"{_short(method)} is not a design method; choose one of {', '.join(METHODS)}",
            source=source,
            key="design.method",
        )
    seed = _count(block, "seed", source, minimum=0, required=True)
    ranges = _ranges(block.get("ranges"), source, units or {})
    counted = "trajectories" if method == "morris" else "samples"
    other = "samples" if method == "morris" else "trajectories"
    if other in block:
        raise ConfigError(
            f"is not a setting of the {method} design (it takes {counted})", source=source, key=f"design.{other}"
        )
    if "levels" in block and method != "morris":
        raise ConfigError(
            f"is a setting of the morris design only, not of {method}", source=source, key="design.levels"
        )
    count = _count(block, counted, source, minimum=2, required=True)
    levels = _count(block, "levels", source, minimum=2) or 4
    if levels % 2:
        raise ConfigError(
            f"{levels} must be even (Morris trajectories step half the levels)", source=source, key="design.levels"
        )
    at = _conditions(block.get("at"), ranges, source, units or {}) if "at" in block else None
    design = Design(
        method,
        seed,
        ranges,
        count if counted == "samples" else None,
        count if counted == "trajectories" else None,
        levels,
        at,
    )
    check_case_count(design.case_count, source, f"design.{counted}")
    return design


def _count(block: Mapping[str, Any], key: str, source: str, *, minimum: int, required: bool = False) -> int | None:
    value = block.get(key)
    if value is None and not required:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ConfigError(f"{_short(value)} must be a whole number >= {minimum}", source=source, key=f"design.{key}")
    if value > 10 * MAX_CASES and key != "seed":
        raise ConfigError(f"{value} is more than the limit of {MAX_CASES} cases", source=source, key=f"design.{key}")
    return value


def _ranges(value: Any, source: str, units: Mapping[str, str]) -> tuple[DesignRange, ...]:
    if not isinstance(value, dict) or not value:
        raise ConfigError("must map dotted keys to [min, max] ranges", source=source, key="design.ranges")
    ranges = []
    for key, bounds in value.items():
        where = f"design.ranges.{key}"
        spec = PARAMETER_SPECS.get(key) if isinstance(key, str) else None
        if spec is None:
            raise ConfigError("unknown key", source=source, key=where)
        if spec.kind != "quantity":
            raise ConfigError(
                f"only quantities can be sampled, {key} is a {spec.kind}; sweep it instead", source=source, key=where
            )
        if any(k == spec.unit_power_key for k in value):
            raise ConfigError(
                f"its unit depends on {spec.unit_power_key}, which is sampled too; sample one of them",
                source=source,
                key=where,
            )
        ranges.append(_range(key, bounds, source, where, units.get(key, spec.unit)))
    return tuple(ranges)


def _conditions(value: Any, ranges: tuple[DesignRange, ...], source: str, units: Mapping[str, str]) -> DesignConditions:
    """The ``at:`` block: exactly one dotted key, not sampled, with a list of at least two distinct values."""
    if not isinstance(value, dict) or len(value) != 1:
        raise ConfigError("must map exactly one dotted key to a list of values", source=source, key="design.at")
    ((key, raw),) = value.items()
    where = f"design.at.{key}"
    spec = PARAMETER_SPECS.get(key) if isinstance(key, str) else None
    if spec is None or spec.kind != "quantity":
        raise ConfigError("must be the dotted key of a quantity", source=source, key=where)
    if key in {r.key for r in ranges}:
        raise ConfigError("is sampled in design.ranges too; give it in one of the two", source=source, key=where)
    if not isinstance(raw, list) or len(raw) < 2:
        raise ConfigError(
            f"{_short(raw)} must be a list of at least two values, each with its unit", source=source, key=where
        )
    unit = units.get(key, spec.unit)
    try:
        values = tuple(float(convert_value(key, v, source=source, unit=unit)) for v in raw)
    except ConfigError as exc:
        message = str(exc).removeprefix(f"{source}: ").removeprefix(f"{key}: ")
        raise ConfigError(message, source=source, key=where) from None
    if len(set(values)) != len(values):
        raise ConfigError(f"{_short(raw)} lists a value twice", source=source, key=where)
    return DesignConditions(key, values, unit, tuple(raw))


def _range(key: str, bounds: Any, source: str, where: str, unit: str) -> DesignRange:
    scale = "linear"
    if isinstance(bounds, dict):
        extra = sorted(map(str, set(bounds) - {"min", "max", "scale"}))
        if extra or "min" not in bounds or "max" not in bounds:
            raise ConfigError("give {min: ..., max: ..., scale: linear|log} or [min, max]", source=source, key=where)
        scale = bounds.get("scale", "linear")
        if scale not in SCALES:
            raise ConfigError(
                f"{_short(scale)} is not a scale; choose one of {', '.join(SCALES)}",
                source=source,
                key=f"{where}.scale",
            )
        bounds = [bounds["min"], bounds["max"]]
    if not isinstance(bounds, list) or len(bounds) != 2:
        raise ConfigError(f"{_short(bounds)} must be [min, max], each with its unit", source=source, key=where)
    try:
        low, high = (convert_value(key, b, source=source, unit=unit) for b in bounds)
    except ConfigError as exc:  # name the key where the bound was given
        message = str(exc).removeprefix(f"{source}: ").removeprefix(f"{key}: ")
        raise ConfigError(message, source=source, key=where) from None
    if not low < high:
        raise ConfigError(f"{_short(bounds)}: min must be below max", source=source, key=where)
    if scale == "log" and not low > 0:
        raise ConfigError(f"{_short(bounds)}: a log scale needs min > 0", source=source, key=where)
    return DesignRange(key, float(low), float(high), unit, scale)


def _short(value: Any, limit: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
